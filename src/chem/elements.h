// The element table and the dissertation's element shader classes.
//
// An ElementId is the atomic number (1..118), 0 for an unknown element ("X", also "Du",
// "R", "*"), and kDeuterium (119) for "D", which is hydrogen in every property but keeps
// its symbol so that a file's "D" is written back as "D".
//
// Sources of the numbers (see src/chem/README.md): covalent radii from Cordero et al.,
// Dalton Trans. 2008 (sp3 carbon, low-spin Mn/Fe/Co); van der Waals radii from Bondi 1964,
// Mantina et al. 2009 for main-group elements Bondi lacks, 2.0 A where neither gives one;
// Pauling electronegativities (0 where none is defined); CPK colours as Jmol defines them.
#pragma once

#include <cstdint>
#include <string_view>

namespace sx3d::chem {

using ElementId = uint8_t;

inline constexpr ElementId kUnknownElement = 0;
inline constexpr ElementId kHydrogen = 1;
inline constexpr ElementId kCarbon = 6;
inline constexpr ElementId kNitrogen = 7;
inline constexpr ElementId kOxygen = 8;
inline constexpr ElementId kPhosphorus = 15;
inline constexpr ElementId kSulfur = 16;
inline constexpr ElementId kSelenium = 34;
inline constexpr ElementId kDeuterium = 119;
inline constexpr int kElementCount = 120;  // ids 0..119

// Linear RGB, each 0..1.
struct Rgb {
  float r, g, b;
};

struct ElementInfo {
  char symbol[4];           // "C", "Fe", "X" (unknown), "D"
  const char* name;         // "Carbon", "Iron"
  uint8_t atomic_number;    // 0 for unknown, 1 for D
  float covalent_radius;    // Angstrom
  float vdw_radius;         // Angstrom
  float electronegativity;  // Pauling; 0 when not defined (noble gases, unknown)
  Rgb cpk;                  // Jmol CPK colour
};

// Any id; ids past the table give the unknown element.
const ElementInfo& element_info(ElementId id);

// "C", "c", " FE", "Fe" -> id; "D" -> kDeuterium; anything else -> kUnknownElement.
// Case-insensitive, surrounding spaces ignored.
ElementId element_from_symbol(std::string_view symbol);

inline bool is_hydrogen(ElementId id) {
  return id == kHydrogen || id == kDeuterium;
}

// The dissertation's seven element shaders (section 4.2.1.2): C, N, O, H, P, S and the
// rest. Order is stable: other helpers index arrays with it.
enum class ElementClass : uint8_t {
  Carbon,
  Nitrogen,
  Oxygen,
  Hydrogen,
  Phosphorus,
  Sulphur,
  Other
};
inline constexpr int kElementClassCount = 7;

struct ElementClassInfo {
  const char* name;       // "Carbon", ..., "Sulphur", "Other"
  const char* shader_id;  // the dissertation's shader names: "Cs" "Ns" "Os" "Hs" "Ps" "Ss" "Xs"
  // Table 4-1 "Surface Material" (ambient and diffuse coefficient; specular is white):
  // Cs 0.5 0.5 0.5, Ns 0.6 0.6 1.0, Os 1.0 0.0 0.0, Hs 0.9 0.9 0.9, Ps 1.0 0.65 0.0,
  // Ss 1.0 0.8 0.2, Xs 0.0 1.0 0.0 ("Other" green, unlike CPK's pink).
  Rgb colour;
};

ElementClass element_class(ElementId id);  // D is Hydrogen, Se is Other
const ElementClassInfo& element_class_info(ElementClass c);

}  // namespace sx3d::chem
