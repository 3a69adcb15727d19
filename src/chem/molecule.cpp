#include "chem/molecule.h"

#include <algorithm>
#include <map>

#include "base/error.h"
#include "base/file_kinds.h"

namespace sx3d::chem {

static_assert(sizeof(Atom) == 40, "Atom layout: see the byte budget in molecule.h");
static_assert(sizeof(Residue) == 32, "Residue layout: see the byte budget in molecule.h");
static_assert(sizeof(Bond) == 12, "Bond layout: see the byte budget in molecule.h");

Format guess_format(std::string_view bytes, const std::string& name) {
  switch (file_kind(name)) {
    case FileKind::kPdb:
      return Format::Pdb;
    case FileKind::kMmcif:
      return Format::Mmcif;
    case FileKind::kCml:
      return Format::Cml;
    case FileKind::kSdf:
      return Format::Sdf;
    default:
      break;
  }
  // By content: skip leading blanks and comments.
  size_t i = 0;
  while (i < bytes.size() &&
         (bytes[i] == ' ' || bytes[i] == '\t' || bytes[i] == '\r' || bytes[i] == '\n'))
    ++i;
  std::string_view rest = bytes.substr(i);
  if (rest.substr(0, 1) == "<") return Format::Cml;
  if (rest.substr(0, 5) == "data_" || rest.substr(0, 1) == "#") return Format::Mmcif;
  static const char* kPdbRecords[] = {"HEADER", "ATOM  ", "HETATM", "REMARK", "CRYST1",
                                      "MODEL ", "TITLE ", "COMPND", "EXPDTA"};
  for (const char* r : kPdbRecords)
    if (rest.substr(0, 6) == r) return Format::Pdb;
  // A molfile: its fourth line is the counts line, which ends in V2000 or V3000.
  size_t line_start = 0;
  for (int line = 0; line < 3 && line_start != std::string_view::npos; ++line) {
    line_start = bytes.find('\n', line_start);
    if (line_start != std::string_view::npos) ++line_start;
  }
  if (line_start != std::string_view::npos) {
    std::string_view counts = bytes.substr(line_start, bytes.find('\n', line_start) - line_start);
    if (counts.find("V2000") != std::string_view::npos ||
        counts.find("V3000") != std::string_view::npos)
      return Format::Sdf;
  }
  return Format::Unknown;
}

Molecule read_molecule(std::string_view bytes, const std::string& name,
                       const ReadOptions& options) {
  switch (guess_format(bytes, name)) {
    case Format::Pdb:
      return read_pdb(bytes, name, options);
    case Format::Mmcif:
      return read_mmcif(bytes, name, options);
    case Format::Cml:
      return read_cml(bytes, name, options);
    case Format::Sdf:
      return read_sdf(bytes, name, options);
    default:
      throw ParseError(SourceLocation{name, 1, 1},
                       "expected a PDB, mmCIF, CML or SDF file (by its extension .pdb .ent "
                       ".cif .mmcif .cml .xml .sdf .sd .mol, or by its content)");
  }
}

Molecule load_molecule(std::string_view bytes, const std::string& name,
                       const ReadOptions& options) {
  Molecule mol = read_molecule(bytes, name, options);
  perceive_bonds(mol);
  return mol;
}

Summary summarize(const Molecule& mol) {
  Summary s;
  s.atoms = mol.atoms.size();
  s.residues = mol.residues.size();
  s.segments = mol.chains.size();
  for (const Model& m : mol.models) {
    std::vector<std::string_view> names;
    for (uint32_t c = m.chain_begin; c < m.chain_end; ++c) names.emplace_back(mol.chains[c].name);
    std::sort(names.begin(), names.end());
    s.chains += static_cast<size_t>(std::unique(names.begin(), names.end()) - names.begin());
  }
  s.models = mol.models.size();
  s.bonds = mol.bonds.size();
  size_t counts[kElementCount] = {};
  for (const Atom& a : mol.atoms) {
    ++counts[a.element < kElementCount ? a.element : 0];
    if (is_hydrogen(a.element)) ++s.hydrogens;
  }
  s.heavy_atoms = s.atoms - s.hydrogens;
  for (const Bond& b : mol.bonds) {
    ++s.bonds_by_source[static_cast<int>(b.source) % 5];
    ++s.bonds_by_order[static_cast<int>(b.order) % 5];
  }
  for (int e = 0; e < kElementCount; ++e)
    if (counts[e])
      s.elements.emplace_back(element_info(static_cast<ElementId>(e)).symbol, counts[e]);
  std::sort(s.elements.begin(), s.elements.end());
  return s;
}

const char* bond_source_name(BondSource source) {
  switch (source) {
    case BondSource::Conect:
      return "conect";
    case BondSource::Template:
      return "template";
    case BondSource::Link:
      return "link";
    case BondSource::Distance:
      return "distance";
    case BondSource::File:
      return "file";
  }
  return "?";
}

const char* bond_order_name(BondOrder order) {
  switch (order) {
    case BondOrder::Single:
      return "single";
    case BondOrder::Double:
      return "double";
    case BondOrder::Triple:
      return "triple";
    case BondOrder::Aromatic:
      return "aromatic";
  }
  return "?";
}

}  // namespace sx3d::chem
