// Molecule -> X3D scene: the dissertation's CML2X3D with per-element shaders.
//
// Classic profile (small molecules): one ProtoDeclare per element class, named as in the
// dissertation (Carbon, Nitrogen, Oxygen, Hydrogen, Phosphorus, Sulphur, Other), and one
// "Bond" prototype for half bonds. Their Appearance holds a Material (for browsers without
// shaders, and the middle level of quality) and a ComposedShader with the library's atom
// shader in GLSL ES 3.00 and the fields baseColor, Ka, Kd, Ks, phongN, transparency,
// lightPosition. Each atom is a ProtoInstance with its position, radius and picking info
// (MFString "serial" "name" "residue seq" "chain"); each bond is two half cylinders in
// their atoms' class colours (two or three parallel pairs for double and triple bonds).
//
// Instanced profile (large molecules, or on request): one InstancedShape per element class
// for the atoms (X_ITE's X3D 4.1 proposal: translations, scales), with a MetadataInteger
// "serial" in instance order and the atom shader with an instanced vertex stage; and one
// InstancedShape per pair of element classes for the bonds (translations, rotations,
// scales): one cylinder per bond (per strand for double and triple bonds), whose shader
// colours the half towards the first class's atom baseColorA, the other half baseColorB.
// InstancedShape is not in the X3D 4.0 schema: see src/x3d/README.md.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "chem/molecule.h"
#include "chem/style.h"
#include "x3d/scene.h"

namespace sx3d::x3d {

using chem::Style;  // chem/style.h: the one table of styles and radii, the page's too
enum class Profile : uint8_t { kAuto, kClassic, kInstanced };

using chem::style_name;
inline std::optional<Style> parse_style(std::string_view name) {
  return chem::find_style(name);
}
std::optional<Profile> parse_profile(std::string_view name);  // "auto", "classic", "instanced"

// How the page shades one element class, for the export to carry what is shown: the
// ComposedShader's fields with their values, in order, and its two GLSL ES 3.00 stages (empty:
// the atom shader's). A field named baseColor (and transparency) also drives the Material
// that browsers without shaders draw.
struct ClassLook {
  std::vector<std::pair<std::string, Value>> fields;
  std::string vertex, fragment;
};

// A mesh drawn with the atoms (the page's cartoon or molecular surface,
// render/representation.h, which also gives the molecule without the atoms it stands for):
// one Shape with an IndexedFaceSet of triangles, per-vertex normals and colours (each vertex its
// atom's colour as the page draws it), and a Material. No ComposedShader: the atom shader
// takes its colour from a uniform, and a mesh's colour is per vertex.
struct MeshShape {
  std::string name;                       // DEF: "Cartoon", "Surface"
  std::vector<float> positions, normals;  // xyz per vertex
  std::vector<float> colors;              // rgb per vertex
  std::vector<int32_t> indices;           // three per triangle, counter-clockwise from outside
  float transparency = 0;
};

struct MoleculeSceneOptions {
  Style style = Style::kBallAndStick;
  // kAuto: instanced above instanced_threshold atoms, unless labels or loq is asked for. Labels
  // and levels of quality are per-atom nodes, so only the classic profile has them, and
  // kInstanced with either is an error (sx3d::Error) rather than a scene without them.
  Profile profile = Profile::kAuto;
  size_t instanced_threshold = 5000;
  bool labels = false;  // Text labels (element symbol) per atom
  bool loq = false;     // levels of quality: LOD near shader / middle Material / far points
  std::string title;    // WorldInfo and meta title; the molecule's title when empty
  // Per element class: the page's shading; none: the atom shader's manifest defaults.
  std::array<std::optional<ClassLook>, chem::kElementClassCount> class_looks;
  std::optional<MeshShape> mesh;
};

// The radius an atom is exported with in the style (Angstrom): chem::atom_radius, except that
// wireframe exports no spheres (0).
float atom_radius(const chem::Molecule& mol, const chem::Atom& atom, Style style);

// The scene, in memory (the page renders it without going through text).
Scene molecule_scene(const chem::Molecule& mol, const MoleculeSceneOptions& options = {});

// The atom shader that goes into ShaderPart nodes (GLSL ES 3.00): the library's Cg pair
// (shaders/atom/atom_vert.cg, atom_frag.cg, the dissertation's language) converted by the
// SLC (which throws sx3d::Error should the SLC refuse it). The instanced vertex stage
// (src/x3d/atom_instanced.vert) applies X_ITE's per-instance x3d_InstanceMatrix and feeds the same
// fragment stage. The instanced bond pair (src/x3d/bond_instanced.vert, .frag, GLSL ES 3.00) is
// that vertex stage plus the cylinder's own y, and the same lighting with the base colour chosen by
// its sign.
struct AtomShaderSources {
  std::string vertex, fragment, instanced_vertex;
  std::string bond_vertex, bond_fragment;  // instanced bonds: baseColorA / baseColorB
};
const AtomShaderSources& atom_shader_sources();
std::string_view atom_vertex_shader();
std::string_view atom_fragment_shader();

}  // namespace sx3d::x3d
