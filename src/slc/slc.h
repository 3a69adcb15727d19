// SLC, the Shader Language Converter: Cg, DX9 HLSL and GLSL (1.10/1.20, ES 1.00, ES 3.00 and
// 1.30+) in, one typed intermediate representation serialised as XML in the middle, and
// GLSL ES 3.00 (WebGL2), GLSL 1.20, Cg and HLSL SM3 out.
//
//   front/  lexer + preprocessor, recursive-descent parser with a dialect switch
//   ir/     the typed AST, the type checker, XML writer/reader, interface lowering, binding
//   back/   GLSL and Cg/HLSL writers (they read the IR only, never source text)
//
// Bytes in, text out: no file system, no threads, so the same core runs in WebAssembly.
// Hostile input is bounded (limits.h): inputs over kMaxInputBytes, statements and expressions
// nested over kMaxNesting deep (and #if groups, struct types, macro growth, arrays) are
// refused with line:column and words before any pass recurses over them.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "slc/ir/surface.h"

namespace sx3d::slc {

enum class Language {
  kCg,
  kHlsl,       // DX9 HLSL (SM2/SM3)
  kGlsl,       // input: any GLSL, the version comes from #version; output: same as kGlslEs300
  kGlslEs300,  // WebGL2
  kGlsl120,
  kXml,  // the middle layer (shaders/SLC-XML.md)
};

enum class Stage { kVertex, kFragment };

// "cg", "hlsl", "glsl", "glsl-es-300", "glsl-120", "xml"; nullopt for anything else.
std::optional<Language> parse_language(std::string_view name);
std::string_view language_name(Language language);
// "vertex"/"vert"/"vs", "fragment"/"frag"/"fs"/"pixel"/"ps".
std::optional<Stage> parse_stage(std::string_view name);
std::string_view stage_name(Stage stage);

struct Diagnostic {
  enum class Severity { kNote, kWarning, kError };
  Severity severity = Severity::kError;
  int line = 0;    // 1-based in the input; 0 when not tied to a place
  int column = 0;  // 1-based
  std::string message;
};

// "file:line:column: error: message"
std::string format_diagnostic(const Diagnostic& diagnostic, std::string_view file_name);

struct Options {
  // Entry function for Cg/HLSL input (GLSL always uses main). Empty: "main", or for HLSL
  // the only function whose name fits the stage (vs_main/VS/mainVS, ps_main/PS/mainPS ...).
  std::string entry;
  // Extra bindings "name" -> GLSL expression over x3d_ names, applied after (and over) the
  // default table: {"worldViewProj", "x3d_ProjectionMatrix * x3d_ModelViewMatrix"}.
  std::vector<std::pair<std::string, std::string>> bindings;
  // Map the dissertation's uniform names and the gl_ state to X_ITE's x3d_ names (GLSL ES
  // output). Off: names pass through unchanged.
  bool bind_x3d = true;
  // Keep comments from the source in the output (and the XML).
  bool keep_comments = true;
  // Start the output with a "// converted by SLC from ..." line.
  bool banner = true;
  // Predefined macros, "NAME" or "NAME=VALUE".
  std::vector<std::string> defines;
  // #include resolver: file name -> contents; without one #include is an error.
  std::function<std::optional<std::string>(std::string_view)> include_resolver;
};

struct ConvertResult {
  bool ok = false;
  std::string code;   // the target text (for kXml the XML)
  std::string xml;    // the middle layer for the input (empty when the input did not parse)
  std::string entry;  // the output's entry function (HLSL/Cg: for fxc, cgc or glslang)
  std::vector<Diagnostic> diagnostics;
  // The first error as "line:column: message", empty when ok.
  std::string first_error() const;
};

// Converts one stage. Never throws for bad input: errors come back as diagnostics.
ConvertResult convert(std::string_view source, Language from, Language to, Stage stage,
                      const Options& options = {});

struct ProgramOptions {
  Options common;
  std::string vertex_entry;    // overrides common.entry for the vertex stage
  std::string fragment_entry;  // overrides common.entry for the fragment stage
};

struct ProgramResult {
  bool ok = false;
  ConvertResult vertex;
  ConvertResult fragment;
};

// Converts a vertex + fragment pair so that they link: Cg/HLSL outputs are matched to inputs
// by semantic (TEXCOORDn, COLORn: one vec4 varying v_TEXCOORDn each), GLSL varyings by name
// (to Cg/HLSL the fragment stage takes the vertex stage's semantics); a fragment input that
// the vertex stage does not write reads (0, 0, 0, 1).
ProgramResult convert_program(std::string_view vertex_source, std::string_view fragment_source,
                              Language from, Language to, const ProgramOptions& options = {});

// A fragment stage as a surface function for a host program that finds its own points (the
// molecule renderer's ray-cast impostors; slc/ir/surface.h says the shape): GLSL ES 3.00 text
// without #version that defines vec4 FUNCTION(vec4 FUNCTION_slot0, ...), for the host to put
// after its own declarations. host_uniforms: "name" -> neutral type ("float4x4"), declared by
// the host.
struct SurfaceOptions {
  std::string function = "surface";
  std::vector<ir::SurfaceSlot> slots;
  std::vector<std::pair<std::string, std::string>> host_uniforms;
  std::vector<std::string> host_names;
};

// A uniform the converted code declares, for the host to set (and a page to make a slider of).
struct UniformInfo {
  std::string name;
  std::string type;  // neutral: "float", "float3", "sampler2D"
  int line = 0;
};

struct SurfaceResult : ConvertResult {
  std::vector<UniformInfo> uniforms;
};

// Converts one fragment stage. Never throws for bad input: errors come back as diagnostics
// (an input the host does not give names its line).
SurfaceResult convert_surface(std::string_view source, Language from, const SurfaceOptions& surface,
                              const Options& options = {});

// The default binding table: uniform name in the source -> GLSL expression over the GLSL
// built-ins, which the GLSL ES 3.00 back end then writes with X_ITE's x3d_ names
// ("modelViewProjection" -> "gl_ModelViewProjectionMatrix" -> x3d_ProjectionMatrix *
// x3d_ModelViewMatrix).
const std::vector<std::pair<std::string, std::string>>& default_bindings();

}  // namespace sx3d::slc
