// The molecule model: plain data in flat arrays, in the spirit of gemmi, and the free
// functions that read it from bytes, find its bonds and write it out.
//
// Layout. A Molecule owns five flat vectors. The hierarchy is by index ranges, and every
// level is contiguous in the level below it:
//   models[m].chain_begin..chain_end      -> chains
//   chains[c].residue_begin..residue_end  -> residues
//   residues[r].atom_begin..atom_end      -> atoms
// and each child stores its parent's index (atom.residue, residue.chain, chain.model), so
// "which residue/chain/model is this atom in" is two loads. A Chain is a contiguous run of
// residues: a PDB file that lists chain A's waters after other chains gives two Chain
// entries named "A" (gemmi does the same).
//
// Memory. No per-atom heap or string allocation: names are fixed char arrays, NUL
// terminated. sizeof(Atom) == 40, sizeof(Residue) == 32, sizeof(Bond) == 12. A protein has
// about 8 atoms per residue and 1.05 bonds per atom, so model plus bonds costs about
// 40 + 32/8 + 12*1.05 = 57 bytes per atom (bench_chem reports the measured figure).
//
// Bytes in, molecule out: nothing here touches files. gzip is inflated before (base/io.h in
// native code, the browser on the page). Every reader throws sx3d::ParseError with
// file:line:column on bad input.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "chem/elements.h"

namespace sx3d::chem {

// Copies s into a fixed array, NUL terminated; throws nothing, the readers check lengths.
// The padding is one fixed-size store; names compare as whole arrays (builder.cpp).
template <size_t N>
void set_name(char (&dst)[N], std::string_view s) {
  size_t n = s.size() < N - 1 ? s.size() : N - 1;
  std::memset(dst, 0, N);
  for (size_t i = 0; i < n; ++i) dst[i] = s[i];
}

enum AtomFlags : uint8_t {
  kHetatm = 1,        // read from a HETATM record (mmCIF group_PDB HETATM)
  kNameColumn13 = 2,  // PDB: the name started in column 13 (e.g. "FE  ", "HG21"), else 14
  kMoved = 4,         // moved by an edit (edit.h): a PDB save rewrites its coordinates
};

struct Atom {
  float x = 0, y = 0, z = 0;  // Cartesian, Angstrom
  float occupancy = 1;
  float b_iso = 0;        // temperature factor, Angstrom^2
  int32_t serial = 0;     // as in the file (hybrid-36 decoded); mmCIF: _atom_site.id
  uint32_t residue = 0;   // index into Molecule::residues
  char name[8] = {};      // "CA", "O5'", trimmed; up to 7 characters
  ElementId element = 0;  // index into the element table (elements.h), 0 = unknown "X"
  char altloc = '\0';     // '\0' when none
  int8_t charge = 0;      // formal charge, -9..9 in PDB
  uint8_t flags = 0;      // AtomFlags

  bool is_het() const { return flags & kHetatm; }
};

struct Residue {
  char name[8] = {};   // "ALA", "HOH", "DA"; CCD ids are up to 5 characters
  int32_t seqnum = 0;  // PDB resSeq / mmCIF auth_seq_id
  char icode = '\0';   // insertion code, '\0' when none
  uint8_t kind = 0;    // ResidueKind, set by perceive_bonds (0 before)
  uint16_t unused = 0;
  uint32_t chain = 0;                     // index into Molecule::chains
  uint32_t atom_begin = 0, atom_end = 0;  // range in Molecule::atoms
  // PDB segID (columns 73-76), trimmed, NUL-padded, not NUL-terminated when 4 long: use
  // segment_id(). Part of the residue's identity, as in gemmi (a new segID starts a new
  // residue). Empty for mmCIF, which has no such item.
  char segment[4] = {};

  uint32_t atom_count() const { return atom_end - atom_begin; }
  std::string_view segment_id() const {
    size_t n = 0;
    while (n < sizeof segment && segment[n]) ++n;
    return std::string_view(segment, n);
  }
};

enum class ResidueKind : uint8_t {
  Unknown = 0,  // not yet perceived
  AminoAcid,    // one of the 20 (and variants) with a template
  Nucleotide,   // A C G U DA DC DG DT DI (and N/DN)
  Water,        // HOH, WAT, DOD, H2O
  Ion,          // single-atom ions (NA, CL, ZN, ...)
  Other,        // ligands and unknown residues: bonds by distance
};

// An amino acid or a nucleotide: what a cartoon and a polymer surface draw.
inline bool is_polymer(const Residue& r) {
  auto kind = static_cast<ResidueKind>(r.kind);
  return kind == ResidueKind::AminoAcid || kind == ResidueKind::Nucleotide;
}

struct Chain {
  char name[8] = {};   // PDB chainID / mmCIF auth_asym_id
  uint32_t model = 0;  // index into Molecule::models
  uint32_t residue_begin = 0, residue_end = 0;
};

struct Model {
  int32_t number = 1;  // MODEL serial / pdbx_PDB_model_num; 1 when the file has none
  uint32_t chain_begin = 0, chain_end = 0;
};

enum class BondOrder : uint8_t { Single = 1, Double = 2, Triple = 3, Aromatic = 4 };

enum class BondSource : uint8_t {
  Conect = 0,    // PDB CONECT record
  Template = 1,  // standard residue template (or _chem_comp_bond of the file)
  Link = 2,      // peptide C-N, phosphodiester O3'-P or disulfide SG-SG between residues
  Distance = 3,  // the distance criterion (ligands, unknown residues, hydrogens)
  File = 4,      // stated by the file: CML bondArray, mmCIF _struct_conn
};

struct Bond {
  uint32_t a = 0, b = 0;  // atom indices, a < b
  BondOrder order = BondOrder::Single;
  BondSource source = BondSource::Distance;
  uint16_t unused = 0;
};

// Unit cell (CRYST1 / _cell / CML crystal). Lengths in Angstrom, angles in degrees.
struct Cell {
  float a = 0, b = 0, c = 0;
  float alpha = 90, beta = 90, gamma = 90;
  bool present = false;
  char space_group[16] = {};  // "P 21 21 21"
};

// A PDB record the model does not interpret (HEADER, REMARK, HELIX, SEQRES, ANISOU, TER,
// ...), kept verbatim so that a later save writes it back in place. The text lives in
// Molecule::kept_text (one buffer, no allocation per record); CRLF and trailing '\n' are
// stripped.
struct KeptRecord {
  uint32_t offset = 0, length = 0;  // in Molecule::kept_text
  uint32_t atoms_before = 0;        // how many atoms were read before this record
};

enum class Format : uint8_t { Unknown, Pdb, Mmcif, Cml, Sdf };

// A bond of a component as the file defines it (mmCIF _chem_comp_bond): perceive_bonds uses
// these as templates for residues of that name that have no built-in template.
struct ComponentBond {
  char component[8] = {};
  char atom1[8] = {};
  char atom2[8] = {};
  BondOrder order = BondOrder::Single;
};

// A helix or a strand as the file states it, from its first residue to its last, each named
// as Chain::name, Residue::seqnum and Residue::icode name it: mmCIF _struct_conf (HELX* rows)
// and _struct_sheet_range, our CML's sx:secondaryStructure list. A PDB file's HELIX and SHEET
// records stay kept records (write_pdb writes them back verbatim); secondary.h reads both.
struct SecondaryRange {
  char chain[8] = {};
  char end_chain[8] = {};
  int32_t seqnum = 0, end_seqnum = 0;
  char icode = '\0', end_icode = '\0';
  bool strand = false;      // a strand (sheet range), else a helix
  uint8_t helix_class = 0;  // helices: the PDB class 1-10 (1 alpha, 3 pi, 5 3-10), 0 if none
};

struct Molecule {
  std::string name;  // the input's name, for messages ("1crn.pdb")
  Format format = Format::Unknown;
  std::vector<Model> models;
  std::vector<Chain> chains;
  std::vector<Residue> residues;
  std::vector<Atom> atoms;
  std::vector<Bond> bonds;
  Cell cell;
  std::string id_code;  // PDB HEADER idCode / mmCIF _entry.id
  std::string title;    // TITLE (joined) / _struct.title / CML molecule title
  std::string kept_text;
  std::vector<KeptRecord> kept;
  std::vector<ComponentBond> component_bonds;
  std::vector<SecondaryRange> secondary_ranges;  // mmCIF and CML; PDB: in `kept`
  // What the reader read past or changed and the user should know ("file:line: what"): a
  // CONECT record it could not read, a bond too long to be one, bytes that were not UTF-8.
  // The CLI prints them to stderr; at most kMaxWarnings, then one saying more were left out.
  std::vector<std::string> warnings;
  // The input text, when read with ReadOptions::keep_source (PDB only), so that a save
  // (write.h) writes every record no edit touched byte for byte. atom_lines[i] is the offset
  // in `source` of atom i's ATOM/HETATM line, kNoLine for an atom an edit added;
  // deleted_lines the offsets of the lines of atoms an edit deleted, ascending. All three are
  // empty otherwise. Cost: the file's size (about 81 bytes per atom) plus 4 bytes per atom.
  std::string source;
  std::vector<uint32_t> atom_lines;
  std::vector<uint32_t> deleted_lines;
  // Models the file holds, read or not (PDB MODEL records, SD records); 0 for files without
  // models (mmCIF, CML, a PDB file without MODEL). The page says when it shows one of many.
  size_t models_in_file = 0;

  const Residue& residue_of(const Atom& atom) const { return residues[atom.residue]; }
  const Chain& chain_of(const Atom& atom) const { return chains[residues[atom.residue].chain]; }
  const Model& model_of(const Atom& atom) const {
    return models[chains[residues[atom.residue].chain].model];
  }
  std::string_view kept_line(const KeptRecord& r) const {
    return std::string_view(kept_text).substr(r.offset, r.length);
  }
};

inline constexpr size_t kMaxWarnings = 20;
inline constexpr uint32_t kNoLine = UINT32_MAX;  // Molecule::atom_lines: no line in the source

inline constexpr int kFirstModel = -1;  // ReadOptions::model: the first model in the file
inline constexpr int kAllModels = 0;    // ReadOptions::model: every model

struct ReadOptions {
  // kFirstModel, kAllModels, or a model number (MODEL serial / pdbx_PDB_model_num).
  int model = kFirstModel;
  // false: per residue, keep atoms without altloc plus the altloc with the highest summed
  // occupancy (ties: the first seen). true: keep every altloc; bonds never join two
  // different altlocs.
  bool all_altlocs = false;
  // PDB: keep the input in Molecule::source with each atom's line, so that write_pdb keeps
  // the records no edit touched byte for byte (the page and `shaderx3d edit` set it).
  bool keep_source = false;
};

// Readers. `name` is used only in error messages (file:line:column) and Molecule::name.
// read_pdb: wwPDB format 3.3 columns, short lines, CRLF, hybrid-36 serials and resSeq,
// Open Babel's shifted six-digit serials (detected and read right), CONECT to bonds.
Molecule read_pdb(std::string_view bytes, const std::string& name, const ReadOptions& options = {});
// read_mmcif: _atom_site, _cell, _struct_conn (to bonds, source File) and _chem_comp_bond
// (used as templates for the residues it names, source Template).
Molecule read_mmcif(std::string_view bytes, const std::string& name,
                    const ReadOptions& options = {});
// read_cml: our CML (lossless), Open Babel's (also crystal + xFract), CML 1 (Polys style).
Molecule read_cml(std::string_view bytes, const std::string& name, const ReadOptions& options = {});
// read_sdf: MDL molfiles and SD files, V2000 and V3000; each SD record is a model (sdf.cpp).
Molecule read_sdf(std::string_view bytes, const std::string& name, const ReadOptions& options = {});

// Picks the reader by the name's extension (.pdb .ent .cif .mmcif .cml .xml .sdf .sd .mol,
// ".gz" already stripped by the caller) and, failing that, by the content.
Format guess_format(std::string_view bytes, const std::string& name);
Molecule read_molecule(std::string_view bytes, const std::string& name,
                       const ReadOptions& options = {});

struct PerceiveOptions {
  // Bond when d <= rA + rB - 0.08*|ENa - ENb| + tolerance (the dissertation's criterion
  // with Cordero covalent radii and Pauling electronegativities) and d >= min_distance.
  float tolerance = 0.45f;
  float min_distance = 0.4f;
  // Guess double/triple/aromatic bonds of ligands from bond lengths (heuristic).
  bool guess_ligand_orders = true;
};

// Adds the bonds the file did not state, in this order: (CONECT and file bonds already
// present are kept), residue templates, peptide and phosphodiester links, disulfides,
// the distance criterion on a uniform grid for everything else, hydrogens to their nearest
// heavy atom. Never bonds across models or between different altlocs. Sorts bonds by (a, b).
// Linear in atoms. Sets Residue::kind.
void perceive_bonds(Molecule& mol, const PerceiveOptions& options = {});

// read_molecule + perceive_bonds: what the CLI and the page call.
Molecule load_molecule(std::string_view bytes, const std::string& name,
                       const ReadOptions& options = {});

struct CmlOptions {
  // Write the sx:* attributes and records that make PDB -> CML -> Molecule lossless.
  bool pdb_fields = true;
};

// CML in the namespace http://www.xml-cml.org/schema, valid against the CML schema.
// Lossless: the PDB fields CML has no place for are attributes in the namespace
// http://shaderx3d.org/ns/pdb (prefix sx), which the schema allows (anyAttribute ##other);
// see src/chem/README.md.
std::string write_cml(const Molecule& mol, const CmlOptions& options = {});

// Counts for `shaderx3d info` and the tests.
struct Summary {
  size_t atoms = 0, heavy_atoms = 0, hydrogens = 0, residues = 0, models = 0;
  // Chains by chain ID (distinct names per model, summed over models), and the chain
  // entries of the model ("segments": one chain ID's polymer, ligands and waters are often
  // separate runs, and mmCIF starts one per label_asym_id).
  size_t chains = 0, segments = 0;
  size_t bonds = 0;
  size_t bonds_by_source[5] = {};                        // indexed by BondSource
  size_t bonds_by_order[5] = {};                         // indexed by BondOrder (0 unused)
  std::vector<std::pair<std::string, size_t>> elements;  // symbol -> count, by symbol
};
Summary summarize(const Molecule& mol);

const char* bond_source_name(BondSource source);  // "conect", "template", ...
const char* bond_order_name(BondOrder order);     // "single", "double", "triple", "aromatic"

}  // namespace sx3d::chem
