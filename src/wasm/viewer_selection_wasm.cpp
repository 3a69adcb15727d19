// The Viewer's selections as the JS API sees them: a query's atoms marked (highlighted) or
// hidden, in their records (render/molecule_geometry.h), so the shaders, the occlusion culler
// and picking all read the same bits.
#include <emscripten/val.h>

#include "chem/selection.h"
#include "wasm/viewer.h"

namespace sx3d::wasm {
namespace {

using emscripten::val;

std::optional<uint32_t> flag_bit(const std::string& flag) {
  if (flag == "marked") return render::AtomRecord::kMarked;
  if (flag == "hidden") return render::AtomRecord::kHidden;
  return std::nullopt;
}

}  // namespace

val Viewer::setAtomFlag(std::string query, std::string flag, bool on) {
  val out = val::object();
  out.set("ok", false);
  std::optional<uint32_t> bit = flag_bit(flag);
  if (!bit) {
    out.set("error", "unknown atom flag '" + flag + "' (marked, hidden)");
    return out;
  }
  if (kind_ != Kind::kMolecule) {
    out.set("error", std::string("selections work on a molecule, not on an X3D scene"));
    return out;
  }
  try {
    std::vector<uint32_t> atoms = chem::select_atoms(molecule_, query);
    for (uint32_t i : atoms) geometry_.atoms[i].set_flag(*bit, on);
    make_current();
    std::string unused;  // the same number of records as shown
    molecule_renderer_->upload(geometry_, unused);
    out.set("ok", true);
    out.set("count", atoms.size());
  } catch (const chem::SelectionError& e) {
    out.set("error", std::string(e.what()));
    out.set("column", e.column());
  }
  return out;
}

int Viewer::countAtomFlag(std::string flag) const {
  std::optional<uint32_t> bit = flag_bit(flag);
  if (!bit) return -1;
  int n = 0;
  for (const render::AtomRecord& a : geometry_.atoms) n += (a.class_and_radius & *bit) != 0;
  return n;
}

}  // namespace sx3d::wasm
