// write_sdf and write_molecule (see write.h).
#include <cstdio>
#include <string>
#include <vector>

#include "base/error.h"
#include "chem/builder.h"
#include "chem/write.h"

namespace sx3d::chem {
namespace {

using detail::append_float;
using detail::append_int;

int bond_type(BondOrder o) {
  return o == BondOrder::Aromatic ? 4 : static_cast<int>(o);
}

// V2000 charge codes (columns 37-39): +3..+1 are 1..3, -1..-3 are 5..7; others only in
// M  CHG, which readers take over the codes.
int charge_code(int q) {
  return q >= 1 && q <= 3 ? 4 - q : q <= -1 && q >= -3 ? 4 - q : 0;
}

// V2000 holds at most 999 atoms and bonds (three columns each).
constexpr size_t kV2000Max = 999;

}  // namespace

std::string write_sdf(const Molecule& mol) {
  std::string out;
  out.reserve(mol.atoms.size() * 72 + mol.bonds.size() * 24 + 1024);
  const bool from_sdf = mol.format == Format::Sdf;
  size_t k = 0;  // kept records (a molecule read from SDF)
  for (size_t m = 0; m < mol.models.size(); ++m) {
    const Model& model = mol.models[m];
    if (model.chain_begin == model.chain_end) continue;
    const uint32_t begin = mol.residues[mol.chains[model.chain_begin].residue_begin].atom_begin;
    const uint32_t end = mol.residues[mol.chains[model.chain_end - 1].residue_end - 1].atom_end;
    std::vector<const Bond*> bonds;
    // A record holds the bonds within its model (the readers make no others).
    for (const Bond& b : mol.bonds)
      if (b.a >= begin && b.b < end) bonds.push_back(&b);
    std::vector<std::string_view> properties, data;
    for (; from_sdf && k < mol.kept.size() && mol.kept[k].atoms_before <= end; ++k) {
      std::string_view line = mol.kept_line(mol.kept[k]);
      (line.substr(0, 3) == "M  " ? properties : data).push_back(line);
    }
    // Header: name, program (columns 3-10) and "3D" (21-22), comment.
    std::string title = !mol.title.empty()     ? mol.title
                        : !mol.id_code.empty() ? mol.id_code
                                               : mol.name;
    if (title.size() > 80) title.resize(80);
    for (char& c : title)
      if (c == '\n' || c == '\r') c = ' ';
    out += title + "\n  shaderx3          3D\n\n";
    const size_t n = end - begin;
    char buf[160];
    // V2000's coordinates are %10.4f: -9999.9999 to 99999.9999; past that V3000 too.
    bool fits = n <= kV2000Max && bonds.size() <= kV2000Max;
    for (uint32_t i = begin; i < end && fits; ++i)
      for (float v : {mol.atoms[i].x, mol.atoms[i].y, mol.atoms[i].z})
        fits = fits && v > -9999.99995f && v < 99999.99995f;
    if (fits) {
      std::snprintf(buf, sizeof buf, "%3zu%3zu  0  0  0  0  0  0  0  0999 V2000\n", n,
                    bonds.size());
      out += buf;
      for (uint32_t i = begin; i < end; ++i) {
        const Atom& a = mol.atoms[i];
        std::snprintf(buf, sizeof buf,
                      "%10.4f%10.4f%10.4f %-3s%2d%3d  0  0  0  0  0  0  0  0  0  0\n", double(a.x),
                      double(a.y), double(a.z), element_info(a.element).symbol, 0,
                      charge_code(a.charge));
        out += buf;
      }
      for (const Bond* b : bonds) {
        std::snprintf(buf, sizeof buf, "%3u%3u%3d  0\n", b->a - begin + 1, b->b - begin + 1,
                      bond_type(b->order));
        out += buf;
      }
      std::vector<uint32_t> charged;
      for (uint32_t i = begin; i < end; ++i)
        if (mol.atoms[i].charge) charged.push_back(i);
      for (size_t c = 0; c < charged.size(); c += 8) {
        size_t count = std::min<size_t>(8, charged.size() - c);
        std::snprintf(buf, sizeof buf, "M  CHG%3zu", count);
        out += buf;
        for (size_t j = c; j < c + count; ++j) {
          std::snprintf(buf, sizeof buf, " %3u %3d", charged[j] - begin + 1,
                        int(mol.atoms[charged[j]].charge));
          out += buf;
        }
        out += "\n";
      }
    } else {
      out += "  0  0  0     0  0            999 V3000\nM  V30 BEGIN CTAB\nM  V30 COUNTS ";
      out += std::to_string(n) + " " + std::to_string(bonds.size()) + " 0 0 0\n";
      out += "M  V30 BEGIN ATOM\n";
      for (uint32_t i = begin; i < end; ++i) {
        const Atom& a = mol.atoms[i];
        out += "M  V30 ";
        append_int(out, i - begin + 1);
        out += ' ';
        out += element_info(a.element).symbol;
        for (float v : {a.x, a.y, a.z}) {
          out += ' ';
          append_float(out, v, 4);
        }
        out += " 0";
        if (a.charge) out += " CHG=" + std::to_string(a.charge);
        out += '\n';
      }
      out += "M  V30 END ATOM\nM  V30 BEGIN BOND\n";
      for (size_t j = 0; j < bonds.size(); ++j) {
        out += "M  V30 " + std::to_string(j + 1) + " " +
               std::to_string(bond_type(bonds[j]->order)) + " " +
               std::to_string(bonds[j]->a - begin + 1) + " " +
               std::to_string(bonds[j]->b - begin + 1) + "\n";
      }
      out += "M  V30 END BOND\nM  V30 END CTAB\n";
    }
    for (std::string_view p : properties) {
      out.append(p);
      out += '\n';
    }
    out += "M  END\n";
    for (std::string_view d : data) {
      out.append(d);
      out += '\n';
    }
    out += "$$$$\n";
  }
  return out;
}

std::string write_molecule(const Molecule& mol, Format format) {
  switch (format) {
    case Format::Pdb:
      return write_pdb(mol);
    case Format::Mmcif:
      return write_mmcif(mol);
    case Format::Cml:
      return write_cml(mol);
    case Format::Sdf:
      return write_sdf(mol);
    default:
      throw Error("write: expected a format to write (PDB, mmCIF, CML or SDF)");
  }
}

}  // namespace sx3d::chem
