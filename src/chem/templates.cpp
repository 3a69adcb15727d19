#include "chem/templates.h"

#include <algorithm>
#include <cstring>
#include <string>

#include "chem/builder.h"

namespace sx3d::chem {
namespace {

// One definition: residue names (the first is the main one, the rest are variants and
// other programs' names), kind, bonds. A bond is "A-B" (single), "A=B" (double), "A#B"
// (triple) or "A:B" (aromatic). Atom names as in the CCD (PDB v3).
struct Definition {
  const char* names;
  ResidueKind kind;
  const char* bonds;
  const char* lone_atoms;  // heavy atoms in no bond of the template (water O, ions)
};

#define BACKBONE "N-CA CA-C C=O C-OXT "
#define PHENYL "CA-CB CB-CG CG:CD1 CD1:CE1 CE1:CZ CZ:CE2 CE2:CD2 CD2:CG "
#define SUGAR_PHOSPHATE \
  "OP3-P P=OP1 P-OP2 P-O5' O5'-C5' C5'-C4' C4'-O4' C4'-C3' C3'-O3' C3'-C2' C2'-C1' C1'-O4' "
#define RIBOSE "C2'-O2' "
#define PURINE "N9:C8 C8:N7 N7:C5 C5:C6 C6:N1 N1:C2 C2:N3 N3:C4 C4:C5 C4:N9 C1'-N9 "
#define PYRIMIDINE "C1'-N1 N1:C2 C2:N3 N3:C4 C4:C5 C5:C6 C6:N1 C2=O2 "
#define ADENINE PURINE "C6-N6 "
#define GUANINE PURINE "C6=O6 C2-N2 "
#define HYPOXANTHINE PURINE "C6=O6 "
#define CYTOSINE PYRIMIDINE "C4-N4 "
#define URACIL PYRIMIDINE "C4=O4 "

const Definition kDefinitions[] = {
    // The 20 amino acids with protonation variants (Amber, CHARMM, GROMACS names).
    {"ALA", ResidueKind::AminoAcid, BACKBONE "CA-CB", ""},
    {"ARG ARN", ResidueKind::AminoAcid, BACKBONE "CA-CB CB-CG CG-CD CD-NE NE-CZ CZ-NH1 CZ=NH2", ""},
    {"ASN", ResidueKind::AminoAcid, BACKBONE "CA-CB CB-CG CG=OD1 CG-ND2", ""},
    {"ASP ASH", ResidueKind::AminoAcid, BACKBONE "CA-CB CB-CG CG=OD1 CG-OD2", ""},
    {"CYS CYX CYM", ResidueKind::AminoAcid, BACKBONE "CA-CB CB-SG", ""},
    {"GLN", ResidueKind::AminoAcid, BACKBONE "CA-CB CB-CG CG-CD CD=OE1 CD-NE2", ""},
    {"GLU GLH", ResidueKind::AminoAcid, BACKBONE "CA-CB CB-CG CG-CD CD=OE1 CD-OE2", ""},
    {"GLY", ResidueKind::AminoAcid, BACKBONE, ""},
    {"HIS HID HIE HIP HSD HSE HSP", ResidueKind::AminoAcid,
     BACKBONE "CA-CB CB-CG CG:ND1 ND1:CE1 CE1:NE2 NE2:CD2 CD2:CG", ""},
    {"ILE", ResidueKind::AminoAcid, BACKBONE "CA-CB CB-CG1 CB-CG2 CG1-CD1", ""},
    {"LEU", ResidueKind::AminoAcid, BACKBONE "CA-CB CB-CG CG-CD1 CG-CD2", ""},
    {"LYS LYN", ResidueKind::AminoAcid, BACKBONE "CA-CB CB-CG CG-CD CD-CE CE-NZ", ""},
    {"MET", ResidueKind::AminoAcid, BACKBONE "CA-CB CB-CG CG-SD SD-CE", ""},
    {"PHE", ResidueKind::AminoAcid, BACKBONE PHENYL, ""},
    {"PRO", ResidueKind::AminoAcid, BACKBONE "CA-CB CB-CG CG-CD CD-N", ""},
    {"SER", ResidueKind::AminoAcid, BACKBONE "CA-CB CB-OG", ""},
    {"THR", ResidueKind::AminoAcid, BACKBONE "CA-CB CB-OG1 CB-CG2", ""},
    {"TRP", ResidueKind::AminoAcid,
     BACKBONE "CA-CB CB-CG CG:CD1 CD1:NE1 NE1:CE2 CE2:CD2 CD2:CG CE2:CZ2 CZ2:CH2 CH2:CZ3 "
              "CZ3:CE3 CE3:CD2",
     ""},
    {"TYR", ResidueKind::AminoAcid, BACKBONE PHENYL "CZ-OH", ""},
    {"VAL", ResidueKind::AminoAcid, BACKBONE "CA-CB CB-CG1 CB-CG2", ""},
    // Common relatives: selenomethionine and selenocysteine (often in ATOM records of
    // crystal structures), pyrrolysine-free; the ACE and NME caps of simulations.
    {"MSE", ResidueKind::AminoAcid, BACKBONE "CA-CB CB-CG CG-SE SE-CE", ""},
    {"SEC", ResidueKind::AminoAcid, BACKBONE "CA-CB CB-SE", ""},
    {"ACE", ResidueKind::AminoAcid, "C=O C-CH3", ""},
    {"NME", ResidueKind::AminoAcid, "N-C", ""},
    // Nucleotides: RNA A C G U I, DNA DA DC DG DT DI DU, and the old three-letter names.
    {"A ADE RA", ResidueKind::Nucleotide, SUGAR_PHOSPHATE RIBOSE ADENINE, ""},
    {"C CYT RC", ResidueKind::Nucleotide, SUGAR_PHOSPHATE RIBOSE CYTOSINE, ""},
    {"G GUA RG", ResidueKind::Nucleotide, SUGAR_PHOSPHATE RIBOSE GUANINE, ""},
    {"U URA URI RU", ResidueKind::Nucleotide, SUGAR_PHOSPHATE RIBOSE URACIL, ""},
    {"I", ResidueKind::Nucleotide, SUGAR_PHOSPHATE RIBOSE HYPOXANTHINE, ""},
    {"DA", ResidueKind::Nucleotide, SUGAR_PHOSPHATE ADENINE, ""},
    {"DC", ResidueKind::Nucleotide, SUGAR_PHOSPHATE CYTOSINE, ""},
    {"DG", ResidueKind::Nucleotide, SUGAR_PHOSPHATE GUANINE, ""},
    {"DT THY", ResidueKind::Nucleotide, SUGAR_PHOSPHATE URACIL "C5-C7", ""},
    {"DU", ResidueKind::Nucleotide, SUGAR_PHOSPHATE URACIL, ""},
    {"DI", ResidueKind::Nucleotide, SUGAR_PHOSPHATE HYPOXANTHINE, ""},
    // Water under the names programs give it.
    {"HOH WAT H2O DOD TIP TIP3 SOL", ResidueKind::Water, "", "O OW OH2"},
    // Single-atom ions: no bonds (metal coordination is not drawn unless a file states it).
    {"NA", ResidueKind::Ion, "", "NA"},
    {"K", ResidueKind::Ion, "", "K"},
    {"LI", ResidueKind::Ion, "", "LI"},
    {"RB", ResidueKind::Ion, "", "RB"},
    {"CS", ResidueKind::Ion, "", "CS"},
    {"MG", ResidueKind::Ion, "", "MG"},
    {"CA", ResidueKind::Ion, "", "CA"},
    {"SR", ResidueKind::Ion, "", "SR"},
    {"BA", ResidueKind::Ion, "", "BA"},
    {"ZN", ResidueKind::Ion, "", "ZN"},
    {"MN", ResidueKind::Ion, "", "MN"},
    {"FE FE2", ResidueKind::Ion, "", "FE"},
    {"CO", ResidueKind::Ion, "", "CO"},
    {"NI", ResidueKind::Ion, "", "NI"},
    {"CU CU1", ResidueKind::Ion, "", "CU"},
    {"CD", ResidueKind::Ion, "", "CD"},
    {"HG", ResidueKind::Ion, "", "HG"},
    {"AL", ResidueKind::Ion, "", "AL"},
    {"F", ResidueKind::Ion, "", "F"},
    {"CL", ResidueKind::Ion, "", "CL"},
    {"BR", ResidueKind::Ion, "", "BR"},
    {"IOD", ResidueKind::Ion, "", "I"},
};

struct Library {
  std::vector<ResidueTemplate> templates;
  std::vector<std::pair<PackedName, uint16_t>> by_name;  // sorted

  Library() {
    templates.reserve(sizeof kDefinitions / sizeof kDefinitions[0]);
    for (const Definition& d : kDefinitions) {
      std::vector<std::string_view> names = detail::split_words(d.names);
      ResidueTemplate t;
      t.name = names[0];
      t.kind = d.kind;
      auto atom = [&](std::string_view n) {
        PackedName p = pack_name(n);
        int i = t.find(p);
        if (i >= 0) return static_cast<uint8_t>(i);
        t.atoms.push_back(p);
        return static_cast<uint8_t>(t.atoms.size() - 1);
      };
      for (std::string_view bond : detail::split_words(d.bonds)) {
        size_t sep = bond.find_first_of("-=#:");
        TemplateBond b;
        b.a = atom(bond.substr(0, sep));
        b.b = atom(bond.substr(sep + 1));
        char c = bond[sep];
        b.order = c == '='   ? BondOrder::Double
                  : c == '#' ? BondOrder::Triple
                  : c == ':' ? BondOrder::Aromatic
                             : BondOrder::Single;
        t.bonds.push_back(b);
      }
      for (std::string_view n : detail::split_words(d.lone_atoms)) atom(n);
      auto link = [&](const char* n) { return static_cast<int8_t>(t.find(pack_name(n))); };
      if (t.kind == ResidueKind::AminoAcid) {
        t.link_n = link("N");
        t.link_c = link("C");
        if (t.name == "CYS") t.link_sg = link("SG");
      } else if (t.kind == ResidueKind::Nucleotide) {
        t.link_p = link("P");
        t.link_o3 = link("O3'");
      }
      uint16_t index = static_cast<uint16_t>(templates.size());
      templates.push_back(std::move(t));
      for (std::string_view n : names) by_name.emplace_back(pack_name(n), index);
    }
    std::sort(by_name.begin(), by_name.end());
  }
};

const Library& library() {
  static const Library lib;
  return lib;
}

}  // namespace

PackedName pack_name(std::string_view name) {
  PackedName p = 0;
  size_t n = name.size() < 8 ? name.size() : 8;
  std::memcpy(&p, name.data(), n);
  return p;
}

const ResidueTemplate* find_template(std::string_view residue_name) {
  if (residue_name.size() > 7) return nullptr;
  const Library& lib = library();
  PackedName key = pack_name(residue_name);
  auto it =
      std::lower_bound(lib.by_name.begin(), lib.by_name.end(), std::make_pair(key, uint16_t(0)));
  if (it == lib.by_name.end() || it->first != key) return nullptr;
  return &lib.templates[it->second];
}

PackedName normalize_atom_name(const ResidueTemplate& t, std::string_view n) {
  // PDB v2 and older programs: "C1*" for C1', O1P/O2P/O3P for OP1/OP2/OP3, C5M for the
  // thymine methyl C7; CHARMM: OT1/OT2 for O/OXT and CD for isoleucine's CD1.
  char buf[8] = {};
  size_t len = n.size() < 8 ? n.size() : 8;
  for (size_t i = 0; i < len; ++i) buf[i] = n[i] == '*' ? '\'' : n[i];
  std::string_view s(buf, len);
  if (t.kind == ResidueKind::Nucleotide) {
    if (s == "O1P") return pack_name("OP1");
    if (s == "O2P") return pack_name("OP2");
    if (s == "O3P") return pack_name("OP3");
    if (s == "C5M") return pack_name("C7");
  } else if (t.kind == ResidueKind::AminoAcid) {
    if (s == "OT1") return pack_name("O");
    if (s == "OT2") return pack_name("OXT");
    if (s == "CD" && t.name == "ILE") return pack_name("CD1");
  }
  return pack_name(s);
}

}  // namespace sx3d::chem
