// shaderx3d slc: convert shaders between Cg, HLSL, GLSL and the XML middle layer.
#include <filesystem>
#include <functional>
#include <iostream>
#include <new>

#include "base/error.h"
#include "base/io.h"
#include "cli/command.h"
#include "slc/limits.h"
#include "slc/slc.h"
#include "slc/validate/validate.h"

namespace sx3d::cli {
namespace {

slc::Language language(Args& args, const char* name, const char* fallback) {
  std::optional<std::string> v =
      args.choice(name, {"cg", "hlsl", "glsl", "glsl-es-300", "glsl-120", "xml"});
  if (!v && !fallback) throw UsageError(std::string(name) + " is required");
  return *slc::parse_language(v.value_or(fallback ? fallback : ""));
}

// The whole file, refused before it is read when it is over the SLC's input limit (a file
// of garbage named .cg must not be read into memory to be refused).
std::string read_text(const std::string& path) {
  std::error_code ec;
  if (path != "-" && std::filesystem::is_regular_file(path, ec)) {
    uintmax_t size = std::filesystem::file_size(path, ec);
    if (!ec && size > slc::kMaxInputBytes) {
      throw Error(path + ": the file is " + std::to_string(size) +
                  " bytes, over the SLC's input limit of " + std::to_string(slc::kMaxInputBytes) +
                  " bytes (" + std::to_string(slc::kMaxInputBytes >> 20) + " MiB)");
    }
  }
  try {
    return read_input(path);
  } catch (const std::bad_alloc&) {
    throw Error(path + ": out of memory reading the file");
  }
}

// Prints diagnostics; returns true when none is an error.
bool report(const slc::ConvertResult& r, const std::string& file) {
  bool ok = r.ok;
  for (const slc::Diagnostic& d : r.diagnostics) {
    if (d.severity == slc::Diagnostic::Severity::kNote) continue;
    std::cerr << slc::format_diagnostic(d, file) << "\n";
  }
  return ok;
}

bool validate_output(const std::string& code, slc::Language to, slc::Stage stage,
                     const std::string& file, const std::string& entry) {
  if (to == slc::Language::kCg || to == slc::Language::kXml) {
    std::cerr << file << ": --validate checks GLSL and HLSL only\n";
    return true;
  }
  slc::ValidationResult v = slc::validate(
      code, to == slc::Language::kGlsl ? slc::Language::kGlslEs300 : to, stage, entry);
  std::cerr << "glslang (" << slc::stage_name(stage) << "): " << (v.ok ? "accepted" : "rejected")
            << "\n"
            << v.log;
  return v.ok;
}

// #include "name" is looked up beside each input file, then in each -I folder, in order.
std::function<std::optional<std::string>(std::string_view)> include_resolver(
    const std::vector<std::string>& inputs, const std::vector<std::string>& include_dirs) {
  std::vector<std::filesystem::path> dirs;
  for (const std::string& in : inputs)
    if (in != "-") dirs.push_back(std::filesystem::path(in).parent_path());
  for (const std::string& d : include_dirs) dirs.emplace_back(d);
  return [dirs](std::string_view name) -> std::optional<std::string> {
    for (const std::filesystem::path& dir : dirs) {
      std::filesystem::path file = dir / std::filesystem::path(std::string(name));
      std::error_code ec;
      if (std::filesystem::is_regular_file(file, ec)) return read_text(file.string());
    }
    return std::nullopt;
  };
}

int run_slc(Args& args) {
  slc::Options options;
  slc::Language from = language(args, "--from", nullptr);
  slc::Language to = language(args, "--to", "glsl-es-300");
  std::optional<std::string> stage_name =
      args.choice("--stage", {"vertex", "fragment", "vert", "frag", "vs", "fs", "ps", "pixel"});
  options.entry = args.option("--entry").value_or("");
  for (const std::string& b : args.options("--bind")) {
    size_t eq = b.find('=');
    if (eq == std::string::npos || eq == 0) throw UsageError("--bind needs name=expression");
    options.bindings.push_back({b.substr(0, eq), b.substr(eq + 1)});
  }
  for (const std::string& d : args.options("-D")) options.defines.push_back(d);
  options.bind_x3d = !args.flag("--no-x3d");
  options.keep_comments = !args.flag("--no-comments");
  bool validate = args.flag("--validate");
  bool xml = args.flag("--xml");
  std::optional<std::string> pair_vs = args.option("--pair");
  std::string out = args.option("-o").value_or("-");
  std::vector<std::string> include_dirs = args.options("-I");
  if (pair_vs) {
    slc::ProgramOptions po;
    po.common = options;
    po.vertex_entry = args.option("--vertex-entry").value_or("");
    po.fragment_entry = args.option("--fragment-entry").value_or("");
    std::vector<std::string> pos = args.positionals(1, 1);
    po.common.include_resolver = include_resolver({*pair_vs, pos[0]}, include_dirs);
    slc::ProgramResult p =
        slc::convert_program(read_text(*pair_vs), read_text(pos[0]), from, to, po);
    // Both stages report their errors, so no short circuit.
    bool vertex_ok = report(p.vertex, *pair_vs);
    bool fragment_ok = report(p.fragment, pos[0]);
    if (!vertex_ok || !fragment_ok) return kFailed;
    std::string ext = to == slc::Language::kCg     ? ".cg"
                      : to == slc::Language::kHlsl ? ".hlsl"
                      : to == slc::Language::kXml  ? ".xml"
                                                   : "";
    if (out == "-") {
      std::cout << p.vertex.code << "\n" << p.fragment.code;
    } else {
      std::string vs_ext = ext.empty() ? ".vert" : "_vert" + ext;
      std::string fs_ext = ext.empty() ? ".frag" : "_frag" + ext;
      write_output(out + vs_ext, p.vertex.code);
      write_output(out + fs_ext, p.fragment.code);
    }
    if (validate) {
      bool a = validate_output(p.vertex.code, to, slc::Stage::kVertex, *pair_vs, p.vertex.entry);
      bool b =
          validate_output(p.fragment.code, to, slc::Stage::kFragment, pos[0], p.fragment.entry);
      if (!a || !b) return kFailed;
    }
    return kOk;
  }
  if (!stage_name && from != slc::Language::kXml) throw UsageError("--stage is required");
  std::vector<std::string> pos = args.positionals(1, 1);
  slc::Stage stage = stage_name ? *slc::parse_stage(*stage_name) : slc::Stage::kVertex;
  options.include_resolver = include_resolver({pos[0]}, include_dirs);
  slc::ConvertResult r = slc::convert(read_text(pos[0]), from, to, stage, options);
  if (!report(r, pos[0])) return kFailed;
  const std::string& text = xml ? r.xml : r.code;
  write_output(out, text);
  if (validate && !validate_output(r.code, to, stage, pos[0], r.entry)) return kFailed;
  return kOk;
}

const CommandRegistration registration{{
    "slc",
    "convert shaders between Cg, HLSL, GLSL and the SLC XML middle layer",
    "shaderx3d slc --from cg|hlsl|glsl|xml [--to glsl-es-300|glsl-120|cg|hlsl|xml]\n"
    "              --stage vertex|fragment [--entry NAME] [--bind a=b]... [-D NAME[=V]]...\n"
    "              [--no-x3d] [--no-comments] [--xml] [--validate] [-I DIR]... IN [-o OUT]\n"
    "shaderx3d slc --pair VS --from ... --to ... [--vertex-entry N] [--fragment-entry N]\n"
    "              FS [-o PREFIX]   (writes PREFIX.vert/.frag or PREFIX_vert.cg ...)\n"
    "  --to        target (default glsl-es-300, WebGL2 with X_ITE's x3d_ names)\n"
    "  --entry     Cg/HLSL entry function (default: main, or guessed from semantics)\n"
    "  --bind      map a uniform to a GLSL expression (x3d_/gl_ names), e.g.\n"
    "              --bind worldViewProj=gl_ModelViewProjectionMatrix\n"
    "  --no-x3d    no default binding table (keep the source's uniform names)\n"
    "  --xml       write the XML middle layer of the input instead of the target\n"
    "  --validate  run glslang on GLSL/HLSL output and print its log (exit 1 on rejection)\n"
    "  -I DIR      where #include \"name\" is looked for after the input file's own folder\n"
    "Inputs of over 1 MiB, and statements and expressions nested over 256 levels deep, are\n"
    "refused (src/slc/limits.h).\n",
    run_slc,
}};

}  // namespace
}  // namespace sx3d::cli
