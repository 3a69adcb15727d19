// The drawing styles of a molecule and the sizes each gives atoms and bonds: the one table
// that the renderer (the page), the X3D export and, through the test that compares their
// scenes, xsl/cml2x3d.xsl draw with. What you see is what you export.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace sx3d::chem {

enum class Style : uint8_t { kBallAndStick, kSpacefill, kSticks, kWireframe, kCartoon, kSurface };

inline constexpr std::array<Style, 6> kStyles = {Style::kBallAndStick, Style::kSpacefill,
                                                 Style::kSticks,       Style::kWireframe,
                                                 Style::kCartoon,      Style::kSurface};

// What a style draws besides atoms and bonds: the polymers' cartoon or their molecular
// surface (render/representation.h). The atoms the mesh stands for are not drawn as atoms;
// the others (ligands, ions) are, with the style's atom and bond sizes.
enum class MeshKind : uint8_t { kNone, kCartoon, kSurface };

struct StyleParams {
  float atom_fixed = 0.0f;   // Angstrom
  float atom_scale = 0.0f;   // times the van der Waals radius
  float bond_radius = 0.0f;  // Angstrom; 0: no cylinders
  bool lines = false;        // bonds as lines, atoms as points
  MeshKind mesh = MeshKind::kNone;
};

// "ball-and-stick" (also "ballandstick", "balls"), "spacefill" ("cpk", "spheres"), "sticks"
// ("licorice"), "wireframe" ("lines"), "cartoon" ("ribbon"), "surface"; nullopt for anything
// else.
std::optional<Style> find_style(std::string_view name);
// As find_style; throws sx3d::Error naming the styles for anything else.
Style parse_style(std::string_view name);
const char* style_name(Style style);
StyleParams style_params(Style style);

// Wireframe draws no spheres; its atoms are picked within this radius of their centre.
inline constexpr float kLinePickRadius = 0.3f;

// The radius an atom is drawn (and picked) with.
inline float atom_radius(const StyleParams& p, float vdw) {
  return p.lines ? kLinePickRadius : p.atom_fixed + p.atom_scale * vdw;
}

}  // namespace sx3d::chem
