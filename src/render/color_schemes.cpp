#include "render/color_schemes.h"

#include <algorithm>
#include <cstring>
#include <string>

namespace sx3d::render {

namespace {

constexpr uint32_t hex(uint32_t rgb) {  // 0xRRGGBB as written in palettes, to 0xAABBGGRR
  return (rgb >> 16 & 0xffu) | (rgb & 0xff00u) | (rgb & 0xffu) << 16 | 0xff000000u;
}

// Tableau 10, a categorical palette made to tell ten neighbours apart; it has no bright
// magenta, which is the highlight's colour (molecule_shaders.h).
constexpr uint32_t kChainPalette[] = {hex(0x4E79A7), hex(0xF28E2B), hex(0x59A14F), hex(0xE15759),
                                      hex(0x76B7B2), hex(0xEDC948), hex(0xB07AA1), hex(0xFF9DA7),
                                      hex(0x9C755F), hex(0xBAB0AC)};

// Jmol's "amino" and nucleotide colours (jmol.sourceforge.net/jscolors), which Mol* and NGL
// users know as "residue name": hydrophobic greens, acids red, bases blue, and so on.
struct ResidueColor {
  const char* name;
  uint32_t color;
};
constexpr ResidueColor kResidueColors[] = {
    {"ALA", hex(0xC8C8C8)}, {"ARG", hex(0x145AFF)}, {"ASN", hex(0x00DCDC)}, {"ASP", hex(0xE60A0A)},
    {"CYS", hex(0xE6E600)}, {"GLN", hex(0x00DCDC)}, {"GLU", hex(0xE60A0A)}, {"GLY", hex(0xEBEBEB)},
    {"HIS", hex(0x8282D2)}, {"ILE", hex(0x0F820F)}, {"LEU", hex(0x0F820F)}, {"LYS", hex(0x145AFF)},
    {"MET", hex(0xE6E600)}, {"PHE", hex(0x3232AA)}, {"PRO", hex(0xDC9682)}, {"SER", hex(0xFA9600)},
    {"THR", hex(0xFA9600)}, {"TRP", hex(0xB45AB4)}, {"TYR", hex(0x3232AA)}, {"VAL", hex(0x0F820F)},
    {"A", hex(0xA0A0FF)},   {"C", hex(0xFF8C4B)},   {"G", hex(0xFF7070)},   {"T", hex(0xA0FFA0)},
    {"U", hex(0xFF8080)},   {"DA", hex(0xA0A0FF)},  {"DC", hex(0xFF8C4B)},  {"DG", hex(0xFF7070)},
    {"DT", hex(0xA0FFA0)},  {"DU", hex(0xFF8080)},
};
constexpr uint32_t kOtherResidue = hex(0xBEA06E);

constexpr uint32_t kHelix = hex(0xE8505B), kStrand = hex(0xF9C74F), kTurn = hex(0x6C8EEF),
                   kCoil = hex(0xE6E6E6);

// Blue - white - red, the B-factor ramp of PyMOL's and Mol*'s "blue_white_red".
uint32_t ramp(float t) {
  t = std::clamp(t, 0.0f, 1.0f);
  if (t < 0.5f) {
    float k = t * 2.0f;
    return pack_rgba(0.2f + 0.8f * k, 0.3f + 0.7f * k, 0.9f + 0.1f * k);
  }
  float k = (t - 0.5f) * 2.0f;
  return pack_rgba(1.0f - 0.1f * k, 1.0f - 0.8f * k, 1.0f - 0.8f * k);
}

// Hue from blue (240 degrees, t = 0) to red (0, t = 1) at full saturation and value.
uint32_t rainbow(float t) {
  float h = (1.0f - std::clamp(t, 0.0f, 1.0f)) * 4.0f;  // sixths of the circle: 4 is blue
  int i = std::min(int(h), 3);
  float f = h - float(i);
  switch (i) {
    case 0:
      return pack_rgba(1.0f, f, 0.0f);  // red to yellow
    case 1:
      return pack_rgba(1.0f - f, 1.0f, 0.0f);  // yellow to green
    case 2:
      return pack_rgba(0.0f, 1.0f, f);  // green to cyan
    default:
      return pack_rgba(0.0f, 1.0f - f, 1.0f);  // cyan to blue
  }
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

std::optional<ColorScheme> find_color_scheme(std::string_view name) {
  for (const ColorSchemeInfo& s : kColorSchemes)
    if (name == s.name) return s.scheme;
  if (name == "b-factor" || name == "bfac") return ColorScheme::kBFactor;
  if (name == "sstruc" || name == "ss") return ColorScheme::kSecondary;
  if (name == "cpk") return ColorScheme::kElement;
  return std::nullopt;
}

const char* color_scheme_name(ColorScheme scheme) {
  for (const ColorSchemeInfo& s : kColorSchemes)
    if (s.scheme == scheme) return s.name;
  return "element";
}

std::optional<uint32_t> parse_color(std::string_view text) {
  if (!text.empty() && text[0] == '#') {
    std::string_view d = text.substr(1);
    if (d.size() != 3 && d.size() != 6) return std::nullopt;
    uint32_t v[6];
    for (size_t i = 0; i < d.size(); ++i) {
      int x = hex_digit(d[i]);
      if (x < 0) return std::nullopt;
      v[i] = uint32_t(x);
    }
    if (d.size() == 3) return hex(v[0] * 17 << 16 | v[1] * 17 << 8 | v[2] * 17);
    return hex(v[0] << 20 | v[1] << 16 | v[2] << 12 | v[3] << 8 | v[4] << 4 | v[5]);
  }
  static constexpr ResidueColor kNames[] = {
      {"red", hex(0xE02020)},    {"green", hex(0x20B040)},   {"blue", hex(0x2050E0)},
      {"cyan", hex(0x20D0E0)},   {"magenta", hex(0xE020E0)}, {"yellow", hex(0xF0E020)},
      {"orange", hex(0xF09020)}, {"white", hex(0xFFFFFF)},   {"grey", hex(0x909090)},
      {"gray", hex(0x909090)},   {"black", hex(0x202020)},
  };
  for (const ResidueColor& c : kNames)
    if (text == c.name) return c.color;
  return std::nullopt;
}

std::vector<uint32_t> scheme_colors(const chem::Molecule& mol, ColorScheme scheme,
                                    std::span<const chem::Secondary> ss) {
  std::vector<uint32_t> out(mol.atoms.size(), 0u);
  switch (scheme) {
    case ColorScheme::kElement:
      break;
    case ColorScheme::kChain: {
      // By name, so chain A is one colour in every model and in both of its Chain runs.
      std::vector<std::string_view> names;
      for (const chem::Chain& c : mol.chains) {
        std::string_view name(c.name, strnlen(c.name, sizeof c.name));
        size_t k = std::find(names.begin(), names.end(), name) - names.begin();
        if (k == names.size()) names.push_back(name);
        uint32_t color = kChainPalette[k % std::size(kChainPalette)];
        for (uint32_t r = c.residue_begin; r < c.residue_end; ++r)
          std::fill(out.begin() + mol.residues[r].atom_begin,
                    out.begin() + mol.residues[r].atom_end, color);
      }
      break;
    }
    case ColorScheme::kResidue:
      for (const chem::Residue& r : mol.residues) {
        uint32_t color = kOtherResidue;
        for (const ResidueColor& c : kResidueColors)
          if (std::strncmp(r.name, c.name, sizeof r.name) == 0) color = c.color;
        auto kind = static_cast<chem::ResidueKind>(r.kind);
        if (kind == chem::ResidueKind::Water || kind == chem::ResidueKind::Ion) color = 0;
        std::fill(out.begin() + r.atom_begin, out.begin() + r.atom_end, color);
      }
      break;
    case ColorScheme::kBFactor:
    case ColorScheme::kOccupancy: {
      bool b = scheme == ColorScheme::kBFactor;
      float lo = b ? 1e30f : 0.0f, hi = b ? -1e30f : 1.0f;
      if (b)
        for (const chem::Atom& a : mol.atoms)
          lo = std::min(lo, a.b_iso), hi = std::max(hi, a.b_iso);
      float span = hi > lo ? hi - lo : 0.0f;
      for (size_t i = 0; i < mol.atoms.size(); ++i) {
        float v = b ? mol.atoms[i].b_iso : mol.atoms[i].occupancy;
        out[i] = ramp(span > 0.0f ? (v - lo) / span : 0.5f);
      }
      break;
    }
    case ColorScheme::kSecondary:
      for (size_t r = 0; r < mol.residues.size(); ++r) {
        const chem::Residue& res = mol.residues[r];
        if (!chem::is_polymer(res)) continue;
        chem::Secondary s = r < ss.size() ? ss[r] : chem::Secondary::Coil;
        uint32_t color = chem::is_helix(s)            ? kHelix
                         : chem::is_strand(s)         ? kStrand
                         : s == chem::Secondary::Turn ? kTurn
                                                      : kCoil;
        std::fill(out.begin() + res.atom_begin, out.begin() + res.atom_end, color);
      }
      break;
    case ColorScheme::kRainbow:
      for (const chem::Chain& c : mol.chains) {
        uint32_t n = 0;
        for (uint32_t r = c.residue_begin; r < c.residue_end; ++r)
          n += chem::is_polymer(mol.residues[r]);
        uint32_t k = 0;
        for (uint32_t r = c.residue_begin; r < c.residue_end; ++r) {
          const chem::Residue& res = mol.residues[r];
          if (!chem::is_polymer(res)) continue;
          uint32_t color = rainbow(n > 1 ? float(k) / float(n - 1) : 0.0f);
          ++k;
          std::fill(out.begin() + res.atom_begin, out.begin() + res.atom_end, color);
        }
      }
      break;
  }
  return out;
}

}  // namespace sx3d::render
