// Undo and redo: every edit (move, add an atom, add a fragment, delete) as a reversible
// record in an edit log, and the page's own changes (style, colour, label, shader) as opaque
// records in the same log, so that one Ctrl+Z steps back through both in order.
//
//   chem::EditHistory history;
//   chem::apply(mol, history, chem::move_edit({12}, {{1.5f, 2, 3}}));
//   chem::apply(mol, history, chem::fragment_edit("methyl", 12));
//   chem::apply(mol, history, chem::record_edit("colour", R"({"chain A": "red"})",
//                                               R"({"chain A": "blue"})"));
//   const chem::Edit* e = chem::undo(mol, history);  // the record: the page applies e->before
//   chem::undo(mol, history);                         // the methyl is gone
//   chem::redo(mol, history);                         // and back, at the same indices
//
// Undo restores the molecule exactly: every field of every atom, bond, residue, chain,
// model and kept record is as it was before the edit (the tests compare them all). Redo runs
// the edit again on that exact state, so it gives the same result as the first time. A new
// edit clears the redo list. The log is unbounded; a caller that wants a limit drops the
// oldest entries of `done` (they need nothing from each other but order).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "chem/edit.h"
#include "chem/molecule.h"

namespace sx3d::chem {

enum class EditKind : uint8_t {
  Move,         // atoms to new positions: a drag is one Move, applied when it ends
  AddAtom,      // add_atom (edit.h)
  AddFragment,  // add_fragment (fragments.h)
  Delete,       // delete_atoms (edit.h)
  Record,       // the caller's own change, opaque here: undo and redo only hand it back
};

struct Edit {
  EditKind kind = EditKind::Record;
  // Move: the atoms moved, `to` their new positions. Delete: the atoms deleted. AddAtom: the
  // atom bonded to, or empty. AddFragment: the anchor.
  std::vector<uint32_t> atoms;
  std::vector<Position> to;
  ElementId element = kUnknownElement;  // AddAtom: its element, placed at `to[0]`
  std::string fragment;                 // AddFragment: the fragment's name
  // Record: what changed (the caller's tag, e.g. "colour") and its state before and after,
  // in any text the caller writes (the page writes JSON). Undo hands back the record and the
  // caller applies `before`; redo, `after`.
  std::string tag, before, after;

  // Set by apply(): what undo needs.
  std::vector<Atom> moved_from;  // Move: the atoms as they were
  Deletion deletion;             // Delete
  AppendMark mark;               // AddAtom: the molecule's sizes before
  uint32_t first_added = 0;      // AddAtom, AddFragment: the index of the first atom added
  uint32_t added = 0;            // AddFragment: how many atoms it added from there
};

Edit move_edit(std::vector<uint32_t> atoms, std::vector<Position> to);
Edit add_atom_edit(ElementId element, Position at, std::optional<uint32_t> bond_to = std::nullopt);
Edit fragment_edit(std::string name, uint32_t anchor);
Edit delete_edit(std::vector<uint32_t> atoms);
Edit record_edit(std::string tag, std::string before, std::string after);

struct EditHistory {
  std::vector<Edit> done;    // applied, oldest first: undo takes the last
  std::vector<Edit> undone;  // undone, redo takes the last
};

// Applies the edit to `mol` (a Record changes nothing in it), appends it to history.done and
// clears history.undone. Returns the recorded edit. Throws what the edit throws (a bad atom
// index, an unknown fragment, a non-finite position), with nothing changed or recorded.
const Edit& apply(Molecule& mol, EditHistory& history, Edit edit);
// Undoes the last applied edit and moves it to `undone`; returns it, or nullptr when there
// is nothing to undo. `mol` must be the molecule the edits were applied to, unchanged since.
const Edit* undo(Molecule& mol, EditHistory& history);
// Applies the last undone edit again; nullptr when there is none.
const Edit* redo(Molecule& mol, EditHistory& history);

}  // namespace sx3d::chem
