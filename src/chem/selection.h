// The selection language: a query names a set of atoms of a Molecule. One language for the
// CLI (`shaderx3d info --select`), the page and MUSE rooms, as PyMOL, VMD, NGL and Mol*
// users write it:
//
//   all  none  protein  nucleic  water  ion  ligand  hetero  hydrogen  backbone  sidechain
//   element C N      name CA CB      resname HIS HEM      chain A B      model 2
//   resi 10-20 52A -3:5      serial 100-200 7
//   within 5 of resname HEM      bonded to name SG      same residue as name FE
//   ... and ... or ... not ... ( ... )
//
// Values after a keyword are a list (any of them matches); ranges are inclusive, written
// a-b or a:b (a:b for negative numbers); a residue number may carry its insertion code
// (52A). Words are case-insensitive; element symbols too; names and residue names are
// compared as written. Precedence: not, then and, then or. within, bonded to and same
// residue as take the rest of a primary (a keyword, not ..., or a parenthesised query).
//
// What the classes mean (residue kinds from perceive_bonds):
//   protein, nucleic, water, ion  the residue's kind (AminoAcid, Nucleotide, Water, Ion)
//   ligand    a residue of kind Other: not polymer, water or ion
//   hetero    read from a HETATM record
//   hydrogen  element H or D
//   backbone  N CA C O OXT of amino acids; P OP1 OP2 OP3 O5' C5' C4' O4' C3' O3' C2' O2' C1'
//             of nucleotides
//   sidechain the other atoms of amino acids
//   within D of S   atoms whose centre is at most D Angstrom from an atom of S (S included)
//   bonded to S     atoms with a bond to an atom of S
//   same residue as S   every atom of a residue that has an atom in S
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "chem/molecule.h"

namespace sx3d::chem {

// A query that does not parse: the 1-based column and what was expected there.
class SelectionError : public std::runtime_error {
 public:
  SelectionError(int column, const std::string& message)
      : std::runtime_error("column " + std::to_string(column) + ": " + message),
        column_(column),
        message_(message) {}
  int column() const { return column_; }
  const std::string& message() const { return message_; }

 private:
  int column_;
  std::string message_;
};

// Queries longer than this, or nested deeper (parentheses, not, within, ...), are refused:
// a query is typed by a person, and the parser and evaluator recurse.
inline constexpr size_t kMaxSelectionLength = 4096;
inline constexpr int kMaxSelectionDepth = 64;

struct SelectionNode;  // the parsed query (selection.cpp)

class Selection {
 public:
  Selection();
  Selection(Selection&&) noexcept;
  Selection& operator=(Selection&&) noexcept;
  ~Selection();
  const SelectionNode& root() const { return *root_; }

 private:
  friend Selection parse_selection(std::string_view query);
  std::unique_ptr<SelectionNode> root_;
};

// Throws SelectionError.
Selection parse_selection(std::string_view query);

// One byte per atom of mol: 1 when the atom is selected.
std::vector<uint8_t> select_mask(const Molecule& mol, const Selection& selection);
// The selected atoms' indices, ascending. Throws SelectionError for a query that does not
// parse.
std::vector<uint32_t> select_atoms(const Molecule& mol, std::string_view query);

}  // namespace sx3d::chem
