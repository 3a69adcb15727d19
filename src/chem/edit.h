// The edits a person makes on the page, and MUSE replays in every member's page: move an
// atom, add one bonded to another, delete atoms. Fragments (methyl, the amino acids, ...)
// are in fragments.h, undo and redo of all of these in edit_history.h. Free functions on the
// Molecule that keep its invariants (contiguous index ranges, bonds sorted by (a, b)), so the
// writers and the renderer need nothing special for an edited molecule. Each throws sx3d::Error on
// an atom index or element that does not exist, and changes nothing then.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "chem/molecule.h"

namespace sx3d::chem {

struct Position {
  float x = 0, y = 0, z = 0;
};

// Sets the atom's coordinates and marks it kMoved (a PDB save rewrites its line).
void move_atom(Molecule& mol, uint32_t atom, Position to);

// Appends an atom of `element` at `at`, bonded (single, source File: the person stated it) to
// `bond_to` when given. Added atoms are HETATM records of one residue UNL ("unknown ligand"
// in the wwPDB's Chemical Component Dictionary) at the end of the last chain, named by
// element and count ("C1", "O2"), with serials after the largest in the molecule. An empty
// molecule gets model 1, chain A. Returns the new atom's index. `bond_to` must be in the last
// model (added atoms join it; a bond never joins two models).
uint32_t add_atom(Molecule& mol, ElementId element, Position at,
                  std::optional<uint32_t> bond_to = std::nullopt);

// The serial the next added atom gets: one past every serial of the molecule's atoms and of
// the atoms deleted from its kept source, so that no CONECT record of the input names it.
int32_t next_serial(const Molecule& mol);

// Where a new atom of `element` bonded to `anchor` goes: the sum of the two covalent radii
// away, in the direction a tetrahedral or trigonal atom has free, away from the anchor's
// neighbours: with one neighbour at 109.5 degrees to it, anti to a neighbour of that
// neighbour; with two, in their plane at 120 to both when their angle is trigonal (over
// 115), else at a free tetrahedral corner out of their plane; with three or more opposite
// their mean direction (along the plane's normal when they are planar); along +x when the
// anchor has none.
Position place_bonded_atom(const Molecule& mol, uint32_t anchor, ElementId element);

// What delete_atoms removed and what it renumbered: enough for undelete to put the molecule
// back exactly as it was (every field of every vector).
struct Deletion {
  std::vector<uint32_t> atoms;           // the deleted atoms' indices before, ascending
  std::vector<Atom> atom_data;           // those atoms
  std::vector<uint32_t> atom_lines;      // their Molecule::atom_lines entries (when kept)
  std::vector<uint32_t> bond_positions;  // the deleted bonds' positions in Molecule::bonds
  std::vector<Bond> bond_data;
  // The hierarchy and the kept records' atom counts before: a deletion renumbers every
  // level. Residues cost 32 bytes per residue (about 4 per atom), the rest is small.
  std::vector<Model> models;
  std::vector<Chain> chains;
  std::vector<Residue> residues;
  std::vector<uint32_t> kept_atoms_before;
  std::vector<uint32_t> deleted_lines;
};

// Deletes the atoms (any order, repeats allowed) and every bond they are in. Later atoms and
// bonds move down, keeping their order, so every index stays consistent; residues, chains
// and models left empty go; kept records keep their place among the atoms left. A PDB save
// of a molecule read with keep_source leaves the deleted atoms' lines out. Throws
// sx3d::Error on an index that does not exist, before changing anything.
Deletion delete_atoms(Molecule& mol, std::vector<uint32_t> atoms);
// The atoms a selection query (selection.h) names; throws SelectionError for a query that
// does not parse.
Deletion delete_selected(Molecule& mol, std::string_view query);
// Undoes delete_atoms: `mol` must be as delete_atoms left it.
void undelete(Molecule& mol, const Deletion& deletion);

// The sizes of a molecule before atoms are appended (add_atom, add_fragment), and the last
// residue, chain and model, which an append may extend: truncate_to(mol, mark) removes
// everything appended since, with its bonds, and gives back the molecule as it was.
struct AppendMark {
  size_t models = 0, chains = 0, residues = 0, atoms = 0, bonds = 0;
  Model last_model;
  Chain last_chain;
  Residue last_residue;
};
AppendMark append_mark(const Molecule& mol);
// Throws sx3d::Error unless `atom` is in the last model, where added atoms go.
void check_in_last_model(const Molecule& mol, uint32_t atom, const char* what);
void truncate_to(Molecule& mol, const AppendMark& mark);

}  // namespace sx3d::chem
