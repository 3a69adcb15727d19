#include "render/shader_styles.h"

#include <algorithm>
#include <cctype>

#include "base/error.h"
#include "chem/selection.h"
#include "render/surface_program.h"

namespace sx3d::render {
namespace {

ParamDef param_of(const ManifestUniform& u) {
  ParamDef p;
  p.name = u.name;
  p.type = u.type;
  p.count = u.count;
  for (size_t k = 0; k < u.count && k < 3; ++k) p.default_value[k] = float(u.default_value[k]);
  p.min = float(u.min);
  p.max = float(u.max);
  p.step = float(u.step);
  p.widget = u.widget;
  return p;
}

bool says_colour(std::string_view name) {
  std::string lower(name);
  for (char& c : lower) c = char(std::tolower(static_cast<unsigned char>(c)));
  return lower.find("color") != std::string::npos || lower.find("colour") != std::string::npos;
}

// A loaded shader's sliders, from its uniforms alone (shaders/README.md): numbers 0..1 at 0.5,
// a colour at light grey, lightPosition as the atom shader has it, positions -20..20.
ParamDef param_for(const std::string& name, const std::string& type) {
  ParamDef p;
  p.name = name;
  p.type = type;
  if (type.rfind("sampler", 0) == 0) {
    p.count = 0;
    p.widget = "texture";
    return p;
  }
  char last = type.empty() ? '1' : type.back();
  p.count = std::isdigit(static_cast<unsigned char>(last)) && type.find('x') == std::string::npos
                ? size_t(last - '0')
                : 1;
  if (type == "float" || type == "half" || type == "int" || type == "bool") p.count = 1;
  const ManifestUniform* atom_light =
      find_uniform(*find_library_shader(kBuiltinStyle), "lightPosition");
  if (name == "lightPosition" && atom_light && p.count == 3) return param_of(*atom_light);
  if (p.count >= 3 && says_colour(name)) {
    p.widget = "color";
    std::fill(p.default_value, p.default_value + p.count, 0.8f);
    if (p.count == 4) p.default_value[3] = 1.0f;
    return p;
  }
  if (p.count >= 2) {
    p.min = -20;
    p.max = 20;
    p.step = 0.1f;
    return p;
  }
  std::fill(p.default_value, p.default_value + 1, 0.5f);
  p.step = 0.01f;
  return p;
}

SurfaceShader converted(std::string name, std::string_view source, const std::string& language,
                        const std::string& entry, slc::SurfaceResult& r) {
  SurfaceShader s;
  s.name = std::move(name);
  s.title = s.name;
  s.source = std::string(source);
  s.language = language;
  s.entry = entry;
  s.code = r.code;
  for (const slc::UniformInfo& u : r.uniforms) s.uniforms.emplace_back(u.name, u.type);
  return s;
}

const ParamDef& param_named(const SurfaceShader& s, std::string_view name) {
  for (const ParamDef& p : s.params)
    if (p.name == name && p.count > 0) return p;
  std::string names;
  for (const ParamDef& p : s.params)
    if (p.count > 0) names += (names.empty() ? "" : ", ") + p.name;
  throw Error("shader " + s.name + " has no parameter '" + std::string(name) + "' (" + names + ")");
}

// An X3D field value for a parameter: SFColor for a colour, SFVec2f/SFVec3f, or SFFloat.
x3d::Value field_value(const ParamDef& p, const std::vector<float>& v) {
  using x3d::FieldType;
  if (p.count == 1) return x3d::make_float(v.empty() ? 0.0f : v[0]);
  FieldType type = p.widget == "color" && p.count == 3 ? FieldType::SFColor
                   : p.count == 2                      ? FieldType::SFVec2f
                   : p.count == 3                      ? FieldType::SFVec3f
                                                       : FieldType::SFVec4f;
  return x3d::make_floats(type, v);
}

}  // namespace

std::vector<StyleName> style_names(const ShaderStyles& styles) {
  std::vector<StyleName> out;
  for (const LibraryShader& l : library_shaders()) out.push_back({l.name, l.title, true});
  for (const auto& [name, s] : styles.shaders)
    if (!s.library) out.push_back({s.name, s.title, false});
  return out;
}

const SurfaceShader& surface_shader(ShaderStyles& styles, std::string_view name) {
  auto it = styles.shaders.find(name);
  if (it != styles.shaders.end()) return it->second;
  const LibraryShader* l = find_library_shader(name);
  if (!l) {
    std::string names;
    for (const StyleName& n : style_names(styles)) names += (names.empty() ? "" : ", ") + n.name;
    throw Error("unknown shader style '" + std::string(name) + "' (" + names + ")");
  }
  const LibrarySource& glsl = l->fragment[0];
  slc::SurfaceResult r = convert_surface_shader(glsl.text, slc::Language::kGlsl, glsl.entry);
  if (!r.ok) throw Error("library shader " + std::string(name) + ": " + r.first_error());
  SurfaceShader s = converted(l->name, glsl.text, glsl.language, glsl.entry, r);
  s.title = l->title;
  s.description = l->description;
  s.library = true;
  for (const ManifestUniform& u : l->uniforms) s.params.push_back(param_of(u));
  return styles.shaders.emplace(s.name, std::move(s)).first->second;
}

slc::SurfaceResult load_shader(ShaderStyles& styles, const std::string& name,
                               std::string_view source, slc::Language language,
                               const std::string& entry) {
  if (find_library_shader(name)) {
    slc::SurfaceResult r;
    r.diagnostics.push_back({slc::Diagnostic::Severity::kError, 0, 0,
                             "'" + name + "' is a library shader's name; give the shader another"});
    return r;
  }
  slc::SurfaceResult r = convert_surface_shader(source, language, entry);
  if (!r.ok) return r;
  SurfaceShader s = converted(name, source, std::string(slc::language_name(language)), entry, r);
  for (const auto& [uniform, type] : s.uniforms) {
    if (uniform.rfind("x3d_", 0) != 0) s.params.push_back(param_for(uniform, type));
  }
  styles.shaders[name] = std::move(s);
  return r;
}

Look default_look(ShaderStyles& styles, std::string_view shader, chem::ElementClass colour_of) {
  const SurfaceShader& s = surface_shader(styles, shader);
  Look look;
  look.shader = s.name;
  const chem::Rgb& rgb = chem::element_class_info(colour_of).colour;
  for (const ParamDef& p : s.params) {
    if (p.count == 0) continue;
    std::vector<float> v(p.default_value, p.default_value + p.count);
    if (p.count == 3 &&
        (p.name == "baseColor" || p.name == "diffuseColor" || p.name == "metalColor"))
      v = {rgb.r, rgb.g, rgb.b};
    look.values[p.name] = std::move(v);
  }
  return look;
}

void set_look_value(ShaderStyles& styles, Look& look, std::string_view name,
                    const std::vector<float>& value) {
  const ParamDef& p = param_named(surface_shader(styles, look.shader), name);
  if (value.size() != p.count)
    throw Error(p.name + " takes " + std::to_string(p.count) + " value(s), got " +
                std::to_string(value.size()));
  std::vector<float> v(value);
  for (float& x : v) x = std::clamp(x, p.min, p.max);
  look.values[p.name] = std::move(v);
}

std::vector<float> look_value(ShaderStyles& styles, const Look& look, std::string_view name) {
  const ParamDef& p = param_named(surface_shader(styles, look.shader), name);
  auto it = look.values.find(p.name);
  if (it != look.values.end()) return it->second;
  return std::vector<float>(p.default_value, p.default_value + p.count);
}

bool look_transparent(const Look& look) {
  auto t = look.values.find("transparency");
  if (t != look.values.end() && !t->second.empty() && t->second[0] > 0.0f) return true;
  auto o = look.values.find("opacity");
  return o != look.values.end() && !o->second.empty() && o->second[0] < 1.0f;
}

Look& look_of(ShaderStyles& styles, std::string_view target, bool create) {
  try {
    return styles.classes[size_t(parse_element_class(target))];
  } catch (const Error&) {
    // not a class: a selection query
  }
  for (SelectionLook& s : styles.selections)
    if (s.query == target) return s.look;
  chem::parse_selection(target);  // a bad query throws with its column
  if (!create) throw Error("no shader style is set for '" + std::string(target) + "'");
  if (styles.selections.size() >= kMaxSelectionLooks)
    throw Error("at most " + std::to_string(kMaxSelectionLooks) +
                " selections have shader styles of their own; clear one first");
  styles.selections.push_back({std::string(target), Look{}});
  return styles.selections.back().look;
}

void apply_looks(const ShaderStyles& styles, const chem::Molecule& mol,
                 std::vector<AtomRecord>& atoms) {
  for (AtomRecord& a : atoms) a.set_look(0);
  for (size_t k = 0; k < styles.selections.size(); ++k) {
    std::vector<uint8_t> mask;
    try {
      mask = chem::select_mask(mol, chem::parse_selection(styles.selections[k].query));
    } catch (const chem::SelectionError&) {
      continue;
    }
    for (size_t i = 0; i < atoms.size() && i < mask.size(); ++i)
      if (mask[i]) atoms[i].set_look(uint8_t(k + 1));
  }
}

DrawPlan plan_draws(const ShaderStyles& styles, const ShadingTable& shading) {
  DrawPlan plan;
  uint32_t opaque = shading.opaque_classes();
  for (size_t c = 0; c < styles.classes.size(); ++c) {
    const Look& look = styles.classes[c];
    if (look.shader == kBuiltinStyle) {
      plan.builtin_classes |= 1u << c;
      plan.occluder_classes |= opaque & (1u << c);
      continue;
    }
    bool transparent = look_transparent(look);
    if (!transparent) plan.occluder_classes |= 1u << c;
    plan.surfaces.push_back({look.shader, 0, 1u << c, transparent, &look.values});
  }
  for (size_t k = 0; k < styles.selections.size(); ++k) {
    const Look& look = styles.selections[k].look;
    bool transparent = look_transparent(look);
    if (transparent) plan.may_cull = false;
    plan.surfaces.push_back({look.shader, int(k + 1), ~0u, transparent, &look.values});
  }
  return plan;
}

std::array<std::optional<x3d::ClassLook>, chem::kElementClassCount> export_looks(
    ShaderStyles& styles, const ShadingTable& shading) {
  std::array<std::optional<x3d::ClassLook>, chem::kElementClassCount> out;
  ShadingTable defaults = ShadingTable::defaults();
  for (size_t c = 0; c < styles.classes.size(); ++c) {
    const Look& look = styles.classes[c];
    auto cls = static_cast<chem::ElementClass>(c);
    x3d::ClassLook x;
    if (look.shader == kBuiltinStyle) {
      bool changed = false;
      for (const ParamDef& p : surface_shader(styles, kBuiltinStyle).params) {
        std::vector<float> v = get_shader_param(shading, cls, p.name);
        changed |= v != get_shader_param(defaults, cls, p.name);
        x.fields.emplace_back(p.name, field_value(p, v));
      }
      if (changed) out[c] = std::move(x);
      continue;
    }
    const SurfaceShader& s = surface_shader(styles, look.shader);
    for (const ParamDef& p : s.params) {
      if (p.count == 0) continue;
      x.fields.emplace_back(p.name, field_value(p, look_value(styles, look, p.name)));
    }
    std::optional<slc::Language> language = slc::parse_language(s.language);
    size_t k = s.language == "cg" ? 1 : s.language == "hlsl" ? 2 : 0;
    const LibrarySource& vertex = common_vertex_stages()[k];
    if (s.library) {  // the library's own GLSL ES 3.00 pair
      x.vertex = vertex.text;
      x.fragment = s.source;
    } else {
      slc::ProgramOptions o;
      o.vertex_entry = vertex.entry;
      o.fragment_entry = s.entry;
      slc::ProgramResult r =
          slc::convert_program(vertex.text, s.source, *language, slc::Language::kGlslEs300, o);
      if (!r.ok)
        throw Error("shader " + s.name + " does not convert for the export: " +
                    (r.vertex.ok ? r.fragment.first_error() : r.vertex.first_error()));
      x.vertex = r.vertex.code;
      x.fragment = r.fragment.code;
    }
    out[c] = std::move(x);
  }
  return out;
}

}  // namespace sx3d::render
