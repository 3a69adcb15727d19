#include "slc/validate/validate.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>

namespace sx3d::slc {
namespace {

// glslang needs one process-wide initialisation; never finalised (tests call it often).
void ensure_initialised() {
  static const bool initialised = glslang::InitializeProcess();
  (void)initialised;
}

}  // namespace

ValidationResult validate(std::string_view code, Language language, Stage stage,
                          const std::string& entry) {
  ensure_initialised();
  EShLanguage shader_stage = stage == Stage::kVertex ? EShLangVertex : EShLangFragment;
  glslang::TShader shader(shader_stage);
  std::string text(code);
  const char* strings[] = {text.c_str()};
  shader.setStrings(strings, 1);
  EShMessages messages = EShMsgDefault;
  int default_version = 100;
  if (language == Language::kHlsl) {
    shader.setEntryPoint(entry.c_str());
    shader.setEnvInput(glslang::EShSourceHlsl, shader_stage, glslang::EShClientVulkan, 100);
    shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_0);
    shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_0);
    // DX9 mode: tex2Dlod / tex2Dbias on a sampler2D (glslang otherwise cannot tell its shape).
    messages = static_cast<EShMessages>(EShMsgReadHlsl | EShMsgSpvRules | EShMsgVulkanRules |
                                        EShMsgHlslDX9Compatible);
  } else {
    default_version = language == Language::kGlsl120 ? 120 : 300;
  }
  ValidationResult result;
  result.ok = shader.parse(GetDefaultResources(), default_version, false, messages);
  result.log = shader.getInfoLog();
  if (result.ok) {
    // Linking one stage catches a missing main() and undeclared outputs.
    glslang::TProgram program;
    program.addShader(&shader);
    if (!program.link(EShMsgDefault)) {
      result.ok = false;
      result.log += program.getInfoLog();
    }
  }
  return result;
}

ValidationResult validate_program(std::string_view vertex, std::string_view fragment,
                                  Language language) {
  ensure_initialised();
  int version = language == Language::kGlsl120 ? 120 : 300;
  std::string vs(vertex), fs(fragment);
  const char* vs_strings[] = {vs.c_str()};
  const char* fs_strings[] = {fs.c_str()};
  glslang::TShader vertex_shader(EShLangVertex), fragment_shader(EShLangFragment);
  vertex_shader.setStrings(vs_strings, 1);
  fragment_shader.setStrings(fs_strings, 1);
  ValidationResult result;
  bool ok = vertex_shader.parse(GetDefaultResources(), version, false, EShMsgDefault);
  ok = fragment_shader.parse(GetDefaultResources(), version, false, EShMsgDefault) && ok;
  result.log = vertex_shader.getInfoLog();
  result.log += fragment_shader.getInfoLog();
  if (ok) {
    glslang::TProgram program;
    program.addShader(&vertex_shader);
    program.addShader(&fragment_shader);
    ok = program.link(EShMsgDefault);
    result.log += program.getInfoLog();
  }
  result.ok = ok;
  return result;
}

}  // namespace sx3d::slc
