#include "chem/edit_history.h"

#include <cmath>
#include <string>

#include "base/error.h"
#include "chem/fragments.h"

namespace sx3d::chem {
namespace {

// Runs the edit on mol and fills in what undo needs.
void run(Molecule& mol, Edit& e) {
  switch (e.kind) {
    case EditKind::Move: {
      if (e.atoms.size() != e.to.size())
        throw Error("move: " + std::to_string(e.atoms.size()) + " atoms but " +
                    std::to_string(e.to.size()) + " positions");
      for (size_t i = 0; i < e.atoms.size(); ++i) {
        if (e.atoms[i] >= mol.atoms.size())
          throw Error("move: atom " + std::to_string(e.atoms[i]) +
                      " does not exist (the molecule has " + std::to_string(mol.atoms.size()) +
                      " atoms)");
        if (!std::isfinite(e.to[i].x) || !std::isfinite(e.to[i].y) || !std::isfinite(e.to[i].z))
          throw Error("move: the new position is not a finite number");
      }
      e.moved_from.clear();
      for (uint32_t a : e.atoms) e.moved_from.push_back(mol.atoms[a]);
      for (size_t i = 0; i < e.atoms.size(); ++i) move_atom(mol, e.atoms[i], e.to[i]);
      return;
    }
    case EditKind::AddAtom: {
      if (e.to.size() != 1) throw Error("add: expected one position");
      e.mark = append_mark(mol);
      std::optional<uint32_t> bond_to;
      if (!e.atoms.empty()) bond_to = e.atoms[0];
      e.first_added = add_atom(mol, e.element, e.to[0], bond_to);
      return;
    }
    case EditKind::AddFragment: {
      if (e.atoms.size() != 1) throw Error("add fragment: expected one atom to bond it to");
      const size_t before = mol.atoms.size();
      e.first_added = add_fragment(mol, e.fragment, e.atoms[0]);
      e.added = uint32_t(mol.atoms.size() - before);
      return;
    }
    case EditKind::Delete:
      e.deletion = delete_atoms(mol, e.atoms);
      return;
    case EditKind::Record:
      return;
  }
}

void reverse(Molecule& mol, const Edit& e) {
  switch (e.kind) {
    case EditKind::Move:
      // Backwards, so that an atom listed twice ends as it was first.
      for (size_t i = e.atoms.size(); i-- > 0;) mol.atoms[e.atoms[i]] = e.moved_from[i];
      return;
    case EditKind::AddAtom:
      truncate_to(mol, e.mark);
      return;
    case EditKind::AddFragment: {
      // An amino acid is inserted in its chain, not appended: deleting exactly its atoms
      // renumbers everything back (the Deletion itself is not needed).
      std::vector<uint32_t> atoms(e.added);
      for (uint32_t i = 0; i < e.added; ++i) atoms[i] = e.first_added + i;
      delete_atoms(mol, std::move(atoms));
      return;
    }
    case EditKind::Delete:
      undelete(mol, e.deletion);
      return;
    case EditKind::Record:
      return;
  }
}

}  // namespace

Edit move_edit(std::vector<uint32_t> atoms, std::vector<Position> to) {
  Edit e;
  e.kind = EditKind::Move;
  e.atoms = std::move(atoms);
  e.to = std::move(to);
  return e;
}

Edit add_atom_edit(ElementId element, Position at, std::optional<uint32_t> bond_to) {
  Edit e;
  e.kind = EditKind::AddAtom;
  e.element = element;
  e.to = {at};
  if (bond_to) e.atoms = {*bond_to};
  return e;
}

Edit fragment_edit(std::string name, uint32_t anchor) {
  Edit e;
  e.kind = EditKind::AddFragment;
  e.fragment = std::move(name);
  e.atoms = {anchor};
  return e;
}

Edit delete_edit(std::vector<uint32_t> atoms) {
  Edit e;
  e.kind = EditKind::Delete;
  e.atoms = std::move(atoms);
  return e;
}

Edit record_edit(std::string tag, std::string before, std::string after) {
  Edit e;
  e.kind = EditKind::Record;
  e.tag = std::move(tag);
  e.before = std::move(before);
  e.after = std::move(after);
  return e;
}

const Edit& apply(Molecule& mol, EditHistory& history, Edit edit) {
  run(mol, edit);  // throws before changing anything
  history.undone.clear();
  history.done.push_back(std::move(edit));
  return history.done.back();
}

const Edit* undo(Molecule& mol, EditHistory& history) {
  if (history.done.empty()) return nullptr;
  reverse(mol, history.done.back());
  history.undone.push_back(std::move(history.done.back()));
  history.done.pop_back();
  return &history.undone.back();
}

const Edit* redo(Molecule& mol, EditHistory& history) {
  if (history.undone.empty()) return nullptr;
  run(mol, history.undone.back());
  history.done.push_back(std::move(history.undone.back()));
  history.undone.pop_back();
  return &history.done.back();
}

}  // namespace sx3d::chem
