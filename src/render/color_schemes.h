// Colour schemes: one colour per atom, which every representation (impostors, lines, the
// cartoon and the surface) draws with, because meshes take their vertices' colours from
// their atoms (triangle_mesh.h). The scheme list is here and only here; the page's menu and
// the `?color=` parameter read it through the bindings.
//
// A colour is RGBA8 packed as 0xAABBGGRR (the byte order of an RGBA8 texel); alpha 0 means
// "the atom's element class colour" (the shading table's baseColor, which the sliders
// change), so `element` is all zeros and a colour given to a selection can sit over any
// scheme.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "chem/molecule.h"
#include "chem/secondary.h"

namespace sx3d::render {

enum class ColorScheme : uint8_t {
  kElement,    // the element class's colour (Table 4-1, tuned by the sliders)
  kChain,      // one palette colour per chain name
  kResidue,    // residue type: the amino-acid and nucleotide colours of Jmol's "amino" scheme
  kBFactor,    // blue (low) - white - red (high) over the molecule's B-factor range
  kOccupancy,  // blue (0) - white - red (1)
  kSecondary,  // helix, strand, turn, coil
  kRainbow,    // blue at each chain's first residue to red at its last
};

struct ColorSchemeInfo {
  ColorScheme scheme;
  const char* name;   // "chain": what the page, the CLI and ?color= say
  const char* label;  // "Chain": what the menu shows
};

inline constexpr std::array<ColorSchemeInfo, 7> kColorSchemes = {{
    {ColorScheme::kElement, "element", "Element"},
    {ColorScheme::kChain, "chain", "Chain"},
    {ColorScheme::kResidue, "residue", "Residue type"},
    {ColorScheme::kBFactor, "bfactor", "B-factor"},
    {ColorScheme::kOccupancy, "occupancy", "Occupancy"},
    {ColorScheme::kSecondary, "secondary", "Secondary structure"},
    {ColorScheme::kRainbow, "rainbow", "Rainbow (N to C)"},
}};

std::optional<ColorScheme> find_color_scheme(std::string_view name);
const char* color_scheme_name(ColorScheme scheme);

inline constexpr uint32_t pack_rgba(float r, float g, float b) {
  auto byte = [](float f) { return uint32_t(f <= 0 ? 0 : f >= 1 ? 255 : f * 255.0f + 0.5f); };
  return byte(r) | byte(g) << 8 | byte(b) << 16 | 0xff000000u;
}

// "#rgb", "#rrggbb" or a CSS colour name of the few a person types (red, green, blue, cyan,
// magenta, yellow, orange, white, grey/gray, black); nullopt for anything else.
std::optional<uint32_t> parse_color(std::string_view text);

// One colour per atom of mol. ss: one entry per residue (chem::secondary_structure), used by
// kSecondary only (may be empty otherwise).
std::vector<uint32_t> scheme_colors(const chem::Molecule& mol, ColorScheme scheme,
                                    std::span<const chem::Secondary> ss = {});

}  // namespace sx3d::render
