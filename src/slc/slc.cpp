// GCC 12 reports a false -Wrestrict inside std::string concatenation (GCC bug 105329).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#endif

#include "slc/slc.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <new>
#include <set>

#include "base/error.h"
#include "slc/back/back.h"
#include "slc/front/lexer.h"
#include "slc/front/parser.h"
#include "slc/ir/check.h"
#include "slc/ir/lower.h"
#include "slc/ir/surface.h"
#include "slc/ir/xml.h"
#include "slc/limits.h"

namespace sx3d::slc {
namespace {

using ir::Module;

Diagnostic diagnostic(int severity, int line, int column, std::string message) {
  Diagnostic d;
  d.severity = severity == 0   ? Diagnostic::Severity::kNote
               : severity == 1 ? Diagnostic::Severity::kWarning
                               : Diagnostic::Severity::kError;
  d.line = line;
  d.column = column;
  d.message = std::move(message);
  return d;
}

void add_diags(const std::vector<ir::Diag>& diags, ConvertResult* r) {
  for (const ir::Diag& d : diags) {
    r->diagnostics.push_back(diagnostic(d.severity, d.loc.line, d.loc.column, d.message));
  }
}

bool is_glsl_target(Language l) {
  return l == Language::kGlsl || l == Language::kGlslEs300 || l == Language::kGlsl120;
}

// Source text (or XML) -> checked IR in the source's own shape.
Module front_end(std::string_view source, Language from, Stage stage, const Options& options,
                 ConvertResult* r) {
  if (from == Language::kXml) return ir::read_xml(source);
  front::PreprocessOptions pp;
  pp.defines = options.defines;
  pp.include_resolver = options.include_resolver;
  pp.glsl = from == Language::kGlsl || from == Language::kGlslEs300 || from == Language::kGlsl120;
  front::Preprocessed pre = front::preprocess(source, pp);
  for (auto& [loc, text] : pre.notes) {
    r->diagnostics.push_back(diagnostic(0, loc.line, loc.column, text + " dropped"));
  }
  ir::Dialect dialect = from == Language::kCg     ? ir::Dialect::kCg
                        : from == Language::kHlsl ? ir::Dialect::kHlsl
                                                  : ir::Dialect::kGlsl;
  std::vector<front::ParseNote> notes;
  Module m = front::parse(
      pre, dialect, stage == Stage::kVertex ? ir::StageKind::kVertex : ir::StageKind::kFragment,
      &notes);
  for (const front::ParseNote& n : notes) {
    r->diagnostics.push_back(diagnostic(n.warning ? 1 : 0, n.loc.line, n.loc.column, n.message));
  }
  if (!options.keep_comments) {
    for (ir::Decl& d : m.decls) {
      d.struct_def.comment.clear();
      d.function.comment.clear();
      for (ir::VarDecl& v : d.vars) v.comment.clear();
    }
  }
  std::vector<ir::Diag> diags;
  if (m.dialect == ir::Dialect::kGlsl) {
    ir::check(m, &diags);
  } else {
    // A Cg/HLSL file often holds both stages (Panda3D .sha: vshader and fshader), and Cg
    // files geometry-program helpers too (emitVertex). An error in a function the entry
    // (requested, or guessed as lower() will) never calls must not fail that entry: check
    // again without the unreached functions; an error in a reached one still stands.
    Module whole = m;
    try {
      ir::check(m, &diags);
    } catch (const ParseError&) {
      m = std::move(whole);
      diags.clear();
      ir::select_entry(m, options.entry, /*drop_unreached=*/true);
      ir::check(m, &diags);
    }
  }
  add_diags(diags, r);
  return m;
}

std::vector<std::pair<std::string, std::string>> binding_table(const Options& options) {
  std::vector<std::pair<std::string, std::string>> table;
  if (options.bind_x3d) table = default_bindings();
  for (const auto& b : options.bindings) {
    // A user's binding replaces a default one of the same name.
    auto it = std::find_if(table.begin(), table.end(), [&](auto& x) { return x.first == b.first; });
    if (it != table.end())
      it->second = b.second;
    else
      table.push_back(b);
  }
  return table;
}

// Cg's OpenGL state bindings (semantic "STATE.MATRIX.MVP", "STATE.LIGHT[0].POSITION", also
// from glstate.* in code) as the GLSL built-in they name; "" when there is none.
std::string gl_state_expression(const std::string& sem) {
  std::string s = sem.substr(6);  // after "STATE."
  auto take = [&](const std::string& p) {
    if (s.rfind(p, 0) != 0) return false;
    s = s.substr(p.size());
    return true;
  };
  auto index = [&]() {
    std::string n = "0";
    if (!s.empty() && s[0] == '[') {
      size_t e = s.find(']');
      n = s.substr(1, e - 1);
      s = s.substr(e + 1);
    }
    return n;
  };
  if (take("MATRIX.")) {
    std::string base;
    std::string suffix;
    if (take("MVP")) {
      base = "gl_ModelViewProjectionMatrix";
    } else if (take("MODELVIEW")) {
      if (index() != "0") return "";
      base = "gl_ModelViewMatrix";
    } else if (take("PROJECTION")) {
      base = "gl_ProjectionMatrix";
    } else if (take("TEXTURE")) {
      std::string n = index();
      base = "gl_TextureMatrix";
      suffix = "[" + n + "]";
    } else {
      return "";
    }
    if (take(".INVTRANS")) {
      base += "InverseTranspose";
    } else if (take(".INVERSE")) {
      base += "Inverse";
    } else if (take(".TRANSPOSE")) {
      base += "Transpose";
    }
    return s.empty() ? base + suffix : "";
  }
  static const std::map<std::string, std::string> kLight = {
      {".AMBIENT", "ambient"},   {".DIFFUSE", "diffuse"}, {".SPECULAR", "specular"},
      {".POSITION", "position"}, {".HALF", "halfVector"}, {".SPOT.DIRECTION", "x"},
      {".ATTENUATION", "x"}};
  if (s == "LIGHTMODEL.AMBIENT") return "gl_LightModel.ambient";
  if (take("LIGHT")) {
    std::string n = index();
    std::string l = "gl_LightSource[" + n + "]";
    if (s == ".SPOT.DIRECTION") return "vec4(" + l + ".spotDirection, " + l + ".spotCosCutoff)";
    if (s == ".ATTENUATION") {
      return "vec4(" + l + ".constantAttenuation, " + l + ".linearAttenuation, " + l +
             ".quadraticAttenuation, " + l + ".spotExponent)";
    }
    auto it = kLight.find(s);
    return it == kLight.end() ? "" : l + "." + it->second;
  }
  if (take("MATERIAL")) {
    if (take(".FRONT") || take(".BACK")) {
    }
    if (s == ".AMBIENT" || s == ".DIFFUSE" || s == ".SPECULAR" || s == ".EMISSION") {
      std::string f = s.substr(1);
      for (size_t k = 1; k < f.size(); ++k) f[k] = static_cast<char>(std::tolower(f[k]));
      f[0] = static_cast<char>(std::tolower(f[0]));
      return "gl_FrontMaterial." + f;
    }
    if (s == ".SHININESS") return "vec4(gl_FrontMaterial.shininess)";
    return "";
  }
  if (s == "FOG.COLOR") return "gl_Fog.color";
  if (s == "FOG.PARAMS") return "vec4(gl_Fog.density, gl_Fog.start, gl_Fog.end, gl_Fog.scale)";
  return "";
}

// Lowers a checked module to the shape of the target.
void lower(Module& m, Language to, const Options& options, ConvertResult* r,
           std::map<std::string, std::string>* semantics) {
  std::vector<ir::Diag> diags;
  bool from_glsl = m.dialect == ir::Dialect::kGlsl;
  if (is_glsl_target(to)) {
    ir::select_entry(m, options.entry);
    if (!from_glsl) {
      ir::rename_gl_prefixed(m);
      ir::entry_to_globals(m, to != Language::kGlsl120, &diags);
      ir::check(m, nullptr);
    }
    // Cg state bindings first (gathered, then put before the table once: one insert at the
    // front each was quadratic in their number).
    std::vector<std::pair<std::string, std::string>> table;
    for (const ir::Decl& d : m.decls) {
      for (const ir::VarDecl& v : d.vars) {
        if (v.qual.storage != ir::Storage::kUniform || v.semantic.rfind("STATE.", 0) != 0) continue;
        std::string x = gl_state_expression(v.semantic);
        if (x.empty()) {
          throw ParseError(SourceLocation{"", v.loc.line, v.loc.column},
                           "OpenGL state '" + v.semantic + "' has no GLSL equivalent");
        }
        table.push_back({v.name, x});
      }
    }
    std::reverse(table.begin(), table.end());  // as inserted at the front one by one
    for (auto& b : binding_table(options)) table.push_back(std::move(b));
    ir::bind_uniforms(m, table, &diags);
    ir::constant_sampler_indexes(m);
    ir::check(m, nullptr);
    if (to != Language::kGlsl120) {
      ir::legacy_to_es(m, &diags);
      ir::check(m, nullptr);
    }
    ir::constant_initializers(m, to != Language::kGlsl120, &diags);
    ir::check(m, nullptr);
  } else if (from_glsl) {
    ir::select_entry(m, "main");
    ir::globals_to_entry(m, to == Language::kCg, semantics, &diags);
    ir::check(m, nullptr);
  } else {
    ir::select_entry(m, options.entry, /*drop_unreached=*/false);
    ir::copy_written_uniforms(m, m.entry, &diags);
    ir::check(m, nullptr);
  }
  add_diags(diags, r);
}

back::Target target_of(Language to) {
  switch (to) {
    case Language::kCg:
      return back::Target::kCg;
    case Language::kHlsl:
      return back::Target::kHlsl;
    case Language::kGlsl120:
      return back::Target::kGlsl120;
    default:
      return back::Target::kGlslEs300;
  }
}

std::string emit(const Module& m, Language from, Language to, const Options& options,
                 ConvertResult* r) {
  back::EmitOptions eo;
  eo.keep_comments = options.keep_comments;
  if (options.banner)
    eo.banner = "converted by SLC from " + std::string(language_name(from)) + " (" +
                (m.stage == ir::StageKind::kVertex ? "vertex" : "fragment") + ")";
  std::vector<ir::Diag> diags;
  std::string code = back::emit(m, target_of(to), eo, &diags);
  r->entry = m.entry.empty() ? "main" : m.entry;
  add_diags(diags, r);
  return code;
}

void record_error(const ParseError& e, ConvertResult* r) {
  r->ok = false;
  r->diagnostics.push_back(diagnostic(2, e.where().line, e.where().column, e.message()));
}

// Runs one step of a conversion; false, with the error recorded in words, when it throws.
// Bad input throws ParseError; running out of memory (std::bad_alloc, which the size limit
// and the nesting limits should make rare) and any other failure are said as such too:
// convert() never throws.
template <typename F>
bool guarded(ConvertResult* r, size_t input_bytes, F&& step) {
  try {
    step();
    return true;
  } catch (const ParseError& e) {
    record_error(e, r);
  } catch (const Error& e) {  // refused in words, not tied to a place
    r->ok = false;
    r->diagnostics.push_back(diagnostic(2, 0, 0, e.what()));
  } catch (const std::bad_alloc&) {
    r->ok = false;
    r->diagnostics.push_back(diagnostic(
        2, 0, 0, "out of memory converting a shader of " + std::to_string(input_bytes) + " bytes"));
  } catch (const std::exception& e) {
    r->ok = false;
    r->diagnostics.push_back(diagnostic(2, 0, 0, std::string("internal error: ") + e.what()));
  }
  return false;
}

// The input size limit, checked before any work.
bool within_size(std::string_view source, ConvertResult* r) {
  if (source.size() <= kMaxInputBytes) return true;
  r->ok = false;
  r->diagnostics.push_back(diagnostic(2, 0, 0,
                                      "the input is " + std::to_string(source.size()) +
                                          " bytes, over the SLC's limit of " +
                                          std::to_string(kMaxInputBytes) + " bytes (" +
                                          std::to_string(kMaxInputBytes >> 20) + " MiB)"));
  return false;
}

}  // namespace

std::optional<Language> parse_language(std::string_view name) {
  if (name == "cg") return Language::kCg;
  if (name == "hlsl") return Language::kHlsl;
  if (name == "glsl") return Language::kGlsl;
  if (name == "glsl-es-300" || name == "glsl-es" || name == "essl") return Language::kGlslEs300;
  if (name == "glsl-120") return Language::kGlsl120;
  if (name == "xml") return Language::kXml;
  return std::nullopt;
}

std::string_view language_name(Language l) {
  switch (l) {
    case Language::kCg:
      return "cg";
    case Language::kHlsl:
      return "hlsl";
    case Language::kGlsl:
      return "glsl";
    case Language::kGlslEs300:
      return "glsl-es-300";
    case Language::kGlsl120:
      return "glsl-120";
    case Language::kXml:
      return "xml";
  }
  return "glsl";
}

std::optional<Stage> parse_stage(std::string_view name) {
  if (name == "vertex" || name == "vert" || name == "vs") return Stage::kVertex;
  if (name == "fragment" || name == "frag" || name == "fs" || name == "pixel" || name == "ps") {
    return Stage::kFragment;
  }
  return std::nullopt;
}

std::string_view stage_name(Stage s) {
  return s == Stage::kVertex ? "vertex" : "fragment";
}

std::string format_diagnostic(const Diagnostic& d, std::string_view file_name) {
  std::string s(file_name);
  if (d.line > 0) {
    s += (s.empty() ? "" : ":") + std::to_string(d.line);
    if (d.column > 0) s += ":" + std::to_string(d.column);
  }
  if (!s.empty()) s += ": ";
  s += d.severity == Diagnostic::Severity::kError     ? "error: "
       : d.severity == Diagnostic::Severity::kWarning ? "warning: "
                                                      : "note: ";
  return s + d.message;
}

std::string ConvertResult::first_error() const {
  for (const Diagnostic& d : diagnostics) {
    if (d.severity == Diagnostic::Severity::kError) {
      return std::to_string(d.line) + ":" + std::to_string(d.column) + ": " + d.message;
    }
  }
  return "";
}

const std::vector<std::pair<std::string, std::string>>& default_bindings() {
  static const std::vector<std::pair<std::string, std::string>> kTable = [] {
    std::vector<std::pair<std::string, std::string>> t;
    for (const char* n :
         {"modelViewProjection", "ModelViewProjection", "modelViewProj", "ModelViewProj",
          "worldViewProj", "WorldViewProj", "worldViewProjection", "WorldViewProjection"}) {
      t.push_back({n, "gl_ModelViewProjectionMatrix"});
    }
    for (const char* n : {"model", "modelView", "ModelView", "worldView", "WorldView"}) {
      t.push_back({n, "gl_ModelViewMatrix"});
    }
    for (const char* n : {"projection", "Projection"}) t.push_back({n, "gl_ProjectionMatrix"});
    t.push_back({"modelIT", "mat4(gl_NormalMatrix)"});
    t.push_back({"modelViewIT", "mat4(gl_NormalMatrix)"});
    t.push_back({"normalMatrix", "gl_NormalMatrix"});
    t.push_back({"viewPosition", "vec3(0.0)"});
    return t;
  }();
  return kTable;
}

ConvertResult convert(std::string_view source, Language from, Language to, Stage stage,
                      const Options& options) {
  ConvertResult r;
  if (!within_size(source, &r)) return r;
  guarded(&r, source.size(), [&] {
    Module m = front_end(source, from, stage, options, &r);
    r.xml = ir::write_xml(m);
    if (to == Language::kXml) {
      r.code = r.xml;
      r.ok = true;
      return;
    }
    Language shown = from == Language::kXml ? Language::kXml : from;
    lower(m, to, options, &r, nullptr);
    r.code = emit(m, shown, to, options, &r);
    r.ok = true;
  });
  return r;
}

ProgramResult convert_program(std::string_view vertex_source, std::string_view fragment_source,
                              Language from, Language to, const ProgramOptions& options) {
  ProgramResult p;
  Options vo = options.common, fo = options.common;
  if (!options.vertex_entry.empty()) vo.entry = options.vertex_entry;
  if (!options.fragment_entry.empty()) fo.entry = options.fragment_entry;
  Module vm, fm;
  bool vs_ok = false, fs_ok = false;
  std::map<std::string, std::string> semantics;
  if (within_size(vertex_source, &p.vertex)) {
    vs_ok = guarded(&p.vertex, vertex_source.size(), [&] {
      vm = front_end(vertex_source, from, Stage::kVertex, vo, &p.vertex);
      p.vertex.xml = ir::write_xml(vm);
      if (to != Language::kXml) lower(vm, to, vo, &p.vertex, &semantics);
    });
  }
  if (within_size(fragment_source, &p.fragment)) {
    fs_ok = guarded(&p.fragment, fragment_source.size(), [&] {
      fm = front_end(fragment_source, from, Stage::kFragment, fo, &p.fragment);
      p.fragment.xml = ir::write_xml(fm);
      if (to != Language::kXml) lower(fm, to, fo, &p.fragment, &semantics);
    });
  }
  ConvertResult failed;  // the error of the steps below, given to the stage it belongs to
  bool linked = guarded(&failed, vertex_source.size() + fragment_source.size(), [&] {
    if (vs_ok && fs_ok && is_glsl_target(to)) {
      std::vector<std::string> outs = ir::interface_names(vm, ir::Storage::kOut);
      std::set<std::string> written(outs.begin(), outs.end());
      std::vector<std::string> missing;
      for (const std::string& n : ir::interface_names(fm, ir::Storage::kIn)) {
        if (!written.count(n)) missing.push_back(n);
      }
      if (!missing.empty()) {
        ir::drop_inputs(fm, missing);
        ir::check(fm, nullptr);
        for (const std::string& n : missing) {
          p.fragment.diagnostics.push_back(
              diagnostic(1, 0, 0,
                         "fragment input '" + n +
                             "' is not written by the vertex stage; it reads (0, 0, 0, 1)"));
        }
      }
    }
    if (vs_ok) {
      p.vertex.code = to == Language::kXml ? p.vertex.xml : emit(vm, from, to, vo, &p.vertex);
      p.vertex.ok = true;
    }
    if (fs_ok) {
      p.fragment.code = to == Language::kXml ? p.fragment.xml : emit(fm, from, to, fo, &p.fragment);
      p.fragment.ok = true;
    }
  });
  if (!linked) {
    ConvertResult* r = vs_ok && !p.vertex.ok ? &p.vertex : &p.fragment;
    r->ok = false;
    for (Diagnostic& d : failed.diagnostics) r->diagnostics.push_back(std::move(d));
  }
  p.ok = p.vertex.ok && p.fragment.ok;
  return p;
}

SurfaceResult convert_surface(std::string_view source, Language from, const SurfaceOptions& surface,
                              const Options& options) {
  SurfaceResult r;
  if (!within_size(source, &r)) return r;
  guarded(&r, source.size(), [&] {
    Module m = front_end(source, from, Stage::kFragment, options, &r);
    r.xml = ir::write_xml(m);
    // Cg/HLSL inputs become v_SEMANTIC globals without a place of their own: errors about
    // them point at the entry parameter they came from.
    std::map<std::string, ir::Loc> input_lines;
    if (m.dialect != ir::Dialect::kGlsl) {
      ir::select_entry(m, options.entry);
      for (const ir::Decl& d : m.decls) {
        if (d.kind != ir::DeclKind::kFunction || d.function.name != m.entry) continue;
        for (const ir::VarDecl& p : d.function.params) {
          if (!p.semantic.empty()) input_lines["v_" + p.semantic] = p.loc;
        }
      }
    }
    lower(m, Language::kGlslEs300, options, &r, nullptr);
    ir::SurfaceHost host;
    host.slots = surface.slots;
    for (const auto& [name, type] : surface.host_uniforms) {
      ir::Type t;
      if (!ir::parse_neutral_name(type, &t)) throw Error("host uniform type '" + type + "'");
      host.uniforms[name] = t;
    }
    host.names.insert(surface.host_names.begin(), surface.host_names.end());
    ir::to_surface_function(m, surface.function, host, input_lines);
    ir::check(m, nullptr);
    for (const ir::Decl& d : m.decls) {
      for (const ir::VarDecl& v : d.vars) {
        if (v.qual.storage != ir::Storage::kUniform) continue;
        std::string type = ir::neutral_name(v.type);
        for (int n : v.type.array) type += "[" + std::to_string(n) + "]";
        r.uniforms.push_back({v.name, type, v.loc.line});
      }
    }
    back::EmitOptions eo;
    eo.keep_comments = options.keep_comments;
    eo.version = false;
    if (options.banner)
      eo.banner = "surface function converted by SLC from " + std::string(language_name(from));
    std::vector<ir::Diag> diags;
    r.code = back::emit(m, back::Target::kGlslEs300, eo, &diags);
    add_diags(diags, &r);
    r.entry = surface.function;
    r.ok = true;
  });
  return r;
}

}  // namespace sx3d::slc
