// write_mmcif (see write.h).
#include <cstdio>
#include <cstring>
#include <set>
#include <string>

#include "base/text.h"
#include "chem/builder.h"
#include "chem/write.h"

namespace sx3d::chem {
namespace {

using detail::append_float;
using detail::append_int;

// A CIF value: bare when it can be, else quoted; "." for an empty one.
void value(std::string& out, std::string_view v) {
  if (v.empty()) {
    out += '.';
    return;
  }
  // A line end can only be in a text field, whose reader keeps or drops it by its own rules:
  // a name read from a file with a lone CR in it becomes a blank there.
  std::string flat;
  if (v.find_first_of("\r\n") != std::string_view::npos) {
    flat.assign(v);
    for (char& c : flat)
      if (c == '\r' || c == '\n') c = ' ';
    v = flat;
  }
  bool bare = v != "." && v != "?" && v.front() != '_' && v.front() != '#' && v.front() != '$' &&
              v.front() != '\'' && v.front() != '"' && v.front() != '[' && v.front() != ']' &&
              v.front() != ';';
  bool has_single = false, has_double = false;
  for (char c : v) {
    if (c == ' ' || c == '\t') bare = false;
    has_single = has_single || c == '\'';
    has_double = has_double || c == '"';
  }
  // A value that starts like a reserved word (data_, loop_, ...) is quoted too.
  for (std::string_view word : {"data_", "loop_", "save_", "global_", "stop_"})
    if (equal_nocase(v.substr(0, word.size()), word)) bare = false;
  if (bare) {
    out.append(v);
  } else if (!has_single) {
    out += '\'';
    out.append(v);
    out += '\'';
  } else if (!has_double) {
    out += '"';
    out.append(v);
    out += '"';
  } else {  // both quotes: a text field
    out += "\n;";
    out.append(v);
    out += "\n;\n";
  }
}

// label_asym_id of chain entry n: A..Z, AA..ZZ, ... (one per entry, as wwPDB numbers them).
std::string asym_id(size_t n) {
  std::string s;
  do {
    s.insert(s.begin(), char('A' + n % 26));
    n = n / 26;
  } while (n-- > 0);
  return s;
}

const char* order_word(BondOrder o) {
  switch (o) {
    case BondOrder::Double:
      return "doub";
    case BondOrder::Triple:
      return "trip";
    case BondOrder::Aromatic:
      return "arom";
    default:
      return "sing";
  }
}

}  // namespace

std::string write_mmcif(const Molecule& mol) {
  std::string out;
  out.reserve(mol.atoms.size() * 110 + 1024);
  std::string id = mol.id_code.empty() ? "shaderx3d" : mol.id_code;
  for (char& c : id)
    if (static_cast<unsigned char>(c) <= ' ') c = '_';
  out += "data_" + id + "\n#\n_entry.id ";
  value(out, id);
  out += "\n";
  if (!mol.title.empty()) {
    out += "_struct.title ";
    value(out, mol.title);
    out += "\n";
  }
  if (mol.cell.present) {
    const char* names[] = {"length_a",    "length_b",   "length_c",
                           "angle_alpha", "angle_beta", "angle_gamma"};
    const float values[] = {mol.cell.a,     mol.cell.b,    mol.cell.c,
                            mol.cell.alpha, mol.cell.beta, mol.cell.gamma};
    for (int i = 0; i < 6; ++i) {
      out += std::string("_cell.") + names[i] + " ";
      append_float(out, values[i], 3);
      out += "\n";
    }
    out += "_symmetry.space_group_name_H-M ";
    value(out, mol.cell.space_group);
    out += "\n";
  }
  out += "#\nloop_\n";
  for (const char* item : {"group_PDB",         "id",
                           "type_symbol",       "label_atom_id",
                           "label_alt_id",      "label_comp_id",
                           "label_asym_id",     "label_entity_id",
                           "label_seq_id",      "pdbx_PDB_ins_code",
                           "Cartn_x",           "Cartn_y",
                           "Cartn_z",           "occupancy",
                           "B_iso_or_equiv",    "pdbx_formal_charge",
                           "auth_seq_id",       "auth_comp_id",
                           "auth_asym_id",      "auth_atom_id",
                           "pdbx_PDB_model_num"})
    out += std::string("_atom_site.") + item + "\n";
  for (const Atom& a : mol.atoms) {
    const Residue& r = mol.residue_of(a);
    const Chain& c = mol.chain_of(a);
    out += a.is_het() ? "HETATM " : "ATOM ";
    append_int(out, a.serial);
    out += ' ';
    value(out, element_info(a.element).symbol);
    out += ' ';
    value(out, a.name);
    out += ' ';
    value(out, a.altloc ? std::string_view(&a.altloc, 1) : std::string_view());
    out += ' ';
    value(out, r.name);
    out += ' ';
    out += asym_id(r.chain - mol.model_of(a).chain_begin);  // the same in every model
    out += " ? ";
    if (a.is_het())
      out += '.';
    else
      append_int(out, r.seqnum);
    out += ' ';
    if (r.icode)
      value(out, std::string_view(&r.icode, 1));
    else
      out += '?';
    out += ' ';
    append_float(out, a.x, 3);
    out += ' ';
    append_float(out, a.y, 3);
    out += ' ';
    append_float(out, a.z, 3);
    out += ' ';
    append_float(out, a.occupancy, 2);
    out += ' ';
    append_float(out, a.b_iso, 2);
    out += ' ';
    if (a.charge)
      append_int(out, a.charge);
    else
      out += '?';
    out += ' ';
    append_int(out, r.seqnum);
    out += ' ';
    value(out, r.name);
    out += ' ';
    value(out, c.name);
    out += ' ';
    value(out, a.name);
    out += ' ';
    append_int(out, mol.model_of(a).number);
    out += '\n';
  }
  out += "#\n";

  // Stated bonds (CONECT, the file's, a person's): templates, links and the distance
  // criterion give the rest again on reading, from the same coordinates.
  std::set<std::string> rows;
  std::string conn;
  size_t n = 0;
  for (const Bond& b : mol.bonds) {
    if (b.source != BondSource::Conect && b.source != BondSource::File) continue;
    std::string row;
    for (uint32_t i : {b.a, b.b}) {
      const Atom& a = mol.atoms[i];
      const Residue& r = mol.residue_of(a);
      value(row, mol.chain_of(a).name);
      row += ' ';
      value(row, r.name);
      row += ' ';
      append_int(row, r.seqnum);
      row += ' ';
      if (r.icode)
        value(row, std::string_view(&r.icode, 1));
      else
        row += '?';
      row += ' ';
      value(row, a.name);
      row += ' ';
      if (a.altloc)
        value(row, std::string_view(&a.altloc, 1));
      else
        row += '?';
      row += ' ';
    }
    row += "1_555 1_555 ";
    row += order_word(b.order);
    if (!rows.insert(row).second) continue;  // the same atoms in another model
    conn += "covale" + std::to_string(++n) + " covale " + row + "\n";
  }
  if (n) {
    out += "loop_\n";
    for (const char* item :
         {"id", "conn_type_id", "ptnr1_auth_asym_id", "ptnr1_auth_comp_id", "ptnr1_auth_seq_id",
          "pdbx_ptnr1_PDB_ins_code", "ptnr1_label_atom_id", "pdbx_ptnr1_label_alt_id",
          "ptnr2_auth_asym_id", "ptnr2_auth_comp_id", "ptnr2_auth_seq_id",
          "pdbx_ptnr2_PDB_ins_code", "ptnr2_label_atom_id", "pdbx_ptnr2_label_alt_id",
          "ptnr1_symmetry", "ptnr2_symmetry", "pdbx_value_order"})
      out += std::string("_struct_conn.") + item + "\n";
    out += conn;
    out += "#\n";
  }
  return out;
}

}  // namespace sx3d::chem
