#include "chem/style.h"

#include <string>

#include "base/error.h"

namespace sx3d::chem {

std::optional<Style> find_style(std::string_view name) {
  if (name == "ball-and-stick" || name == "ballandstick" || name == "balls")
    return Style::kBallAndStick;
  if (name == "spacefill" || name == "cpk" || name == "spheres") return Style::kSpacefill;
  if (name == "sticks" || name == "licorice") return Style::kSticks;
  if (name == "wireframe" || name == "lines") return Style::kWireframe;
  if (name == "cartoon" || name == "ribbon") return Style::kCartoon;
  if (name == "surface") return Style::kSurface;
  return std::nullopt;
}

Style parse_style(std::string_view name) {
  if (std::optional<Style> s = find_style(name)) return *s;
  throw Error("unknown style '" + std::string(name) +
              "' (ball-and-stick, spacefill, sticks, wireframe, cartoon, surface)");
}

const char* style_name(Style style) {
  switch (style) {
    case Style::kBallAndStick:
      return "ball-and-stick";
    case Style::kSpacefill:
      return "spacefill";
    case Style::kSticks:
      return "sticks";
    case Style::kWireframe:
      return "wireframe";
    case Style::kCartoon:
      return "cartoon";
    case Style::kSurface:
      return "surface";
  }
  return "ball-and-stick";
}

StyleParams style_params(Style style) {
  switch (style) {
    case Style::kBallAndStick:  // a quarter of van der Waals: bonds stay visible between atoms
      return {0.0f, 0.25f, 0.12f, false};
    case Style::kSpacefill:
      return {0.0f, 1.0f, 0.0f, false};
    case Style::kSticks:  // atoms as round caps of the bond cylinders
      return {0.18f, 0.0f, 0.18f, false};
    case Style::kWireframe:
      return {0.0f, 0.0f, 0.0f, true};
    case Style::kCartoon:  // ligands and ions beside the cartoon as ball-and-stick
      return {0.0f, 0.25f, 0.12f, false, MeshKind::kCartoon};
    case Style::kSurface:
      return {0.0f, 0.25f, 0.12f, false, MeshKind::kSurface};
  }
  return {};
}

}  // namespace sx3d::chem
