// shaderx3d pdb2cml, info, edit and measure: read a molecule (PDB, mmCIF, CML or SDF,
// optionally gzip), find its bonds, then write CML, print what it holds, edit and save it,
// or measure between its atoms.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <new>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include "base/error.h"
#include "base/io.h"
#include "base/text.h"

#include "chem/edit_history.h"
#include "chem/fragments.h"
#include "chem/measure.h"
#include "chem/molecule.h"
#include "chem/secondary.h"
#include "chem/selection.h"
#include "chem/write.h"
#include "cli/command.h"

namespace sx3d::cli {
namespace {

chem::ReadOptions read_options(Args& args) {
  chem::ReadOptions options;
  if (auto model = args.option("--model")) {
    if (*model == "all") {
      options.model = chem::kAllModels;
    } else {
      try {
        size_t used = 0;
        int n = std::stoi(*model, &used);
        if (used != model->size() || n < 1) throw std::invalid_argument("model");
        options.model = n;
      } catch (const std::exception&) {
        throw UsageError("--model expects a model number (1, 2, ...) or 'all', got '" + *model +
                         "'");
      }
    }
  }
  options.all_altlocs = args.flag("--all-altlocs");
  return options;
}

// "512", "64K", "200M", "2G" (binary units) to bytes.
size_t parse_size(const std::string& text, const char* option) {
  size_t used = 0;
  unsigned long long n = 0;
  try {
    n = std::stoull(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  std::string unit = used > 0 ? text.substr(used) : "";
  int shift = unit.empty()                 ? 0
              : unit == "K" || unit == "k" ? 10
              : unit == "M" || unit == "m" ? 20
              : unit == "G" || unit == "g" ? 30
                                           : -1;
  if (used == 0 || shift < 0 || text[0] == '-' || n > (SIZE_MAX >> shift))
    throw UsageError(std::string(option) + " expects a size in bytes (512, 64K, 200M, 2G), got '" +
                     text + "'");
  return static_cast<size_t>(n) << shift;
}

InputLimits input_limits(Args& args) {
  InputLimits limits;
  if (auto v = args.option("--max-input")) limits.max_bytes = parse_size(*v, "--max-input");
  if (auto v = args.option("--max-ratio")) {
    size_t used = 0;
    double r = -1;
    try {
      r = std::stod(*v, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != v->size() || !(r >= 0) || r > 1e9)
      throw UsageError("--max-ratio expects a number, 0 for no limit, got '" + *v + "'");
    limits.max_ratio = r;
  }
  return limits;
}

chem::Molecule load(const std::string& path, const chem::ReadOptions& options,
                    const InputLimits& limits) {
  try {
    std::string bytes = read_input(path, limits);
    // The format comes from the name (".gz" ignored); stdin is recognised by its content.
    chem::Molecule mol = chem::read_molecule(bytes, path, options);
    chem::perceive_bonds(mol);
    for (const std::string& w : mol.warnings) std::cerr << "warning: " << w << "\n";
    return mol;
  } catch (const std::bad_alloc&) {
    throw Error(path + ": not enough memory to read this molecule");
  }
}

constexpr const char* kReadUsage =
    "  --model N      read model N (default: the first); --model all reads every model\n"
    "  --all-altlocs  keep every alternate location (default: the highest-occupancy one)\n"
    "  --max-input S  refuse input larger than S bytes, on disk or inflated from gzip\n"
    "                 (512, 64K, 200M, 2G; default 2G)\n"
    "  --max-ratio R  refuse gzip that inflates past R times its size once past 64M\n"
    "                 (default 20; 0: no ratio limit)\n";

int run_pdb2cml(Args& args) {
  std::string out = args.option("-o").value_or("-");
  chem::ReadOptions options = read_options(args);
  InputLimits limits = input_limits(args);
  auto in = args.positionals(1, 1);
  chem::Molecule mol = load(in[0], options, limits);
  std::string cml;
  try {
    cml = chem::write_cml(mol);
  } catch (const std::bad_alloc&) {
    throw Error(in[0] + ": not enough memory to write its CML");
  }
  write_output(out, cml);
  return kOk;
}

// A JSON string; bytes that are not UTF-8 become U+FFFD.
std::string json_string(std::string_view s) {
  return nlohmann::json(std::string(s))
      .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

// Residues in a helix and in a strand: the helices and strands the file states (PDB HELIX and
// SHEET, mmCIF _struct_conf and _struct_sheet_range, our CML's list), else DSSP.
struct SecondaryCounts {
  size_t helix = 0, strand = 0;
  bool from_records = false;
  const char* source = "DSSP";  // in words, for the text output
};
SecondaryCounts secondary_counts(const chem::Molecule& mol) {
  SecondaryCounts c;
  std::vector<chem::Secondary> ss = chem::secondary_from_records(mol);
  c.from_records = !ss.empty();
  if (c.from_records)
    c.source = !mol.secondary_ranges.empty()
                   ? (mol.format == chem::Format::Mmcif ? "_struct_conf/_struct_sheet_range"
                                                        : "the file's helix and strand list")
                   : "HELIX/SHEET records";
  if (ss.empty()) ss = chem::compute_dssp(mol);
  for (chem::Secondary x : ss) {
    c.helix += chem::is_helix(x);
    c.strand += chem::is_strand(x);
  }
  return c;
}

int run_info(Args& args) {
  bool json = args.flag("--json");
  std::optional<std::string> query = args.option("--select");
  chem::ReadOptions options = read_options(args);
  InputLimits limits = input_limits(args);
  auto in = args.positionals(1, 1);
  // A query that does not parse is bad usage: said before the file is read.
  std::optional<chem::Selection> selection;
  if (query) {
    try {
      selection = chem::parse_selection(*query);
    } catch (const chem::SelectionError& e) {
      throw UsageError("--select: " + std::string(e.what()));
    }
  }
  chem::Molecule mol = load(in[0], options, limits);
  chem::Summary s = chem::summarize(mol);
  SecondaryCounts ss = secondary_counts(mol);
  std::vector<uint32_t> picked;
  if (selection) {
    std::vector<uint8_t> mask = chem::select_mask(mol, *selection);
    for (uint32_t i = 0; i < mask.size(); ++i)
      if (mask[i]) picked.push_back(i);
  }
  const chem::BondSource sources[] = {chem::BondSource::Conect, chem::BondSource::Template,
                                      chem::BondSource::Link, chem::BondSource::Distance,
                                      chem::BondSource::File};
  const chem::BondOrder orders[] = {chem::BondOrder::Single, chem::BondOrder::Double,
                                    chem::BondOrder::Triple, chem::BondOrder::Aromatic};
  std::string o;
  if (json) {
    o += "{\"name\": " + json_string(mol.name);
    o += ", \"id\": " + json_string(mol.id_code);
    o += ", \"atoms\": " + std::to_string(s.atoms);
    o += ", \"heavy_atoms\": " + std::to_string(s.heavy_atoms);
    o += ", \"hydrogens\": " + std::to_string(s.hydrogens);
    o += ", \"residues\": " + std::to_string(s.residues);
    o += ", \"chains\": " + std::to_string(s.chains);
    o += ", \"segments\": " + std::to_string(s.segments);
    o += ", \"models\": " + std::to_string(s.models);
    o += ", \"bonds\": " + std::to_string(s.bonds);
    o += ", \"bonds_by_source\": {";
    for (size_t i = 0; i < 5; ++i) {
      if (i) o += ", ";
      o += json_string(chem::bond_source_name(sources[i])) + ": " +
           std::to_string(s.bonds_by_source[static_cast<int>(sources[i])]);
    }
    o += "}, \"bonds_by_order\": {";
    for (size_t i = 0; i < 4; ++i) {
      if (i) o += ", ";
      o += json_string(chem::bond_order_name(orders[i])) + ": " +
           std::to_string(s.bonds_by_order[static_cast<int>(orders[i])]);
    }
    o += "}, \"elements\": {";
    for (size_t i = 0; i < s.elements.size(); ++i) {
      if (i) o += ", ";
      o += json_string(s.elements[i].first) + ": " + std::to_string(s.elements[i].second);
    }
    o += "}, \"secondary\": {\"source\": " + json_string(ss.from_records ? "records" : "dssp") +
         ", \"helix_residues\": " + std::to_string(ss.helix) +
         ", \"strand_residues\": " + std::to_string(ss.strand) + "}";
    if (selection) {
      o += ", \"selection\": {\"query\": " + json_string(*query) +
           ", \"count\": " + std::to_string(picked.size()) + ", \"atoms\": [";
      for (size_t i = 0; i < picked.size(); ++i) o += (i ? ", " : "") + std::to_string(picked[i]);
      o += "]}";
    }
    o += "}\n";
  } else {
    o += "name        " + mol.name + (mol.id_code.empty() ? "" : " (" + mol.id_code + ")") + "\n";
    o += "atoms       " + std::to_string(s.atoms) + " (" + std::to_string(s.heavy_atoms) +
         " heavy, " + std::to_string(s.hydrogens) + " hydrogens)\n";
    o += "residues    " + std::to_string(s.residues) + "\n";
    o += "chains      " + std::to_string(s.chains) + " by chain ID (" + std::to_string(s.segments) +
         (s.segments == 1 ? " segment" : " segments") +
         ": a chain's polymer, ligands and waters may be separate)\n";
    o += "models      " + std::to_string(s.models) + "\n";
    o += "bonds       " + std::to_string(s.bonds) + "\n";
    o += "  by source";
    for (auto src : sources)
      o += std::string(" ") + chem::bond_source_name(src) + " " +
           std::to_string(s.bonds_by_source[static_cast<int>(src)]);
    o += "\n  by order ";
    for (auto ord : orders)
      o += std::string(" ") + chem::bond_order_name(ord) + " " +
           std::to_string(s.bonds_by_order[static_cast<int>(ord)]);
    o += "\nelements   ";
    for (const auto& [symbol, count] : s.elements) o += " " + symbol + " " + std::to_string(count);
    o += "\nsecondary   " + std::to_string(ss.helix) + " helix, " + std::to_string(ss.strand) +
         " strand residues (" + ss.source + ")\n";
    if (selection) o += "selected    " + std::to_string(picked.size()) + " atoms\n";
  }
  std::cout << o;
  return kOk;
}

// "methyl, hydroxyl, ..., VAL": the fragments' table (chem/fragments.h) says which.
std::string fragment_list() {
  std::string list;
  for (std::string_view n : chem::fragment_names())
    list += (list.empty() ? "" : ", ") + std::string(n);
  return list;
}

// Text broken at spaces into lines of at most `width` characters, each indented.
std::string wrapped(const std::string& text, size_t indent, size_t width) {
  std::string out, line(indent, ' ');
  size_t pos = 0;
  while (pos < text.size()) {
    size_t end = text.find(' ', pos);
    if (end == std::string::npos) end = text.size();
    std::string word = text.substr(pos, end - pos);
    if (line.size() > indent && line.size() + 1 + word.size() > width) {
      out += line + "\n";
      line.assign(indent, ' ');
    }
    line += (line.size() > indent ? " " : "") + word;
    pos = end + 1;
  }
  return out + line + "\n";
}

// A query that must name exactly one atom (an anchor, a measured atom): its index.
uint32_t one_atom(const chem::Molecule& mol, const std::string& query, const std::string& what) {
  std::vector<uint32_t> atoms;
  try {
    atoms = chem::select_atoms(mol, query);
  } catch (const chem::SelectionError& e) {
    throw UsageError(what + ": '" + query + "': " + e.what());
  }
  if (atoms.size() != 1)
    throw Error(what + ": '" + query + "' selects " + std::to_string(atoms.size()) + " atoms in " +
                mol.name + "; expected exactly one (e.g. 'chain A and resi 10 " +
                "and name CA', or 'serial 42')");
  return atoms[0];
}

std::string describe(const chem::Molecule& mol, uint32_t i) {
  const chem::Atom& a = mol.atoms[i];
  const chem::Residue& r = mol.residue_of(a);
  std::string chain = mol.chain_of(a).name;
  return std::string(a.name) + " " + r.name + " " + std::to_string(r.seqnum) +
         (r.icode ? std::string(1, r.icode) : "") + (chain.empty() ? "" : " " + chain) +
         " (serial " + std::to_string(a.serial) + ")";
}

// Checks a query's syntax before the file is read: bad usage, said at once.
void check_query(const std::string& query, const std::string& what) {
  try {
    chem::parse_selection(query);
  } catch (const chem::SelectionError& e) {
    throw UsageError(what + ": '" + query + "': " + e.what());
  }
}

float parse_coordinate(const std::string& text, const std::string& what) {
  size_t used = 0;
  float v = 0;
  try {
    v = std::stof(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v))
    throw UsageError(what + ": expected a number, got '" + text + "'");
  return v;
}

int run_edit(Args& args) {
  std::optional<std::string> out = args.option("-o");
  if (auto o = args.option("--out")) {
    if (out) throw UsageError("-o and --out name the same thing: give one");
    out = o;
  }
  auto format_name = args.choice("--format", {"pdb", "cif", "cml", "sdf"});
  std::vector<std::string> deletes = args.options("--delete");
  std::vector<std::string> fragments = args.options("--add-fragment");
  std::vector<std::string> moves = args.options("--move");
  chem::ReadOptions options = read_options(args);
  options.keep_source = true;  // a saved PDB keeps every record no edit touched
  InputLimits limits = input_limits(args);
  auto in = args.positionals(1, 1);
  if (!out) throw UsageError("edit: -o OUT (or --out OUT) is required: where to save");
  chem::Format format = chem::Format::Unknown;
  if (format_name) {
    const std::string& f = *format_name;
    format = f == "pdb"   ? chem::Format::Pdb
             : f == "cif" ? chem::Format::Mmcif
             : f == "cml" ? chem::Format::Cml
                          : chem::Format::Sdf;
  } else {
    format = chem::guess_format({}, *out);
    if (format == chem::Format::Unknown)
      throw UsageError("edit: cannot tell the format from '" + *out +
                       "': name it .pdb .cif .cml or .sdf, or give --format pdb|cif|cml|sdf");
  }
  for (const std::string& q : deletes) check_query(q, "--delete");
  struct FragmentArg {
    std::string name, query;
  };
  std::vector<FragmentArg> fragment_args;
  for (const std::string& f : fragments) {
    size_t colon = f.find(':');
    if (colon == std::string::npos || colon == 0 || colon + 1 == f.size())
      throw UsageError("--add-fragment expects NAME:ATOM (e.g. methyl:'serial 12'), got '" + f +
                       "'");
    FragmentArg a{f.substr(0, colon), f.substr(colon + 1)};
    bool known = false;
    for (std::string_view n : chem::fragment_names()) known = known || equal_nocase(n, a.name);
    if (!known)
      throw UsageError("--add-fragment: unknown fragment '" + a.name +
                       "' (known: " + fragment_list() + ")");
    check_query(a.query, "--add-fragment");
    fragment_args.push_back(a);
  }
  struct MoveArg {
    std::string query;
    chem::Position to;
  };
  std::vector<MoveArg> move_args;
  for (const std::string& m : moves) {
    size_t colon = m.rfind(':');
    std::string where = colon == std::string::npos ? "" : m.substr(colon + 1);
    size_t c1 = where.find(','), c2 = c1 == std::string::npos ? c1 : where.find(',', c1 + 1);
    if (colon == std::string::npos || colon == 0 || c2 == std::string::npos)
      throw UsageError("--move expects ATOM:X,Y,Z (e.g. 'serial 12':1.5,-2,3.25), got '" + m + "'");
    MoveArg a;
    a.query = m.substr(0, colon);
    a.to = {parse_coordinate(where.substr(0, c1), "--move"),
            parse_coordinate(where.substr(c1 + 1, c2 - c1 - 1), "--move"),
            parse_coordinate(where.substr(c2 + 1), "--move")};
    check_query(a.query, "--move");
    move_args.push_back(a);
  }

  chem::Molecule mol = load(in[0], options, limits);
  chem::EditHistory history;
  for (const std::string& q : deletes) {
    std::vector<uint32_t> atoms = chem::select_atoms(mol, q);
    chem::apply(mol, history, chem::delete_edit(atoms));
    std::cerr << "deleted " << atoms.size() << " atoms: " << q << "\n";
  }
  for (const FragmentArg& f : fragment_args) {
    uint32_t anchor = one_atom(mol, f.query, "--add-fragment " + f.name);
    size_t before = mol.atoms.size();
    chem::apply(mol, history, chem::fragment_edit(f.name, anchor));
    std::cerr << "added " << f.name << " (" << mol.atoms.size() - before << " atoms) to "
              << describe(mol, anchor) << "\n";
  }
  for (const MoveArg& m : move_args) {
    uint32_t atom = one_atom(mol, m.query, "--move");
    chem::apply(mol, history, chem::move_edit({atom}, {m.to}));
    std::cerr << "moved " << describe(mol, atom) << "\n";
  }
  std::string text;
  try {
    text = chem::write_molecule(mol, format);
  } catch (const std::bad_alloc&) {
    throw Error(in[0] + ": not enough memory to write it");
  }
  write_output(*out, text);
  return kOk;
}

int run_measure(Args& args) {
  bool json = args.flag("--json");
  chem::ReadOptions options = read_options(args);
  InputLimits limits = input_limits(args);
  auto words = args.positionals(3, 5);
  std::vector<std::string> queries(words.begin() + 1, words.end());
  for (const std::string& q : queries) check_query(q, "measure");
  chem::Molecule mol = load(words[0], options, limits);
  std::vector<uint32_t> atoms;
  for (size_t i = 0; i < queries.size(); ++i)
    atoms.push_back(one_atom(mol, queries[i], std::string("atom ") + char('A' + i)));
  double value = 0;
  const char* what = "distance";
  const char* unit = "A";
  if (atoms.size() == 2) {
    value = chem::distance(mol, atoms[0], atoms[1]);
  } else if (atoms.size() == 3) {
    value = chem::angle(mol, atoms[0], atoms[1], atoms[2]);
    what = "angle";
    unit = "degrees";
  } else {
    value = chem::dihedral(mol, atoms[0], atoms[1], atoms[2], atoms[3]);
    what = "dihedral";
    unit = "degrees";
  }
  char number[32];
  std::snprintf(number, sizeof number, atoms.size() == 2 ? "%.3f" : "%.2f", value);
  std::string o;
  if (json) {
    o = "{\"" + std::string(what) + "\": " + number + ", \"atoms\": [";
    for (size_t i = 0; i < atoms.size(); ++i) o += (i ? ", " : "") + std::to_string(atoms[i]);
    o += "]}\n";
  } else {
    o = std::string(what) + " " + number + " " + unit + "\n";
    for (uint32_t a : atoms) o += "  " + describe(mol, a) + "\n";
  }
  std::cout << o;
  return kOk;
}

const CommandRegistration pdb2cml_registration{{
    "pdb2cml",
    "convert PDB or mmCIF (optionally .gz) to CML with perceived bonds",
    std::string("shaderx3d pdb2cml IN [-o OUT] [--model N|all] [--all-altlocs] [--max-input S]\n"
                "                  [--max-ratio R]\n"
                "  IN      .pdb .ent .cif .mmcif .sdf .mol (.gz too), or - for stdin\n"
                "  -o OUT  output file (default: - for stdout)\n") +
        kReadUsage,
    run_pdb2cml,
}};

const CommandRegistration info_registration{{
    "info",
    "print atoms, residues, chains, models, bonds and elements of a molecule file",
    std::string("shaderx3d info IN [--json] [--select QUERY] [--model N|all] [--all-altlocs]\n"
                "               [--max-input S] [--max-ratio R]\n"
                "  IN      .pdb .ent .cif .mmcif .cml .sdf .mol (.gz too), or - for stdin\n"
                "  --json  one JSON object: atoms, heavy_atoms, hydrogens, residues, chains (by\n"
                "          chain ID), segments (chain entries: a chain's polymer, ligands and\n"
                "          waters may be separate), models, bonds (numbers), bonds_by_source,\n"
                "          bonds_by_order, elements, secondary (helix and strand residues, from\n"
                "          the file's records: PDB HELIX/SHEET, mmCIF _struct_conf and\n"
                "          _struct_sheet_range, CML; or DSSP), selection (with --select)\n"
                "  --select QUERY  count the atoms a selection names, e.g. 'chain A and resi\n"
                "          10-20', 'within 5 of resname HEM', 'protein and not hydrogen';\n"
                "          with --json also their indices (the language: src/chem/selection.h)\n") +
        kReadUsage,
    run_info,
}};

const CommandRegistration edit_registration{{
    "edit",
    "delete atoms, add fragments, move atoms, and save as PDB, mmCIF, CML or SDF",
    std::string(
        "shaderx3d edit IN -o OUT [--format pdb|cif|cml|sdf] [--delete QUERY]...\n"
        "               [--add-fragment NAME:ATOM]... [--move ATOM:X,Y,Z]... [read options]\n"
        "  IN      .pdb .ent .cif .mmcif .cml .sdf .mol (.gz too), or - for stdin\n"
        "  -o OUT, --out OUT  where to save; the format from its extension (.pdb .cif .cml\n"
        "          .sdf) or --format. A PDB input saved as PDB keeps every record no edit\n"
        "          touched byte for byte (src/chem/write.h)\n"
        "  --delete QUERY  delete the atoms a selection names, and their bonds, e.g.\n"
        "          'water', 'chain B', 'resname HEM' (the language: src/chem/selection.h)\n"
        "  --add-fragment NAME:ATOM  bond fragment NAME to the one atom ATOM selects, e.g.\n"
        "          methyl:'resi 10 and name OG'; water is hydrogen-bonded (2.8 A), an amino\n"
        "          acid's N bonded to ATOM. NAME is one of\n" +
        wrapped(fragment_list(), 10, 84) +
        "  --move ATOM:X,Y,Z  move the one atom ATOM selects to X, Y, Z (Angstrom)\n"
        "  The edits run in this order: every --delete, then every --add-fragment, then every\n"
        "  --move, each in the order given; each query names atoms of the molecule as the\n"
        "  edits before it left it.\n") +
        kReadUsage,
    run_edit,
}};

const CommandRegistration measure_registration{{
    "measure",
    "print the distance, angle or dihedral between two, three or four atoms",
    std::string("shaderx3d measure IN A B [C [D]] [--json] [read options]\n"
                "  IN      .pdb .ent .cif .mmcif .cml .sdf .mol (.gz too), or - for stdin\n"
                "  A B ... selection queries that each name one atom, e.g. 'serial 12' or\n"
                "          'chain A and resi 10 and name CA'\n"
                "  two atoms: their distance (A); three: the angle A-B-C at B (degrees); four:\n"
                "          the dihedral A-B-C-D (degrees, -180 to 180, IUPAC sign)\n"
                "  --json  {\"distance\"|\"angle\"|\"dihedral\": value, \"atoms\": [indices]}\n") +
        kReadUsage,
    run_measure,
}};

}  // namespace
}  // namespace sx3d::cli
