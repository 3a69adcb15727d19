// The Viewer's selections as the JS API sees them: a query's atoms marked (highlighted) or
// hidden, in their records (render/molecule_geometry.h), so the shaders, the occlusion culler
// and picking all read the same bits.
#include <emscripten/val.h>

#include <cmath>

#include "chem/selection.h"
#include "wasm/js_result.h"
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

val Viewer::fitAtoms(std::string query) {
  if (kind_ != Kind::kMolecule)
    return failure("selections work on a molecule, not on an X3D scene");
  try {
    std::vector<uint32_t> atoms = chem::select_atoms(molecule_, query);
    if (atoms.empty()) return failure("no atoms match '" + query + "'");
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (uint32_t i : atoms) {
      glm::vec3 p(molecule_.atoms[i].x, molecule_.atoms[i].y, molecule_.atoms[i].z);
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
    // Room for the atoms' own radii around their centres (2 A is a large van der Waals).
    float r = glm::length(hi - lo) * 0.5f + 2.0f;
    // The depth range stays the whole molecule's: a range fitted to the selection would put
    // the atoms between it and the eye before the near plane, each a full-screen triangle
    // (4HHB fitted to one heme took minutes a frame on SwiftShader).
    glm::vec3 scene_center = camera_.scene_center;
    float scene_radius = camera_.scene_radius;
    camera_.fit((lo + hi) * 0.5f, r);
    camera_.scene_center = scene_center;
    camera_.scene_radius = scene_radius;
    val out = ok_result();
    out.set("count", atoms.size());
    return out;
  } catch (const chem::SelectionError& e) {
    val out = failure(e.what());
    out.set("column", e.column());
    return out;
  }
}

val Viewer::labels(std::string query, int limit) const {
  val out = val::array();
  if (kind_ != Kind::kMolecule) return out;
  std::vector<uint32_t> atoms;
  try {
    atoms = chem::select_atoms(molecule_, query);
  } catch (const chem::SelectionError&) {
    return val::null();
  }
  for (size_t k = 0; k < atoms.size() && int(k) < limit; ++k) {
    const chem::Atom& a = molecule_.atoms[atoms[k]];
    const chem::Residue& r = molecule_.residue_of(a);
    std::string text = std::string(a.name) + " " + r.name + " " + std::to_string(r.seqnum);
    if (r.icode) text += r.icode;
    const chem::Chain& c = molecule_.chain_of(a);
    if (c.name[0]) text += std::string(" ") + c.name;
    val e = val::object();
    e.set("index", atoms[k]);
    e.set("text", text);
    out.call<void>("push", e);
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
