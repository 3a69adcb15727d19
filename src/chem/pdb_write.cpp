// write_pdb: from the model, or over the kept input text (see write.h).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <set>
#include <string>

#include "base/error.h"
#include "chem/builder.h"
#include "chem/write.h"

namespace sx3d::chem {
namespace {

using detail::trim;

bool is_record(std::string_view line, std::string_view tag) {
  if (line.size() < tag.size() || line.substr(0, tag.size()) != tag) return false;
  for (size_t i = tag.size(); i < 6 && i < line.size(); ++i)
    if (line[i] != ' ') return false;
  return true;
}

bool is_atom_record(std::string_view line) {
  return is_record(line, "ATOM") || is_record(line, "HETATM");
}
// Records that belong to the atom line before them.
bool is_atom_detail(std::string_view line) {
  return is_record(line, "ANISOU") || is_record(line, "SIGATM") || is_record(line, "SIGUIJ");
}

std::string atom_label(const Molecule& mol, uint32_t i) {
  const Atom& a = mol.atoms[i];
  const Residue& r = mol.residue_of(a);
  return "atom " + std::to_string(i) + " (" + a.name + " of " + r.name + " " +
         std::to_string(r.seqnum) + " chain " + mol.chain_of(a).name + ")";
}

std::string hybrid36(const Molecule& mol, uint32_t i, int value, int width, const char* what) {
  std::string out;
  if (!detail::encode_hybrid36(value, width, out))
    throw Error("PDB: " + atom_label(mol, i) + ": its " + what + " " + std::to_string(value) +
                " does not fit " + std::to_string(width) + " columns, even as hybrid-36");
  return out;
}

// Columns 31-54: x, y, z as %8.3f, each within -999.999..9999.999.
std::string coordinates(const Molecule& mol, uint32_t i) {
  const Atom& a = mol.atoms[i];
  const float v[3] = {a.x, a.y, a.z};
  for (int k = 0; k < 3; ++k)
    if (!(v[k] > -999.9995f && v[k] < 9999.9995f))
      throw Error("PDB: " + atom_label(mol, i) + ": " + "xyz"[k] + " = " + std::to_string(v[k]) +
                  " does not fit columns of 8 (-999.999 to 9999.999); save as mmCIF");
  char buf[32];
  std::snprintf(buf, sizeof buf, "%8.3f%8.3f%8.3f", double(a.x), double(a.y), double(a.z));
  return buf;
}

std::string atom_line(const Molecule& mol, uint32_t i) {
  const Atom& a = mol.atoms[i];
  const Residue& r = mol.residue_of(a);
  const Chain& c = mol.chain_of(a);
  if (std::strlen(c.name) > 1)
    throw Error("PDB: " + atom_label(mol, i) + ": the chain name '" + c.name +
                "' is longer than PDB's one column (22); save as mmCIF");
  if (std::strlen(r.name) > 4)
    throw Error("PDB: " + atom_label(mol, i) + ": the residue name '" + r.name +
                "' is longer than PDB's columns 18-21; save as mmCIF");
  if (std::strlen(a.name) > 4)
    throw Error("PDB: " + atom_label(mol, i) + ": the atom name '" + a.name +
                "' is longer than PDB's columns 13-16; save as mmCIF");
  float occupancy = a.occupancy, b = a.b_iso;
  if (!(occupancy > -99.995f && occupancy < 999.995f) || !(b > -99.995f && b < 999.995f))
    throw Error("PDB: " + atom_label(mol, i) +
                ": the occupancy or B-factor does not fit columns of 6; save as mmCIF");
  char name[8];
  if ((a.flags & kNameColumn13) || std::strlen(a.name) == 4)
    std::snprintf(name, sizeof name, "%-4s", a.name);
  else
    std::snprintf(name, sizeof name, " %-3s", a.name);
  char element[4] = {};
  std::snprintf(element, sizeof element, "%2s", element_info(a.element).symbol);
  for (char& ch : element) ch = char(std::toupper(static_cast<unsigned char>(ch)));
  char charge[8] = "  ";
  if (a.charge != 0)
    std::snprintf(charge, sizeof charge, "%d%c", std::abs(a.charge), a.charge > 0 ? '+' : '-');
  // Columns 18-21: the name right-justified in 18-20, a 4-character one filling 21 too.
  char resname[8];
  std::snprintf(resname, sizeof resname, std::strlen(r.name) == 4 ? "%s" : "%3s ", r.name);
  std::string segment(r.segment_id());
  char buf[128];
  std::snprintf(buf, sizeof buf, "%-6s%5s %4s%c%4s%c%4s%c   %s%6.2f%6.2f      %-4s%2s%2s",
                a.is_het() ? "HETATM" : "ATOM", hybrid36(mol, i, a.serial, 5, "serial").c_str(),
                name, a.altloc ? a.altloc : ' ', resname, c.name[0] ? c.name[0] : ' ',
                hybrid36(mol, i, r.seqnum, 4, "residue number").c_str(), r.icode ? r.icode : ' ',
                coordinates(mol, i).c_str(), double(occupancy), double(b), segment.c_str(), element,
                charge);
  std::string line = buf;
  while (!line.empty() && line.back() == ' ') line.pop_back();
  return line;
}

// "CONECT" and up to four partners per record, serials hybrid-36.
void conect_lines(const Molecule& mol, uint32_t atom, const std::vector<uint32_t>& partners,
                  const char* eol, std::string& out) {
  for (size_t k = 0; k < partners.size(); k += 4) {
    out += "CONECT" + hybrid36(mol, atom, mol.atoms[atom].serial, 5, "serial");
    for (size_t j = k; j < partners.size() && j < k + 4; ++j)
      out += hybrid36(mol, partners[j], mol.atoms[partners[j]].serial, 5, "serial");
    out += eol;
  }
}

// The partners of each atom in `bonds`, in both directions, serial pairs written once
// (models repeat serials: CONECT applies to every model).
void bond_records(const Molecule& mol, const std::vector<Bond>& bonds, const char* eol,
                  std::string& out) {
  std::map<uint32_t, std::vector<uint32_t>> partners;
  std::set<std::pair<int32_t, int32_t>> written;
  for (const Bond& b : bonds) {
    int32_t sa = mol.atoms[b.a].serial, sb = mol.atoms[b.b].serial;
    if (!written.insert({std::min(sa, sb), std::max(sa, sb)}).second) continue;
    partners[b.a].push_back(b.b);
    partners[b.b].push_back(b.a);
  }
  for (auto& [atom, list] : partners) conect_lines(mol, atom, list, eol, out);
}

// Bonds a PDB file states by CONECT: those the file or a person stated, and HETATM atoms'
// distance bonds (templates and links are found again by perceive_bonds).
bool needs_conect(const Molecule& mol, const Bond& b) {
  if (b.source == BondSource::Conect || b.source == BondSource::File) return true;
  return b.source == BondSource::Distance && (mol.atoms[b.a].is_het() || mol.atoms[b.b].is_het());
}

std::string from_model(const Molecule& mol) {
  const char* eol = "\n";
  std::string out;
  out.reserve(mol.atoms.size() * 82 + mol.kept_text.size() + 1024);
  const bool models = mol.models.size() > 1 || mol.models_in_file > 0;
  // The kept records in order, tail records (MASTER, END) held back until after CONECT.
  size_t k = 0;
  std::string last_serial;  // columns 7-11 of the last atom line written
  auto kept_before = [&](size_t atoms) {
    for (; k < mol.kept.size() && mol.kept[k].atoms_before <= atoms; ++k) {
      std::string_view line = mol.kept_line(mol.kept[k]);
      if (atoms == mol.atoms.size() && (is_record(line, "MASTER") || is_record(line, "END")))
        return;
      if (is_atom_detail(line) && line.substr(6, 5) != last_serial) continue;  // of a deleted atom
      out.append(line);
      out += eol;
    }
  };
  std::vector<uint32_t> model_start;
  for (const Model& m : mol.models)
    if (m.chain_begin < m.chain_end)
      model_start.push_back(mol.residues[mol.chains[m.chain_begin].residue_begin].atom_begin);
  size_t m = 0;
  if (mol.cell.present && std::none_of(mol.kept.begin(), mol.kept.end(), [&](const KeptRecord& r) {
        return is_record(mol.kept_line(r), "CRYST1");
      })) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "CRYST1%9.3f%9.3f%9.3f%7.2f%7.2f%7.2f %-11s", double(mol.cell.a),
                  double(mol.cell.b), double(mol.cell.c), double(mol.cell.alpha),
                  double(mol.cell.beta), double(mol.cell.gamma), mol.cell.space_group);
    out += buf;
    out += eol;
  }
  for (uint32_t i = 0; i < mol.atoms.size(); ++i) {
    kept_before(i);
    if (models && m < model_start.size() && model_start[m] == i) {
      if (m > 0) out += std::string("ENDMDL") + eol;
      char buf[32];
      std::snprintf(buf, sizeof buf, "MODEL     %4d", mol.models[m].number);
      out += buf;
      out += eol;
      ++m;
    }
    std::string line = atom_line(mol, i);
    last_serial = line.substr(6, 5);
    out += line;
    out += eol;
  }
  kept_before(mol.atoms.size());
  if (models && !mol.atoms.empty()) out += std::string("ENDMDL") + eol;
  std::vector<Bond> stated;
  for (const Bond& b : mol.bonds)
    if (needs_conect(mol, b)) stated.push_back(b);
  bond_records(mol, stated, eol, out);
  bool end = false;
  for (; k < mol.kept.size(); ++k) {
    std::string_view line = mol.kept_line(mol.kept[k]);
    end = end || is_record(line, "END");
    out.append(line);
    out += eol;
  }
  if (!end) out += std::string("END") + eol;
  return out;
}

// The serials a CONECT record names, in the fixed columns (7-11, then four of 5).
std::vector<int> conect_serials(std::string_view line) {
  std::vector<int> out;
  for (size_t c = 6; c < 31 && c < line.size(); c += 5) {
    std::string_view f = line.substr(c, std::min<size_t>(5, line.size() - c));
    if (trim(f).empty()) {
      if (c == 6) return {};
      continue;
    }
    int v;
    if (!detail::decode_hybrid36(f, 5, v)) return {};
    out.push_back(v);
  }
  return out;
}

std::string over_source(const Molecule& mol) {
  std::string_view src = mol.source;
  const char* eol = src.find("\r\n") != std::string_view::npos ? "\r\n" : "\n";
  // Line offset -> atom, and where added atoms (no line) go: after the line of the atom
  // before them (or before the first atom line when none has one).
  std::vector<std::pair<uint32_t, uint32_t>> by_line;
  std::map<uint32_t, std::vector<uint32_t>> added_after;  // line offset -> atoms
  std::vector<uint32_t> added_first;
  std::set<int32_t> deleted_serials;
  uint32_t previous = kNoLine;
  for (uint32_t i = 0; i < mol.atoms.size(); ++i) {
    uint32_t at = i < mol.atom_lines.size() ? mol.atom_lines[i] : kNoLine;
    if (at != kNoLine) {
      by_line.emplace_back(at, i);
      previous = at;
    } else if (previous == kNoLine) {
      added_first.push_back(i);
    } else {
      added_after[previous].push_back(i);
    }
  }
  std::sort(by_line.begin(), by_line.end());
  for (uint32_t at : mol.deleted_lines) {
    int serial;
    std::string_view line = src.substr(at, 11);
    if (line.size() == 11 && detail::decode_hybrid36(line.substr(6, 5), 5, serial))
      deleted_serials.insert(serial);
  }
  // The other altlocs of a deleted atom go with it (read back, one of them would stand in for
  // it): the same name, residue, chain and number in the same model, by columns 13-16 and
  // 18-27 of its line.
  auto identity = [](std::string_view line) {
    return std::string(line.substr(12, 4)) + std::string(line.substr(17, 10));
  };
  std::set<std::pair<int, std::string>> deleted_atoms;
  if (!mol.deleted_lines.empty()) {
    int model = 0;
    for (size_t pos = 0; pos < src.size();) {
      size_t nl = src.find('\n', pos);
      size_t end = nl == std::string_view::npos ? src.size() : nl + 1;
      std::string_view line = src.substr(pos, end - pos);
      model += is_record(line, "MODEL");
      if (line.size() >= 27 && is_atom_record(line) &&
          std::binary_search(mol.deleted_lines.begin(), mol.deleted_lines.end(), uint32_t(pos)))
        deleted_atoms.insert({model, identity(line)});
      pos = end;
    }
  }
  int model = 0;
  // Bonds to write as new CONECT records: those of added atoms.
  std::vector<Bond> added_bonds;
  for (const Bond& b : mol.bonds) {
    bool added = (b.a < mol.atom_lines.size() && mol.atom_lines[b.a] == kNoLine) ||
                 (b.b < mol.atom_lines.size() && mol.atom_lines[b.b] == kNoLine);
    if (added && b.source != BondSource::Template && b.source != BondSource::Link)
      added_bonds.push_back(b);
  }

  std::string out;
  out.reserve(src.size() + 82 * added_first.size() + 1024);
  bool last_atom_deleted = false, conect_written = added_bonds.empty();
  const std::vector<uint32_t>* pending = nullptr;  // added atoms to write after this atom
  auto write_atoms = [&](const std::vector<uint32_t>& atoms) {
    for (uint32_t i : atoms) {
      out += atom_line(mol, i);
      out += eol;
    }
  };
  size_t pos = 0;
  while (pos < src.size()) {
    size_t nl = src.find('\n', pos);
    size_t end = nl == std::string_view::npos ? src.size() : nl + 1;
    const uint32_t offset = uint32_t(pos);
    std::string_view whole = src.substr(pos, end - pos);  // with its line end
    std::string_view line = whole;
    while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.remove_suffix(1);
    pos = end;
    if (pending && !is_atom_detail(line)) {
      write_atoms(*pending);
      pending = nullptr;
    }
    model += is_record(line, "MODEL");
    if (is_atom_record(line)) {
      if (!added_first.empty()) {
        write_atoms(added_first);
        added_first.clear();
      }
      auto it = std::lower_bound(by_line.begin(), by_line.end(), std::make_pair(offset, 0u));
      if (it != by_line.end() && it->first == offset) {
        last_atom_deleted = false;
        uint32_t i = it->second;
        if (mol.atoms[i].flags & kMoved) {
          if (line.size() >= 54 && line[34] == '.' && line[42] == '.' && line[50] == '.') {
            out.append(line.substr(0, 30));
            out += coordinates(mol, i);
            out.append(whole.substr(54));
          } else {
            out += atom_line(mol, i);
            out += eol;
          }
        } else {
          out.append(whole);
        }
        auto a = added_after.find(offset);
        if (a != added_after.end()) pending = &a->second;
        continue;
      }
      last_atom_deleted =
          std::binary_search(mol.deleted_lines.begin(), mol.deleted_lines.end(), offset) ||
          (line.size() >= 27 && line[16] != ' ' && deleted_atoms.count({model, identity(line)}));
      if (!last_atom_deleted) out.append(whole);  // an altloc or model not read
      continue;
    }
    if (is_atom_detail(line)) {
      if (!last_atom_deleted) out.append(whole);
      continue;
    }
    if (is_record(line, "CONECT") && !deleted_serials.empty()) {
      std::vector<int> serials = conect_serials(line);
      if (!serials.empty()) {
        bool touched = false;
        std::vector<int> kept;
        for (size_t j = 1; j < serials.size(); ++j) {
          if (deleted_serials.count(serials[j]))
            touched = true;
          else
            kept.push_back(serials[j]);
        }
        if (deleted_serials.count(serials[0])) continue;
        if (touched) {
          if (kept.empty()) continue;
          std::string rec = "CONECT";
          for (int s : std::vector<int>{serials[0]}) {
            std::string f;
            detail::encode_hybrid36(s, 5, f);
            rec += f;
          }
          for (int s : kept) {
            std::string f;
            detail::encode_hybrid36(s, 5, f);
            rec += f;
          }
          out += rec;
          out += eol;
          continue;
        }
      }
    }
    if (!conect_written && (is_record(line, "MASTER") || is_record(line, "END"))) {
      bond_records(mol, added_bonds, eol, out);
      conect_written = true;
    }
    out.append(whole);
  }
  if (pending) write_atoms(*pending);
  if (!added_first.empty()) write_atoms(added_first);
  if (!conect_written) {
    if (!out.empty() && out.back() != '\n') out += eol;
    bond_records(mol, added_bonds, eol, out);
  }
  return out;
}

}  // namespace

std::string write_pdb(const Molecule& mol) {
  if (!mol.source.empty() && mol.atom_lines.size() == mol.atoms.size()) return over_source(mol);
  return from_model(mol);
}

}  // namespace sx3d::chem
