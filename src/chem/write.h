// Writers: a molecule, edited or not, to PDB, mmCIF and SDF text (CML: write_cml in
// molecule.h). What each keeps, and what our readers then give back:
//
// PDB (write_pdb). For a molecule read from PDB with ReadOptions::keep_source, the input's
// lines in order, each record no edit touched byte for byte (headers, REMARKs, TER, MASTER,
// blank lines, CRLF, the atoms of altlocs and models not read); the line of a moved atom
// with only columns 31-54 (x y z) rewritten; the lines of deleted atoms (with their ANISOU
// and their other altlocs) left out; a CONECT record naming a deleted atom rewritten
// without it (or left out); added atoms' ATOM/HETATM lines after the line of the atom
// before them, their CONECT records before MASTER/END. Otherwise every record from the
// model: the kept records (Molecule::kept) where they were among the atoms, MODEL/ENDMDL
// for several models, CONECT for the bonds the file or a person stated and for the
// distance bonds of HETATM atoms (templates and peptide links are found again on reading).
// Reading it back gives the atoms, elements and coordinates (to 0.001 A, PDB's precision)
// and the bonds.
//
// mmCIF (write_mmcif): one data block, _cell and _symmetry when there is a cell, the
// _atom_site loop (auth_* and label_* items, label_asym_id one per chain entry) with the
// shortest decimals that read back as the same floats, and the stated bonds (CONECT, the
// file's, a person's) as _struct_conn rows (covale, 1_555) with their order; templates,
// links and the distance criterion give the rest again from the same coordinates. No segID
// (mmCIF has none).
//
// SDF (write_sdf): one record per model; V2000 up to 999 atoms and bonds, V3000 beyond
// (V2000's counts are three columns) and for coordinates past V2000's ten columns. Every
// bond with its order (aromatic as 4), charges as M  CHG. A molecule read from SDF gets its
// kept properties and data items back. Coordinates to 0.0001 A.
//
// Each throws sx3d::Error for what the format cannot hold (a coordinate past PDB's 8
// columns, a chain name longer than one character in PDB), naming the atom.
#pragma once

#include <string>

#include "chem/molecule.h"

namespace sx3d::chem {

std::string write_pdb(const Molecule& mol);
std::string write_mmcif(const Molecule& mol);
std::string write_sdf(const Molecule& mol);
// By format: Pdb, Mmcif, Cml (write_cml), Sdf; Unknown throws.
std::string write_molecule(const Molecule& mol, Format format);

}  // namespace sx3d::chem
