// shaderx3d pdb2cml and info: read a molecule (PDB, mmCIF or CML, optionally gzip), find its
// bonds, then write CML or print what it holds.
#include <cstdio>
#include <iostream>
#include <string>

#include "base/io.h"
#include "chem/molecule.h"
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

chem::Molecule load(const std::string& path, const chem::ReadOptions& options) {
  std::string bytes = read_input(path);
  // The format comes from the name (".gz" ignored); stdin is recognised by its content.
  chem::Molecule mol = chem::read_molecule(bytes, path, options);
  chem::perceive_bonds(mol);
  return mol;
}

constexpr const char* kReadUsage =
    "  --model N      read model N (default: the first); --model all reads every model\n"
    "  --all-altlocs  keep every alternate location (default: the highest-occupancy one)\n";

int run_pdb2cml(Args& args) {
  std::string out = args.option("-o").value_or("-");
  chem::ReadOptions options = read_options(args);
  auto in = args.positionals(1, 1);
  chem::Molecule mol = load(in[0], options);
  write_output(out, chem::write_cml(mol));
  return kOk;
}

std::string json_string(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

int run_info(Args& args) {
  bool json = args.flag("--json");
  chem::ReadOptions options = read_options(args);
  auto in = args.positionals(1, 1);
  chem::Molecule mol = load(in[0], options);
  chem::Summary s = chem::summarize(mol);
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
    o += "}}\n";
  } else {
    o += "name        " + mol.name + (mol.id_code.empty() ? "" : " (" + mol.id_code + ")") + "\n";
    o += "atoms       " + std::to_string(s.atoms) + " (" + std::to_string(s.heavy_atoms) +
         " heavy, " + std::to_string(s.hydrogens) + " hydrogens)\n";
    o += "residues    " + std::to_string(s.residues) + "\n";
    o += "chains      " + std::to_string(s.chains) + "\n";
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
    o += "\n";
  }
  std::cout << o;
  return kOk;
}

const CommandRegistration pdb2cml_registration{{
    "pdb2cml",
    "convert PDB or mmCIF (optionally .gz) to CML with perceived bonds",
    std::string("shaderx3d pdb2cml IN [-o OUT] [--model N|all] [--all-altlocs]\n"
                "  IN      .pdb .ent .cif .mmcif .sdf .mol (.gz too), or - for stdin\n"
                "  -o OUT  output file (default: - for stdout)\n") +
        kReadUsage,
    run_pdb2cml,
}};

const CommandRegistration info_registration{{
    "info",
    "print atoms, residues, chains, models, bonds and elements of a molecule file",
    std::string("shaderx3d info IN [--json] [--model N|all] [--all-altlocs]\n"
                "  IN      .pdb .ent .cif .mmcif .cml .sdf .mol (.gz too), or - for stdin\n"
                "  --json  one JSON object: atoms, heavy_atoms, hydrogens, residues, chains,\n"
                "          models, bonds (numbers), bonds_by_source, bonds_by_order, elements\n") +
        kReadUsage,
    run_info,
}};

}  // namespace
}  // namespace sx3d::cli
