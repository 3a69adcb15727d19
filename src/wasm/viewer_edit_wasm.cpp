// The Viewer's undoable edits, saves and measurements as the JS API sees them: every change of
// the molecule goes through chem::apply (chem/edit_history.h), so undo gives back exactly the
// molecule before, and the GPU records are rebuilt from it.
#include <emscripten/val.h>

#include <cmath>

#include "base/error.h"
#include "chem/fragments.h"
#include "chem/measure.h"
#include "chem/selection.h"
#include "chem/write.h"
#include "wasm/js_result.h"
#include "wasm/viewer.h"

namespace sx3d::wasm {
namespace {

using emscripten::val;

const char* kind_name(chem::EditKind k) {
  switch (k) {
    case chem::EditKind::Move:
      return "move";
    case chem::EditKind::AddAtom:
      return "add";
    case chem::EditKind::AddFragment:
      return "fragment";
    case chem::EditKind::Delete:
      return "delete";
    case chem::EditKind::Record:
      return "record";
  }
  return "record";
}

constexpr const char* kNoMolecule = "edits work on a molecule, not on an X3D scene";

}  // namespace

val Viewer::commitMove(int atom, float x, float y, float z) {
  if (kind_ != Kind::kMolecule) return failure(kNoMolecule);
  if (atom < 0 || size_t(atom) >= molecule_.atoms.size())
    return failure("move: atom " + std::to_string(atom) + " does not exist");
  // The atom is where the drag left it; the edit remembers where it was.
  chem::Atom now = molecule_.atoms[size_t(atom)];
  chem::Edit e = chem::move_edit({uint32_t(atom)}, {{now.x, now.y, now.z}});
  chem::Atom& a = molecule_.atoms[size_t(atom)];
  a.x = x, a.y = y, a.z = z;
  chem::apply(molecule_, history_, std::move(e));  // back to where the drag left it
  val out = val::object();
  out.set("ok", true);
  return out;
}

val Viewer::deleteAtoms(std::string query) {
  if (kind_ != Kind::kMolecule) return failure(kNoMolecule);
  try {
    std::vector<uint32_t> atoms = chem::select_atoms(molecule_, query);
    if (atoms.empty()) return failure("delete: '" + query + "' selects no atom");
    if (atoms.size() == molecule_.atoms.size()) return failure("delete: that would leave no atom");
    chem::apply(molecule_, history_, chem::delete_edit(atoms));
    highlight_ = -1;
    make_current();
    geometry_.atoms.clear();  // indices moved: no mark or hidden bit stays on another atom
    rebuild_molecule_geometry();
    val out = val::object();
    out.set("ok", true);
    out.set("count", atoms.size());
    return out;
  } catch (const chem::SelectionError& e) {
    val out = failure(e.what());
    out.set("column", e.column());
    return out;
  } catch (const std::exception& e) {
    return failure(e.what());
  }
}

val Viewer::addFragment(std::string name, int anchor) {
  if (kind_ != Kind::kMolecule) return failure(kNoMolecule);
  if (anchor < 0 || size_t(anchor) >= molecule_.atoms.size())
    return failure("fragment: pick the atom to bond it to first");
  try {
    const chem::Edit& e = chem::apply(molecule_, history_, chem::fragment_edit(name, anchor));
    val out = val::object();
    out.set("ok", true);
    out.set("first", e.first_added);
    out.set("count", e.added);
    make_current();
    rebuild_molecule_geometry();
    return out;
  } catch (const std::exception& e) {
    return failure(e.what());
  }
}

val Viewer::fragmentNames() const {
  val out = val::array();
  size_t i = 0;
  for (std::string_view n : chem::fragment_names()) out.set(i++, std::string(n));
  return out;
}

val Viewer::undo() {
  return history_step(true);
}

val Viewer::redo() {
  return history_step(false);
}

val Viewer::history_step(bool back) {
  if (kind_ != Kind::kMolecule) return failure(kNoMolecule);
  const chem::Edit* e = back ? chem::undo(molecule_, history_) : chem::redo(molecule_, history_);
  if (!e) return failure(back ? "nothing to undo" : "nothing to redo");
  val out = ok_result();
  out.set("kind", std::string(kind_name(e->kind)));
  highlight_ = -1;
  make_current();
  if (e->kind != chem::EditKind::Move) geometry_.atoms.clear();  // indices moved: no bits stay
  rebuild_molecule_geometry();
  return out;
}

val Viewer::save(std::string format) const {
  if (kind_ != Kind::kMolecule) return failure("saving writes a molecule; this is an X3D scene");
  chem::Format f = format == "pdb"                        ? chem::Format::Pdb
                   : format == "cif" || format == "mmcif" ? chem::Format::Mmcif
                   : format == "cml"                      ? chem::Format::Cml
                   : format == "sdf" || format == "mol"   ? chem::Format::Sdf
                                                          : chem::Format::Unknown;
  if (f == chem::Format::Unknown)
    return failure("unknown format '" + format + "' (pdb, cif, cml, sdf)");
  try {
    val out = val::object();
    out.set("ok", true);
    out.set("text", chem::write_molecule(molecule_, f));
    return out;
  } catch (const std::exception& e) {
    return failure(e.what());
  }
}

val Viewer::measure(val atoms) const {
  if (kind_ != Kind::kMolecule) return failure(kNoMolecule);
  std::vector<uint32_t> a;
  unsigned n = atoms.isArray() ? atoms["length"].as<unsigned>() : 0;
  for (unsigned i = 0; i < n; ++i) {
    int k = atoms[i].as<int>();
    if (k < 0 || size_t(k) >= molecule_.atoms.size())
      return failure("measure: atom " + std::to_string(k) + " does not exist");
    a.push_back(uint32_t(k));
  }
  try {
    double v = a.size() == 2   ? chem::distance(molecule_, a[0], a[1])
               : a.size() == 3 ? chem::angle(molecule_, a[0], a[1], a[2])
               : a.size() == 4 ? chem::dihedral(molecule_, a[0], a[1], a[2], a[3])
                               : NAN;
    if (std::isnan(v))
      return failure("measure takes 2 atoms (distance), 3 (angle) or 4 (dihedral)");
    val out = val::object();
    out.set("ok", true);
    out.set("value", v);
    out.set("unit", std::string(a.size() == 2 ? "Å" : "°"));
    return out;
  } catch (const std::exception& e) {
    return failure(e.what());
  }
}

}  // namespace sx3d::wasm
