// The SLC's own entry points for JS: one stage or a vertex + fragment pair, source text in,
// target text out (tests/browser/slc_meaning.test.js converts in the page with these). Its own
// EMSCRIPTEN_BINDINGS block, beside bindings_wasm.cpp's.
#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <optional>
#include <string>

#include "slc/slc.h"

namespace {
using emscripten::val;
namespace slc = sx3d::slc;

// {ok, code, entry, error, diagnostics: ["line:column: severity: message", ...]}
val stage_result(const slc::ConvertResult& r) {
  val out = val::object();
  out.set("ok", r.ok);
  out.set("code", r.code);
  out.set("entry", r.entry);
  out.set("error", r.first_error());
  val diagnostics = val::array();
  for (const slc::Diagnostic& d : r.diagnostics)
    diagnostics.call<void>("push", slc::format_diagnostic(d, ""));
  out.set("diagnostics", diagnostics);
  return out;
}

val failure(const std::string& why) {
  val out = val::object();
  out.set("ok", false);
  out.set("error", why);
  return out;
}

// slcConvert(source, from, to, stage, entry): from/to as the CLI names them ("hlsl",
// "glsl-es-300"), stage "vertex" or "fragment", entry "" for the default.
val slc_convert(const std::string& source, const std::string& from, const std::string& to,
                const std::string& stage, const std::string& entry) {
  std::optional<slc::Language> f = slc::parse_language(from), t = slc::parse_language(to);
  std::optional<slc::Stage> s = slc::parse_stage(stage);
  if (!f || !t || !s) return failure("unknown language or stage: " + from + " " + to + " " + stage);
  slc::Options o;
  o.entry = entry;
  return stage_result(slc::convert(source, *f, *t, *s, o));
}

// slcConvertProgram(vertex, fragment, from, to, vertexEntry, fragmentEntry):
// {ok, vertex: {...}, fragment: {...}} with slcConvert's answer for each stage.
val slc_convert_program(const std::string& vertex, const std::string& fragment,
                        const std::string& from, const std::string& to,
                        const std::string& vertex_entry, const std::string& fragment_entry) {
  std::optional<slc::Language> f = slc::parse_language(from), t = slc::parse_language(to);
  if (!f || !t) return failure("unknown language: " + from + " " + to);
  slc::ProgramOptions o;
  o.vertex_entry = vertex_entry;
  o.fragment_entry = fragment_entry;
  slc::ProgramResult r = slc::convert_program(vertex, fragment, *f, *t, o);
  val out = val::object();
  out.set("ok", r.ok);
  out.set("vertex", stage_result(r.vertex));
  out.set("fragment", stage_result(r.fragment));
  return out;
}
}  // namespace

EMSCRIPTEN_BINDINGS(shaderx3d_slc) {
  emscripten::function("slcConvert", &slc_convert);
  emscripten::function("slcConvertProgram", &slc_convert_program);
}
