// Which shader each atom is drawn with: per element class a shader style (the built-in atom
// program, or any library or loaded shader as a surface function, surface_program.h) with its
// values, and selection looks that give the atoms of a query their own style. The page's
// shader panel, the JS API (viewer.setShaderStyle) and the export read this one table.
//
// A style's sliders are its parameters: a library shader's come from its manifest (the only
// source of ranges and defaults); a loaded shader's are made from its uniforms by the rules
// in shaders/README.md (float 0..1, a float3 whose name says colour a colour, ...).
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "chem/elements.h"
#include "chem/molecule.h"
#include "render/element_shading.h"
#include "render/molecule_geometry.h"
#include "render/molecule_renderer.h"
#include "slc/slc.h"
#include "x3d/molecule_scene.h"

namespace sx3d::render {

// The built-in program's style name: the library's atom shader, drawn by the fast path for
// element classes (molecule_shaders.h) and as a surface function for selections.
inline constexpr const char* kBuiltinStyle = "atom";

// One slider (or colour) of a style: owned copy of a ManifestUniform, or one made for a loaded
// shader's uniform.
struct ParamDef {
  std::string name, type;  // "phongN", "float"
  size_t count = 1;        // 1..4 numbers; 0 for a sampler (no slider)
  float default_value[4] = {};
  float min = 0, max = 1, step = 0;
  std::string widget = "slider";  // "slider", "color", "texture"
};

struct SurfaceShader {
  std::string name, title, description;
  bool library = false;
  std::string source, language, entry;                        // what it was converted from
  std::string code;                                           // the surface function (GLSL ES 3.00)
  std::vector<std::pair<std::string, std::string>> uniforms;  // name, neutral type
  std::vector<ParamDef> params;
};

struct Look {
  std::string shader = kBuiltinStyle;
  UniformValues values;  // surface shaders' uniforms; the built-in's live in ShadingTable
};

struct SelectionLook {
  std::string query;  // chem/selection.h
  Look look;          // its atoms get look index 1 + its place in ShaderStyles::selections
};

inline constexpr size_t kMaxSelectionLooks = AtomRecord::kLooks - 1;

struct ShaderStyles {
  std::map<std::string, SurfaceShader, std::less<>> shaders;  // converted so far, by name
  std::array<Look, chem::kElementClassCount> classes;
  std::vector<SelectionLook> selections;
};

// The library's names and titles, then the loaded shaders', in that order.
struct StyleName {
  std::string name, title;
  bool library;
};
std::vector<StyleName> style_names(const ShaderStyles& styles);

// The shader `name` converted for impostors (a library shader on first use). Throws
// sx3d::Error for a name that is neither in the library nor loaded.
const SurfaceShader& surface_shader(ShaderStyles& styles, std::string_view name);

// Converts a dropped shader and adds it under `name` (replacing one of that name, not a
// library one). On failure returns the SLC's result with its diagnostics and adds nothing.
slc::SurfaceResult load_shader(ShaderStyles& styles, const std::string& name,
                               std::string_view source, slc::Language language,
                               const std::string& entry = {});

// A look of `shader` with its parameters' defaults; colour parameters named baseColor,
// diffuseColor or metalColor start as the element class's colour (Table 4-1).
Look default_look(ShaderStyles& styles, std::string_view shader, chem::ElementClass colour_of);

// Sets one parameter of a look, clamped to its range. Throws sx3d::Error naming the
// parameters for an unknown one or a wrong count.
void set_look_value(ShaderStyles& styles, Look& look, std::string_view name,
                    const std::vector<float>& value);
std::vector<float> look_value(ShaderStyles& styles, const Look& look, std::string_view name);

// Drawn in the transparent pass: its `transparency` above 0 or its `opacity` below 1.
bool look_transparent(const Look& look);

// The look of a class name ("Carbon", "O", ...) or of a selection query (added when new, for
// the caller to set: default_look); throws sx3d::Error or chem::SelectionError (with its
// column) for a bad target.
Look& look_of(ShaderStyles& styles, std::string_view target, bool create);

// Writes each atom's look index into its record: 0, or that of the last selection look whose
// query holds it. Queries that no longer parse are skipped.
void apply_looks(const ShaderStyles& styles, const chem::Molecule& mol,
                 std::vector<AtomRecord>& atoms);

// What a frame draws: the built-in program's classes, one surface draw per class with its own
// style and per selection look, and the classes whose atoms hide what lies behind them (for
// the occlusion culler: opaque, built-in and surface alike).
struct DrawPlan {
  uint32_t builtin_classes = 0;
  uint32_t occluder_classes = 0;
  bool may_cull = true;  // false while a transparent selection look would be taken as opaque
  std::vector<SurfaceDraw> surfaces;
};
DrawPlan plan_draws(const ShaderStyles& styles, const ShadingTable& shading);

// What the export carries for each element class (x3d::MoleculeSceneOptions::class_looks): the
// built-in style's values where the page changed them, or the class's own style as a
// ComposedShader (the library's shared vertex stage and the shader's fragment stage in GLSL ES
// 3.00, converted by the SLC for a loaded one) with its values. Samplers are left out: the
// export has no texture to give them. Throws sx3d::Error when a loaded shader does not
// convert as a whole program.
std::array<std::optional<x3d::ClassLook>, chem::kElementClassCount> export_looks(
    ShaderStyles& styles, const ShadingTable& shading);

}  // namespace sx3d::render
