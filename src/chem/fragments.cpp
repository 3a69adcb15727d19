#include "chem/fragments.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "base/error.h"
#include "base/text.h"
#include "chem/builder.h"
#include "chem/edit.h"
#include "chem/templates.h"

namespace sx3d::chem {
namespace {

// A fragment: its atoms as Z-matrix rows and its bonds.
//
// `rows`: comma-separated; the first is the atom bonded to the anchor, alone. Every other
// row is "ATOM B A D ANGLE DIHEDRAL": ATOM bonded to B, the angle A-B-ATOM and the dihedral
// D-A-B-ATOM in degrees, B A D being atoms placed before it, '^' the anchor and '^^' one of
// the anchor's neighbours. The element is the name's first letter (C N O S H: the CCD
// names of the amino acids start with their element).
// `bonds`: as in templates.cpp ("A-B" single, "A=B" double, "A:B" aromatic); null for the
// amino acids, whose bonds are their residue template's (the atoms placed here).
// `residue`: "UNL" joins the residue add_atom uses; any other name is a new residue.
// `distance`: 0 when the first atom is bonded to the anchor (covalent radii apart), else
// the distance it is placed at, not bonded.
struct Definition {
  const char* name;
  const char* residue;
  const char* rows;
  const char* bonds;
  float distance = 0;
};

// Angles are the ideal 109.5 (sp3) and 120 (sp2) except where a residue's own differs by
// more than 5 degrees (Engh & Huber 1991): LEU CA-CB-CG 116.3, MET CG-SD-CE 100.2, the
// five-membered rings.
// Backbone: C-N-CA 121.7 and a trans peptide (the anchor's neighbour anti to CA), phi -120
// and psi 120 (an extended strand), CB placed for an L amino acid (C-N-CA-CB -122.8, as
// N-C-CA-CB 122.7 in PeptideBuilder's tables).
#define BACKBONE "N, CA N ^ ^^ 121.7 180, C CA N ^ 111 -120, O C CA N 120.5 -60, "
#define CB "CB CA N C 110.3 -122.8, "
#define CG "CG CB CA N 109.5 -60, "
#define RING6                                                          \
  "CD1 CG CB CA 120 90, CD2 CG CB CA 120 -90, CE1 CD1 CG CB 120 180, " \
  "CE2 CD2 CG CB 120 180, CZ CE1 CD1 CG 120 0, "
// Five-membered aromatic rings: TRP 108 inside at CG (126 outside), HIS 106 (CB-CG-ND1 123,
// CB-CG-CD2 131, as Engh & Huber); the two angles after CG (TRP 107.0 and 106.1, HIS 109.5
// and 108) close the ring at the aromatic C:N length, 1.345 A, with sides of two lengths
// (C:C 1.395).
#define RING5 "CG CB CA N 109.5 -60, CD2 CG CB CA 126 -90, "

const Definition kFragments[] = {
    {"methyl", "UNL", "C, H1 C ^ ^^ 109.5 180, H2 C ^ ^^ 109.5 60, H3 C ^ ^^ 109.5 -60",
     "C-H1 C-H2 C-H3"},
    {"hydroxyl", "UNL", "O, H O ^ ^^ 109.5 180", "O-H"},
    {"phenyl", "UNL",
     "C1, C2 C1 ^ ^^ 120 90, C6 C1 ^ ^^ 120 -90, C3 C2 C1 ^ 120 180, C5 C6 C1 ^ 120 180, "
     "C4 C3 C2 C1 120 0, H2 C2 C1 ^ 120 0, H6 C6 C1 ^ 120 0, H3 C3 C2 C1 120 180, "
     "H5 C5 C6 C1 120 180, H4 C4 C3 C2 120 180",
     "C1:C2 C2:C3 C3:C4 C4:C5 C5:C6 C6:C1 C2-H2 C3-H3 C4-H4 C5-H5 C6-H6"},
    // Water hydrogen-bonded to the anchor: O at 2.8 A (a typical O...O or O...N hydrogen
    // bond), H-O-H 104.5 in the plane of the anchor, both hydrogens away from it.
    {"water", "HOH", "O, H1 O ^ ^^ 127.75 0, H2 O ^ ^^ 127.75 180", "O-H1 O-H2", 2.8f},
    {"ALA", "ALA", BACKBONE CB, nullptr},
    {"ARG", "ARG",
     BACKBONE CB CG "CD CG CB CA 109.5 180, NE CD CG CB 109.5 180, CZ NE CD CG 120 180, "
                    "NH1 CZ NE CD 120 0, NH2 CZ NE CD 120 180",
     nullptr},
    {"ASN", "ASN", BACKBONE CB CG "OD1 CG CB CA 120 90, ND2 CG CB CA 120 -90", nullptr},
    {"ASP", "ASP", BACKBONE CB CG "OD1 CG CB CA 120 90, OD2 CG CB CA 120 -90", nullptr},
    {"CYS", "CYS", BACKBONE CB "SG CB CA N 109.5 -60", nullptr},
    {"GLN", "GLN",
     BACKBONE CB CG "CD CG CB CA 109.5 180, OE1 CD CG CB 120 90, NE2 CD CG CB 120 -90", nullptr},
    {"GLU", "GLU",
     BACKBONE CB CG "CD CG CB CA 109.5 180, OE1 CD CG CB 120 90, OE2 CD CG CB 120 -90", nullptr},
    {"GLY", "GLY", BACKBONE, nullptr},
    {"HIS", "HIS",
     BACKBONE CB "CG CB CA N 109.5 -60, CD2 CG CB CA 131 -90, ND1 CG CB CA 123 90, "
                 "CE1 ND1 CG CB 109.5 180, NE2 CD2 CG CB 108 180",
     nullptr},
    {"ILE", "ILE",
     BACKBONE CB "CG1 CB CA N 109.5 -60, CG2 CB CA N 109.5 180, CD1 CG1 CB CA 109.5 180", nullptr},
    {"LEU", "LEU",
     BACKBONE CB "CG CB CA N 116.3 -60, CD1 CG CB CA 109.5 180, CD2 CG CB CA 109.5 60", nullptr},
    {"LYS", "LYS",
     BACKBONE CB CG "CD CG CB CA 109.5 180, CE CD CG CB 109.5 180, NZ CE CD CG 109.5 180", nullptr},
    {"MET", "MET", BACKBONE CB CG "SD CG CB CA 109.5 180, CE SD CG CB 100.2 180", nullptr},
    {"PHE", "PHE", BACKBONE CB CG RING6, nullptr},
    // The pyrrolidine ring closes CD-N at 1.46 A (1.47 intended): N-CA-CB 104, chi1 30,
    // chi2 -30, as in a C-gamma-exo proline.
    {"PRO", "PRO", BACKBONE "CB CA N C 104 -116, CG CB CA N 104.5 30, CD CG CB CA 105 -30",
     nullptr},
    {"SER", "SER", BACKBONE CB "OG CB CA N 109.5 -60", nullptr},
    {"THR", "THR", BACKBONE CB "OG1 CB CA N 109.5 -60, CG2 CB CA N 109.5 180", nullptr},
    {"TRP", "TRP",
     BACKBONE CB RING5 "CD1 CG CB CA 126 90, NE1 CD1 CG CB 107 180, CE2 CD2 CG CB 106.1 180, "
                       "CE3 CD2 CG CB 133.9 0, CZ2 CE2 CD2 CG 120 180, CZ3 CE3 CD2 CG 120 180, "
                       "CH2 CZ2 CE2 CD2 120 0",
     nullptr},
    {"TYR", "TYR", BACKBONE CB CG RING6 "OH CZ CE1 CD1 120 180", nullptr},
    {"VAL", "VAL", BACKBONE CB "CG1 CB CA N 109.5 180, CG2 CB CA N 109.5 -60", nullptr},
};

#undef BACKBONE
#undef CB
#undef CG
#undef RING6
#undef RING5

// Bond lengths: Pauling's bond order-length relation D(n) = D(1) - 0.71 log10(n) from the
// single bond D(1), the covalent radii's sum; at n = 2 it is the dissertation's 0.21 A
// double-bond shortening. n is 1, 2, 1.5 for aromatic bonds, and 1.5 for a conjugated single
// bond (N or O bonded to an atom with a double bond: amides, the peptide bond, carboxyl,
// guanidinium, phenol). A double bond whose atom also has a conjugated single bond to the
// same element (carboxylate O=C-O, guanidinium N=C-N) shares its charge between them: 1.5
// too. Against proteins (Engh & Huber 1991): C-C 1.52 (1.52), C:C 1.395 (1.39), amide C-N
// 1.345 (1.33), C=O 1.206 (1.23), carboxylate C-O 1.295 (1.25), guanidinium C-N 1.345
// (1.33). No fragment has a triple bond.
double bond_length(ElementId a, ElementId b, double order) {
  double single = element_info(a).covalent_radius + element_info(b).covalent_radius;
  return single - 0.71 * std::log10(order);
}

bool lone_pair_donor(ElementId e) {
  return e == kNitrogen || e == kOxygen;
}

struct Row {
  std::string_view atom, bonded, angle_ref, dihedral_ref;
  double angle = 0, dihedral = 0;
};

std::vector<std::string_view> words(std::string_view s, char sep) {
  std::vector<std::string_view> out;
  size_t i = 0;
  while (i <= s.size()) {
    size_t j = s.find(sep, i);
    if (j == std::string_view::npos) j = s.size();
    std::string_view w = detail::trim(s.substr(i, j - i));
    if (!w.empty()) out.push_back(w);
    i = j + 1;
  }
  return out;
}

std::vector<Row> parse_rows(const Definition& def) {
  std::vector<Row> rows;
  for (std::string_view text : words(def.rows, ',')) {
    std::vector<std::string_view> w = words(text, ' ');
    Row r;
    r.atom = w[0];
    if (w.size() == 6) {
      r.bonded = w[1];
      r.angle_ref = w[2];
      r.dihedral_ref = w[3];
      r.angle = std::strtod(std::string(w[4]).c_str(), nullptr);
      r.dihedral = std::strtod(std::string(w[5]).c_str(), nullptr);
    }
    rows.push_back(r);
  }
  return rows;
}

const Definition* find_definition(std::string_view name) {
  for (const Definition& d : kFragments)
    if (equal_nocase(d.name, name)) return &d;
  return nullptr;
}

ElementId element_of(std::string_view atom_name) {
  return element_from_symbol(atom_name.substr(0, 1));
}

BondOrder order_of(char c) {
  return c == '=' ? BondOrder::Double : c == ':' ? BondOrder::Aromatic : BondOrder::Single;
}

FragmentTopology topology(const Definition& def) {
  FragmentTopology t;
  std::vector<Row> rows = parse_rows(def);
  for (const Row& r : rows) t.atoms.push_back(r.atom);
  t.attach = def.distance > 0 ? std::string_view() : t.atoms.front();
  if (def.bonds) {
    for (std::string_view b : words(def.bonds, ' ')) {
      size_t k = b.find_first_of("-=:#");
      t.bonds.push_back({b.substr(0, k), b.substr(k + 1), order_of(b[k])});
    }
    return t;
  }
  const ResidueTemplate* tmpl = find_template(def.residue);
  auto placed = [&](PackedName name) -> std::string_view {
    for (std::string_view a : t.atoms)
      if (pack_name(a) == name) return a;
    return {};
  };
  for (const TemplateBond& b : tmpl->bonds) {
    std::string_view x = placed(tmpl->atoms[b.a]), y = placed(tmpl->atoms[b.b]);
    if (!x.empty() && !y.empty()) t.bonds.push_back({x, y, b.order});
  }
  return t;
}

struct V {
  double x, y, z;
};
V operator+(V a, V b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
V operator-(V a, V b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
V operator*(V a, double s) {
  return {a.x * s, a.y * s, a.z * s};
}
double dot(V a, V b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
V cross(V a, V b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
V unit(V a) {
  double n = std::sqrt(dot(a, a));
  return n > 0 ? a * (1 / n) : V{1, 0, 0};
}
// Any unit vector perpendicular to u.
V perpendicular(V u) {
  V t = std::fabs(u.x) < 0.9 ? V{1, 0, 0} : V{0, 1, 0};
  return unit(cross(u, t));
}

constexpr double kRadians = 3.14159265358979323846 / 180.0;

// The point bonded to c at length r with angle b-c-x and dihedral a-b-c-x (the natural
// extension reference frame, NeRF).
V place(V a, V b, V c, double r, double angle, double dihedral) {
  V bc = unit(c - b);
  V n = cross(b - a, bc);
  n = dot(n, n) > 1e-12 ? unit(n) : perpendicular(bc);
  V m = cross(n, bc);
  double t = angle * kRadians, p = dihedral * kRadians;
  return c + bc * (-r * std::cos(t)) + m * (r * std::sin(t) * std::cos(p)) +
         n * (r * std::sin(t) * std::sin(p));
}

V pos(const Atom& a) {
  return {a.x, a.y, a.z};
}

void insert_bond(Molecule& mol, Bond bond) {
  if (bond.a > bond.b) std::swap(bond.a, bond.b);
  auto before = [](const Bond& x, const Bond& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; };
  mol.bonds.insert(std::upper_bound(mol.bonds.begin(), mol.bonds.end(), bond, before), bond);
}

// Inserts `atoms` as the last atoms of residue r (whose range ends where they go), with
// serials after every serial: every later index (atoms, their residues' ranges, bonds,
// kept records) moves up by their count. Returns the first one's index. A kept record at
// the insertion point stays before them when it belongs to the atom before (ANISOU), else
// (TER) it follows them.
uint32_t insert_atoms(Molecule& mol, uint32_t r, std::vector<Atom> atoms) {
  const uint32_t p = mol.residues[r].atom_end, n = uint32_t(atoms.size());
  int32_t serial = next_serial(mol);
  for (Atom& a : atoms) {
    a.residue = r;
    a.serial = serial++;
  }
  // Residue r ends at p and grows; the residues after it start at p or later and move.
  mol.residues[r].atom_end += n;
  for (size_t k = r + 1; k < mol.residues.size(); ++k) {
    mol.residues[k].atom_begin += n;
    mol.residues[k].atom_end += n;
  }
  mol.atoms.insert(mol.atoms.begin() + p, atoms.begin(), atoms.end());
  if (!mol.source.empty()) mol.atom_lines.insert(mol.atom_lines.begin() + p, n, kNoLine);
  for (Bond& b : mol.bonds) {
    b.a += b.a >= p ? n : 0;
    b.b += b.b >= p ? n : 0;
  }
  for (KeptRecord& k : mol.kept) {
    std::string_view line = mol.kept_line(k);
    bool detail = line.substr(0, 6) == "ANISOU" || line.substr(0, 6) == "SIGATM" ||
                  line.substr(0, 6) == "SIGUIJ";
    if (k.atoms_before > p || (k.atoms_before == p && !detail)) k.atoms_before += n;
  }
  return p;
}

std::string known_names() {
  std::string s;
  for (const Definition& d : kFragments) s += (s.empty() ? "" : ", ") + std::string(d.name);
  return s;
}

}  // namespace

std::vector<std::string_view> fragment_names() {
  std::vector<std::string_view> out;
  for (const Definition& d : kFragments) out.push_back(d.name);
  return out;
}

FragmentTopology fragment_topology(std::string_view name) {
  const Definition* def = find_definition(name);
  if (!def)
    throw Error("unknown fragment '" + std::string(name) + "' (known: " + known_names() + ")");
  return topology(*def);
}

uint32_t add_fragment(Molecule& mol, std::string_view name, uint32_t anchor) {
  const Definition* def = find_definition(name);
  if (!def)
    throw Error("add fragment: unknown fragment '" + std::string(name) +
                "' (known: " + known_names() + ")");
  if (anchor >= mol.atoms.size())
    throw Error("add fragment: atom " + std::to_string(anchor) +
                " does not exist (the molecule has " + std::to_string(mol.atoms.size()) +
                " atoms)");
  // Groups and water join the last model; an amino acid joins the anchor's own chain.
  if (def->bonds) check_in_last_model(mol, anchor, "add fragment");
  const FragmentTopology topo = topology(*def);
  const std::vector<Row> rows = parse_rows(*def);
  auto bond_order = [&](std::string_view x, std::string_view y) {
    for (const FragmentBond& b : topo.bonds)
      if ((b.a == x && b.b == y) || (b.a == y && b.b == x)) return b.order;
    return BondOrder::Single;
  };

  // Effective bond orders (see bond_length): an atom with a double bond conjugates its
  // single bonds to N and O; a double bond beside such a bond to its own element shares.
  auto double_partner = [&](std::string_view atom) -> std::string_view {
    for (const FragmentBond& b : topo.bonds)
      if (b.order == BondOrder::Double && (b.a == atom || b.b == atom))
        return b.a == atom ? b.b : b.a;
    return {};
  };
  auto multiple = [&](std::string_view atom) {
    for (const FragmentBond& b : topo.bonds)
      if ((b.a == atom || b.b == atom) && b.order != BondOrder::Single) return true;
    return false;
  };
  auto effective_order = [&](std::string_view x, std::string_view y) {
    BondOrder o = bond_order(x, y);
    if (o == BondOrder::Aromatic) return 1.5;
    if (o == BondOrder::Double) {
      for (std::string_view centre : {x, y}) {
        std::string_view end = centre == x ? y : x;
        for (const FragmentBond& b : topo.bonds) {
          if (b.order != BondOrder::Single || (b.a != centre && b.b != centre)) continue;
          std::string_view other = b.a == centre ? b.b : b.a;
          if (other != end && element_of(other) == element_of(end) && !multiple(other)) return 1.5;
        }
      }
      return 2.0;
    }
    bool conjugated = (!double_partner(y).empty() && lone_pair_donor(element_of(x))) ||
                      (!double_partner(x).empty() && lone_pair_donor(element_of(y)));
    return conjugated ? 1.5 : 1.0;
  };
  bool anchor_double = false;
  for (const Bond& b : mol.bonds)
    anchor_double =
        anchor_double || ((b.a == anchor || b.b == anchor) && b.order == BondOrder::Double);

  // Where the atoms go.
  const V anchor_at = pos(mol.atoms[anchor]);
  const ElementId anchor_element = mol.atoms[anchor].element;
  ElementId first = element_of(rows[0].atom);
  Position p = place_bonded_atom(mol, anchor, first);
  V attach = {p.x, p.y, p.z};
  const bool attach_conjugated =
      (anchor_double && lone_pair_donor(first)) ||
      (!double_partner(rows[0].atom).empty() && lone_pair_donor(anchor_element));
  double attach_length = def->distance > 0
                             ? def->distance
                             : bond_length(anchor_element, first, attach_conjugated ? 1.5 : 1.0);
  attach = anchor_at + unit(attach - anchor_at) * attach_length;
  // The dihedral reference: a neighbour of the anchor not in line with the new bond.
  V ref = anchor_at + perpendicular(unit(attach - anchor_at));
  for (const Bond& b : mol.bonds) {
    if (b.a != anchor && b.b != anchor) continue;
    V n = pos(mol.atoms[b.a == anchor ? b.b : b.a]);
    V c = cross(unit(n - anchor_at), unit(attach - anchor_at));
    if (dot(c, c) > 1e-4) {
      ref = n;
      break;
    }
  }
  std::vector<V> at(rows.size());
  auto find = [&](std::string_view n) -> V {
    if (n == "^") return anchor_at;
    if (n == "^^") return ref;
    for (size_t i = 0; i < rows.size(); ++i)
      if (rows[i].atom == n) return at[i];
    return anchor_at;  // the table is checked by the tests: every name is placed before
  };
  at[0] = attach;
  for (size_t i = 1; i < rows.size(); ++i) {
    const Row& r = rows[i];
    double length =
        bond_length(element_of(r.atom), element_of(r.bonded), effective_order(r.atom, r.bonded));
    at[i] =
        place(find(r.dihedral_ref), find(r.angle_ref), find(r.bonded), length, r.angle, r.dihedral);
  }

  // The atoms.
  const bool amino = def->bonds == nullptr;
  uint32_t begin = uint32_t(mol.atoms.size());
  auto new_atoms = [&](uint8_t flags) {
    std::vector<Atom> out(rows.size());
    for (size_t i = 0; i < rows.size(); ++i) {
      out[i].x = float(at[i].x);
      out[i].y = float(at[i].y);
      out[i].z = float(at[i].z);
      out[i].element = element_of(rows[i].atom);
      out[i].flags = flags;
      set_name(out[i].name, rows[i].atom);
    }
    return out;
  };
  if (std::string_view(def->residue) == "UNL") {
    for (size_t i = 0; i < rows.size(); ++i)
      add_atom(mol, element_of(rows[i].atom), {float(at[i].x), float(at[i].y), float(at[i].z)});
  } else if (!amino) {
    // Water: a residue HOH at the end of the last chain, as files list waters.
    Residue residue;
    set_name(residue.name, def->residue);
    residue.seqnum = mol.residues.back().seqnum + 1;
    residue.kind = uint8_t(ResidueKind::Water);
    residue.chain = uint32_t(mol.chains.size() - 1);
    residue.atom_begin = residue.atom_end = uint32_t(mol.atoms.size());
    mol.residues.push_back(residue);
    mol.chains.back().residue_end = uint32_t(mol.residues.size());
    insert_atoms(mol, uint32_t(mol.residues.size() - 1), new_atoms(kHetatm));
  } else {
    // An amino acid: a residue of the anchor's chain right after the anchor's residue,
    // numbered one past it (or, when that number is taken by the next residue, the
    // anchor's number with the next insertion code, as PDB files number insertions).
    const Residue& at_residue = mol.residues[mol.atoms[anchor].residue];
    const uint32_t q = mol.atoms[anchor].residue + 1;
    Residue residue;
    set_name(residue.name, def->residue);
    residue.kind = uint8_t(ResidueKind::AminoAcid);
    residue.chain = at_residue.chain;
    residue.seqnum = at_residue.seqnum + 1;
    bool taken = q < mol.residues.size() && mol.residues[q].chain == residue.chain &&
                 mol.residues[q].seqnum == residue.seqnum && mol.residues[q].icode == '\0';
    if (taken) {
      residue.seqnum = at_residue.seqnum;
      residue.icode = at_residue.icode ? char(at_residue.icode + 1) : 'A';
    }
    residue.atom_begin = residue.atom_end = at_residue.atom_end;
    mol.residues.insert(mol.residues.begin() + q, residue);
    for (Atom& a : mol.atoms) a.residue += a.residue >= q;
    Chain& chain = mol.chains[residue.chain];
    ++chain.residue_end;
    for (size_t c = residue.chain + 1; c < mol.chains.size(); ++c)
      ++mol.chains[c].residue_begin, ++mol.chains[c].residue_end;
    begin = insert_atoms(mol, q, new_atoms(0));
  }

  // The bonds.
  const BondSource own = def->bonds ? BondSource::File : BondSource::Template;
  auto index = [&](std::string_view n) {
    for (size_t i = 0; i < rows.size(); ++i)
      if (rows[i].atom == n) return begin + uint32_t(i);
    return begin;
  };
  for (const FragmentBond& b : topo.bonds)
    insert_bond(mol, Bond{index(b.a), index(b.b), b.order, own, 0});
  if (def->distance == 0)
    insert_bond(mol, Bond{anchor, begin, BondOrder::Single, BondSource::File, 0});
  return begin;
}

}  // namespace sx3d::chem
