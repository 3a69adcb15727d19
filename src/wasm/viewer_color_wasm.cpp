// The Viewer's colours: what each atom is drawn in, as a list of (query, scheme or colour)
// steps applied in order over the element colours, kept so that an edit (atom indices move)
// or a new core replays them. Every representation reads the result, one colour per atom
// (render/color_schemes.h).
#include <emscripten/val.h>

#include "chem/secondary.h"
#include "chem/selection.h"
#include "render/color_schemes.h"
#include "wasm/js_result.h"
#include "wasm/viewer.h"

namespace sx3d::wasm {

using emscripten::val;

const std::vector<chem::Secondary>& Viewer::secondary() {
  if (secondary_.size() != molecule_.residues.size())
    secondary_ = chem::secondary_structure(molecule_);
  return secondary_;
}

void Viewer::apply_colors() {
  colors_.assign(geometry_.atoms.size(), 0u);
  bool any = false;
  // Until a colour is given, a cartoon is coloured by chain, as Mol* and NGL open one: a grey
  // tangle of carbon says nothing about a fold. Its ligands keep their element colours.
  if (color_ops_.empty() && representation_.kind == chem::MeshKind::kCartoon) {
    std::vector<uint32_t> c = render::scheme_colors(molecule_, render::ColorScheme::kChain);
    for (uint32_t i : representation_.mesh_atoms) colors_[i] = c[i];
  }
  for (const auto& [query, what] : color_ops_) {
    std::vector<uint32_t> atoms;
    try {
      atoms = chem::select_atoms(molecule_, query);
    } catch (const chem::SelectionError&) {
      continue;  // checked when it was given; nothing matches an edited-away name
    }
    if (std::optional<render::ColorScheme> scheme = render::find_color_scheme(what)) {
      std::vector<uint32_t> c = render::scheme_colors(molecule_, *scheme, secondary());
      for (uint32_t i : atoms) colors_[i] = c[i];
    } else if (std::optional<uint32_t> c = render::parse_color(what)) {
      for (uint32_t i : atoms) colors_[i] = *c;
    }
  }
  for (uint32_t c : colors_) any |= c != 0;
  if (!any) colors_.clear();
  make_current();
  molecule_renderer_->upload_colors(colors_);
}

val Viewer::color(std::string query, std::string what) {
  if (kind_ != Kind::kMolecule) return failure("colours work on a molecule, not on an X3D scene");
  if (!render::find_color_scheme(what) && !render::parse_color(what)) {
    std::string schemes;
    for (const render::ColorSchemeInfo& s : render::kColorSchemes)
      schemes += std::string(schemes.empty() ? "" : ", ") + s.name;
    return failure("unknown colour '" + what + "': a scheme (" + schemes +
                   ") or a colour (#rrggbb, #rgb, red, orange ...)");
  }
  try {
    size_t count = chem::select_atoms(molecule_, query).size();
    // A scheme over everything starts again: the steps before are all painted over.
    if (query == "all" || query.empty()) color_ops_.clear();
    color_ops_.emplace_back(query.empty() ? "all" : query, what);
    apply_colors();
    val out = ok_result();
    out.set("count", count);
    return out;
  } catch (const chem::SelectionError& e) {
    val out = failure(e.what());
    out.set("column", e.column());
    return out;
  }
}

val Viewer::colorSteps() const {
  val out = val::array();
  for (const auto& [query, what] : color_ops_) {
    val step = val::array();
    step.call<void>("push", query);
    step.call<void>("push", what);
    out.call<void>("push", step);
  }
  return out;
}

}  // namespace sx3d::wasm
