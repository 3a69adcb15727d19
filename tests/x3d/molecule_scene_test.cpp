// CML / PDB -> X3D: the written scenes validate against the X3D 4.0 schema, carry one
// prototype instance per atom of the right element class (counts from xmllint / gemmi on
// the inputs, not from our reader), and the embedded shader is what glslang accepts.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "base/error.h"
#include "chem/molecule.h"
#include "render/molecule_geometry.h"
#include "x3d/molecule_scene.h"
#include "x3d/scene_compare.h"
#include "x3d/vrml.h"
#include "x3d/x3d_test_util.h"
#include "x3d/x3d_xml.h"

namespace sx3d::x3d {
namespace {

using testing::data_path;
using testing::run;

MoleculeSceneOptions classic() {
  MoleculeSceneOptions o;
  o.profile = Profile::kClassic;
  return o;
}

std::vector<std::string> cml_files() {
  auto a = testing::files_under(data_path("cml"), {".cml", ".xml"});
  return a;
}

chem::Molecule load(const std::string& path) {
  std::string bytes = read_input(path);
  chem::Molecule mol = chem::read_molecule(bytes, input_name_lower(path));
  if (mol.bonds.empty()) chem::perceive_bonds(mol);
  return mol;
}

size_t xpath_count(const std::string& file, const std::string& xpath) {
  std::string out;
  EXPECT_EQ(run("xmllint --nonet --xpath \"count(" + xpath + ")\" " + file, &out), 0) << out;
  return std::stoul(out);
}

// The bonds of a CML file by order, counted by xmllint: single (1, S or none), double (2, D,
// and A, drawn as double), triple (3, T).
struct CmlBondOrders {
  size_t single, dbl, triple;
};
CmlBondOrders cml_bond_orders(const std::string& path) {
  std::string bonds = "//*[local-name()='bond']";
  return {xpath_count(path, bonds + "[normalize-space(@order)='1' or @order='S' or not(@order)]"),
          xpath_count(path, bonds + "[normalize-space(@order)='2' or @order='D' or @order='A']"),
          xpath_count(path, bonds + "[normalize-space(@order)='3' or @order='T']")};
}

std::map<std::string, size_t> instances_by_type(const Scene& s) {
  std::map<std::string, size_t> m;
  for (const Node& n : s.nodes)
    if (n.kind == NodeKind::kProtoInstance) ++m[n.type];
  return m;
}

// InstancedShape is not in X3D 4.0: validate everything else by writing it as a Shape
// without the per-instance fields (README.md says so).
Scene without_instancing(Scene s) {
  for (Node& n : s.nodes)
    if (n.type == "InstancedShape") {
      n.type = "Shape";
      n.spec = find_node_spec_index("Shape");
      std::erase_if(n.fields, [](const Field& f) {
        return f.name == "translations" || f.name == "rotations" || f.name == "scales";
      });
    }
  std::erase_if(s.components, [](const Component& c) { return c.name == "X_ITE"; });
  return s;
}

TEST(MoleculeScene, EveryCmlFileGivesValidX3dInEveryStyle) {
  auto files = cml_files();
  ASSERT_GE(files.size(), 16u);
  for (const std::string& path : files) {
    SCOPED_TRACE(path);
    chem::Molecule mol = load(path);
    for (Style style :
         {Style::kBallAndStick, Style::kSpacefill, Style::kSticks, Style::kWireframe}) {
      MoleculeSceneOptions o;
      o.style = style;
      o.profile = Profile::kClassic;
      o.loq = style == Style::kBallAndStick;
      o.labels = style == Style::kSpacefill;
      std::string text = write_x3d_xml(molecule_scene(mol, o));
      EXPECT_EQ(testing::validate_x3d(text, "cml.x3d"), "") << style_name(style);
    }
  }
}

TEST(MoleculeScene, OneInstancePerAtomOfItsElementClass) {
  // Element counts by xmllint over the CML itself (CML 2 elementType attributes).
  for (const char* name :
       {"caffeine.cml", "ethane.cml", "octane.cml", "GLY.cml", "ferrocene.cml"}) {
    std::string path = data_path(std::string("cml/") + name);
    SCOPED_TRACE(path);
    Scene s = molecule_scene(load(path), classic());
    auto by = instances_by_type(s);
    auto count = [&](const std::string& cond) {
      return xpath_count(path, "//*[local-name()='atom'][" + cond + "]");
    };
    EXPECT_EQ(by["Carbon"], count("@elementType='C'"));
    EXPECT_EQ(by["Hydrogen"], count("@elementType='H'"));
    EXPECT_EQ(by["Nitrogen"], count("@elementType='N'"));
    EXPECT_EQ(by["Oxygen"], count("@elementType='O'"));
    EXPECT_EQ(by["Other"], count("not(contains('|C|H|N|O|P|S|', concat('|', @elementType, '|')))"));
    // Two half bonds per single bond, four per double, six per triple (CML order 1/2/3/S/D/T/A).
    auto [single, dbl, triple] = cml_bond_orders(path);
    EXPECT_EQ(by["Bond"], 2 * single + 4 * dbl + 6 * triple);
  }
}

TEST(MoleculeScene, PdbAtomCountsMatchGemmi) {
  for (const char* name : {"1CRN.pdb", "304D.pdb", "1ORC.pdb"}) {
    std::string path = data_path(std::string("pdb/") + name);
    SCOPED_TRACE(path);
    std::string out;
    ASSERT_EQ(
        run("/usr/bin/python3 -c \"import gemmi; st=gemmi.read_structure('" + path +
                "'); st.remove_alternative_conformations(); print(st[0].count_atom_sites())\"",
            &out),
        0)
        << out;
    size_t expected = std::stoul(out);
    chem::Molecule mol = chem::load_molecule(read_input(path), name);
    Scene s = molecule_scene(mol, classic());
    size_t atoms = 0;
    for (const auto& [type, n] : instances_by_type(s))
      if (type != "Bond") atoms += n;
    EXPECT_EQ(atoms, expected);
    EXPECT_EQ(testing::validate_x3d(write_x3d_xml(s), "pdb.x3d"), "");
  }
}

TEST(MoleculeScene, InstancedProfileIsAFewNodesAndValidatesApartFromInstancedShape) {
  chem::Molecule mol = chem::load_molecule(read_input(data_path("pdb/4HHB.pdb")), "4hhb.pdb");
  for (Style style : {Style::kBallAndStick, Style::kSpacefill}) {
    MoleculeSceneOptions o;
    o.style = style;
    Scene s = molecule_scene(mol, o);  // auto: 4779 atoms is below the threshold
    EXPECT_GT(instances_by_type(s).size(), 0u);
    o.profile = Profile::kInstanced;
    Scene inst = molecule_scene(mol, o);
    EXPECT_LT(inst.nodes.size(), 120u);
    size_t translations = 0;
    for (const Node& n : inst.nodes)
      if (n.type == "InstancedShape" && n.def.find("Atoms") != std::string::npos)
        translations += n.find("translations")->value.count();
    EXPECT_EQ(translations, mol.atoms.size());
    std::string text = write_x3d_xml(inst);
    // Bytes per atom (4HHB: 27.6 spacefill; ball-and-stick 99.2: one cylinder per bond, 10
    // numbers; bench_x3d's 1AON copies took 144 with two half cylinders per bond of two classes).
    double per_atom = static_cast<double>(text.size()) / static_cast<double>(mol.atoms.size());
    EXPECT_LE(per_atom, style == Style::kSpacefill ? 40.0 : 105.0);
    EXPECT_NE(testing::validate_x3d(text, "inst.x3d"), "");  // 4.0 does not know InstancedShape
    EXPECT_EQ(testing::validate_x3d(write_x3d_xml(without_instancing(inst)), "inst_rest.x3d"), "");
    // and it reads back the same
    EXPECT_FALSE(compare_scenes(inst, read_x3d_xml(text)));
  }
}

// The instanced bonds: one InstancedShape per pair of element classes (A before B in class
// order), one cylinder per bond strand (counts from xmllint over the CML), the shader's
// baseColorA / baseColorB the two classes' colours, and each single bond's cylinder, as read
// back from the text, running from an atom of class A (its y = -0.5 end) to an atom of class
// B (y = +0.5) within 0.003 A: the written digits (3 decimals, axes included) cost less than
// that, a hundredth of a pixel at the default view of a protein.
// 1AON (58,870 atoms, as many bonds) is above the sizes from which the instanced profile fills
// bonds, and formats big arrays, in two halves at once. Every pair's cylinders must still be
// its bonds in file order, every class's atoms in file order, and the text must read back to
// the very numbers of the scene.
TEST(MoleculeScene, InstancedBigMoleculeKeepsFileOrderAcrossHalves) {
  chem::Molecule mol = chem::load_molecule(read_input(data_path("pdb/1AON.pdb.gz")), "1aon.pdb");
  ASSERT_GT(mol.bonds.size(), 50000u);
  MoleculeSceneOptions o;
  o.profile = Profile::kInstanced;
  Scene s = molecule_scene(mol, o);
  auto name_of = [](int c) {
    return std::string(chem::element_class_info(static_cast<chem::ElementClass>(c)).name);
  };
  auto class_of = [](const chem::Atom& a) {
    return static_cast<int>(chem::element_class(a.element));
  };
  std::map<std::string, std::vector<const chem::Bond*>> bonds_of;
  for (const chem::Bond& b : mol.bonds) {
    int ca = class_of(mol.atoms[b.a]), cb = class_of(mol.atoms[b.b]);
    bonds_of[name_of(std::min(ca, cb)) + name_of(std::max(ca, cb)) + "Bonds"].push_back(&b);
  }
  std::map<std::string, std::vector<const chem::Atom*>> atoms_of;
  for (const chem::Atom& a : mol.atoms) atoms_of[name_of(class_of(a)) + "Atoms"].push_back(&a);

  size_t cylinders = 0, atoms = 0;
  for (const Node& n : s.nodes) {
    if (n.type != "InstancedShape") continue;
    SCOPED_TRACE(n.def);
    const auto& t = n.find("translations")->value.as<float>();
    if (atoms_of.count(n.def)) {
      const auto& list = atoms_of[n.def];
      ASSERT_EQ(t.size(), 3 * list.size());
      const Node& meta = s.node(n.find("metadata")->value.nodes()[0]);
      const auto& serials = meta.find("value")->value.as<int32_t>();
      ASSERT_EQ(serials.size(), list.size());
      for (size_t i = 0; i < list.size(); ++i) {
        ASSERT_EQ(serials[i], list[i]->serial) << i;
        ASSERT_NEAR(t[3 * i], list[i]->x, 6e-4) << i;
        ASSERT_NEAR(t[3 * i + 2], list[i]->z, 6e-4) << i;
      }
      atoms += list.size();
      continue;
    }
    ASSERT_TRUE(bonds_of.count(n.def));
    const auto& sc = n.find("scales")->value.as<float>();
    size_t at = 0;  // cylinder index
    for (const chem::Bond* b : bonds_of[n.def]) {
      const chem::Atom &p = mol.atoms[b->a], &q = mol.atoms[b->b];
      float dx = q.x - p.x, dy = q.y - p.y, dz = q.z - p.z;
      int strands = b->order == chem::BondOrder::Triple ? 3
                    : b->order == chem::BondOrder::Double || b->order == chem::BondOrder::Aromatic
                        ? 2
                        : 1;
      ASSERT_LE(3 * (at + static_cast<size_t>(strands)), t.size());
      // The strands' middle is the bond's middle, each strand as long as the bond.
      float mx = 0, my = 0;
      for (int k = 0; k < strands; ++k, ++at) {
        mx += t[3 * at] / static_cast<float>(strands);
        my += t[3 * at + 1] / static_cast<float>(strands);
        ASSERT_NEAR(sc[3 * at + 1], std::sqrt(dx * dx + dy * dy + dz * dz), 6e-4) << at;
      }
      ASSERT_NEAR(mx, (p.x + q.x) / 2, 2e-3) << at;
      ASSERT_NEAR(my, (p.y + q.y) / 2, 2e-3) << at;
    }
    EXPECT_EQ(3 * at, t.size());
    cylinders += at;
  }
  EXPECT_EQ(atoms, mol.atoms.size());
  EXPECT_GE(cylinders, mol.bonds.size());

  Scene back = read_x3d_xml(write_x3d_xml(s));
  std::map<std::string, const Node*> read_shapes;
  for (const Node& n : back.nodes)
    if (n.type == "InstancedShape") read_shapes[n.def] = &n;
  for (const Node& n : s.nodes) {
    if (n.type != "InstancedShape") continue;
    ASSERT_TRUE(read_shapes.count(n.def)) << n.def;
    for (const char* field : {"translations", "rotations", "scales"}) {
      const Field* mine = n.find(field);
      if (!mine) continue;
      const Field* read = read_shapes[n.def]->find(field);
      ASSERT_TRUE(read) << n.def << "." << field;
      EXPECT_TRUE(read->value.as<float>() == mine->value.as<float>()) << n.def << "." << field;
    }
  }
}

TEST(MoleculeScene, InstancedBondsAreOneCylinderPerStrandByClassPair) {
  for (const char* name : {"cml/caffeine.cml", "pdb/1CRN.pdb", "cml/ferrocene.cml"}) {
    std::string path = data_path(name);
    SCOPED_TRACE(path);
    bool cml = std::string(name).find(".cml") != std::string::npos;
    chem::Molecule mol = cml ? load(path) : chem::load_molecule(read_input(path), "1crn.pdb");
    MoleculeSceneOptions o;
    o.profile = Profile::kInstanced;
    Scene s = read_x3d_xml(write_x3d_xml(molecule_scene(mol, o)));
    if (cml) {
      auto [single, dbl, triple] = cml_bond_orders(path);
      size_t cylinders = 0;
      for (const Node& n : s.nodes)
        if (n.type == "InstancedShape" && n.def.find("Bonds") != std::string::npos)
          cylinders += n.find("translations")->value.count();
      EXPECT_EQ(cylinders, single + 2 * dbl + 3 * triple);
    }
    auto colour_of = [](int c) {
      chem::Rgb k = chem::element_class_info(static_cast<chem::ElementClass>(c)).colour;
      return std::vector<float>{k.r, k.g, k.b};
    };
    std::map<std::string, std::pair<int, int>> pair_of_def;
    for (int a = 0; a < chem::kElementClassCount; ++a)
      for (int b = a; b < chem::kElementClassCount; ++b)
        pair_of_def[std::string(chem::element_class_info(static_cast<chem::ElementClass>(a)).name) +
                    chem::element_class_info(static_cast<chem::ElementClass>(b)).name + "Bonds"] = {
            a, b};
    size_t shapes = 0, checked = 0;
    double worst = 0;
    for (const Node& n : s.nodes) {
      if (n.type != "InstancedShape" || n.def.find("Bonds") == std::string::npos) continue;
      ++shapes;
      ASSERT_TRUE(pair_of_def.count(n.def)) << n.def;
      auto [ca, cb] = pair_of_def[n.def];
      // Appearance -> ComposedShader fields.
      const Node& app = s.node(n.find("appearance")->value.nodes()[0]);
      const Node& shader = s.node(app.find("shaders")->value.nodes()[0]);
      std::map<std::string, std::vector<float>> fields;
      for (const FieldDecl& d : shader.decls)
        if (d.type == FieldType::SFColor) fields[d.name] = d.value.as<float>();
      EXPECT_EQ(fields["baseColorA"], colour_of(ca)) << n.def;
      EXPECT_EQ(fields["baseColorB"], colour_of(cb)) << n.def;
      const auto& t = n.find("translations")->value.as<float>();
      const auto& r = n.find("rotations")->value.as<float>();
      const auto& sc = n.find("scales")->value.as<float>();
      size_t count = t.size() / 3;
      ASSERT_EQ(r.size(), 4 * count);
      ASSERT_EQ(sc.size(), 3 * count);
      for (size_t i = 0; i < count; ++i) {
        if (sc[3 * i] != 1.0f) continue;  // a strand of a double or triple bond: offset
        // Rodrigues: the image of (0, h, 0) under the rotation (axis, angle).
        double x = r[4 * i], y = r[4 * i + 1], z = r[4 * i + 2], angle = r[4 * i + 3];
        double norm = std::sqrt(x * x + y * y + z * z);
        x /= norm, y /= norm, z /= norm;
        double c = std::cos(angle), si = std::sin(angle), h = 0.5 * sc[3 * i + 1];
        double ex = h * ((1 - c) * x * y - si * z), ey = h * (c + (1 - c) * y * y),
               ez = h * ((1 - c) * z * y + si * x);
        for (int side = 0; side < 2; ++side) {
          double sign = side == 0 ? -1 : 1;
          double px = t[3 * i] + sign * ex, py = t[3 * i + 1] + sign * ey,
                 pz = t[3 * i + 2] + sign * ez;
          double best = 1e9;
          for (const chem::Atom& a : mol.atoms) {
            if (static_cast<int>(chem::element_class(a.element)) != (side == 0 ? ca : cb)) continue;
            best = std::min(best, std::sqrt((a.x - px) * (a.x - px) + (a.y - py) * (a.y - py) +
                                            (a.z - pz) * (a.z - pz)));
          }
          worst = std::max(worst, best);
          ++checked;
        }
      }
    }
    EXPECT_GE(shapes, 2u);
    EXPECT_GT(checked, 20u);
    EXPECT_LT(worst, 0.003) << "the farthest cylinder end from its atom";
  }
}

TEST(MoleculeScene, AutoProfileSwitchesAboveTheThreshold) {
  chem::Molecule mol = chem::load_molecule(read_input(data_path("pdb/1CRN.pdb")), "1crn.pdb");
  MoleculeSceneOptions o;
  o.instanced_threshold = 100;
  Scene s = molecule_scene(mol, o);
  EXPECT_TRUE(instances_by_type(s).empty());
  o.instanced_threshold = mol.atoms.size();
  EXPECT_FALSE(instances_by_type(molecule_scene(mol, o)).empty());
}

// The shader is the SLC's conversion of the library's Cg pair; glslang accepts each stage
// and links vertex with fragment, for the classic and the instanced vertex stage.
TEST(MoleculeScene, ShaderIsTheLibrarysThroughTheSlcAndGlslangAcceptsIt) {
  const AtomShaderSources& src = atom_shader_sources();
  EXPECT_NE(src.vertex.find("converted by SLC from cg"), std::string::npos);
  std::string frag_file = testing::temp_path("atom.frag");
  write_output(frag_file, src.fragment);
  std::string out;
  for (const std::string* vert : {&src.vertex, &src.instanced_vertex}) {
    std::string vert_file = testing::temp_path("atom.vert");
    write_output(vert_file, *vert);
    EXPECT_EQ(run("glslangValidator -l " + vert_file + " " + frag_file, &out), 0) << out;
  }
  EXPECT_NE(src.instanced_vertex.find("in mat4 x3d_InstanceMatrix;"), std::string::npos);
  {  // the instanced bond pair
    std::string vert_file = testing::temp_path("bond.vert");
    std::string bond_frag_file = testing::temp_path("bond.frag");
    write_output(vert_file, src.bond_vertex);
    write_output(bond_frag_file, src.bond_fragment);
    EXPECT_EQ(run("glslangValidator -l " + vert_file + " " + bond_frag_file, &out), 0) << out;
    EXPECT_NE(src.bond_vertex.find("in mat4 x3d_InstanceMatrix;"), std::string::npos);
  }

  for (Profile profile : {Profile::kClassic, Profile::kInstanced}) {
    MoleculeSceneOptions o;
    o.profile = profile;
    Scene s = molecule_scene(load(data_path("cml/caffeine.cml")), o);
    int parts = 0, shaders = 0;
    for (const Node& n : s.nodes) {
      bool bond = n.def.find("Bonds") != std::string::npos || n.def.rfind("Bond", 0) == 0;
      if (n.type == "ComposedShader") {
        ++shaders;
        std::vector<std::string> names;
        for (const FieldDecl& d : n.decls) names.push_back(d.name);
        const std::vector<std::string> atom = {"baseColor", "Ka",           "Kd",           "Ks",
                                               "phongN",    "transparency", "lightPosition"};
        const std::vector<std::string> two = {"baseColorA",   "baseColorB",   "Ka",
                                              "Kd",           "Ks",           "phongN",
                                              "transparency", "lightPosition"};
        EXPECT_TRUE(names == atom || (profile == Profile::kInstanced && names == two));
      }
      if (n.type != "ShaderPart") continue;
      ++parts;
      bool vertex = n.find("type")->value.as<std::string>()[0] == "VERTEX";
      const std::string& url = n.find("sourceCode")->value.as<std::string>()[0];
      const std::string prefix = vertex ? "data:x-shader/x-vertex," : "data:x-shader/x-fragment,";
      ASSERT_EQ(url.substr(0, prefix.size()), prefix);  // X_ITE reads inline shaders only so
      std::string code = url.substr(prefix.size());
      const std::string& want = profile == Profile::kClassic ? (vertex ? src.vertex : src.fragment)
                                : bond   ? (vertex ? src.bond_vertex : src.bond_fragment)
                                : vertex ? src.instanced_vertex
                                         : src.fragment;
      EXPECT_EQ(code, want) << n.def;
      std::string file = testing::temp_path(vertex ? "part.vert" : "part.frag");
      write_output(file, code);
      EXPECT_EQ(run("glslangValidator " + file, &out), 0) << out;
    }
    if (profile == Profile::kClassic) {
      // Carbon, Hydrogen, Nitrogen, Oxygen and Bond prototypes, each with its own parts.
      EXPECT_EQ(parts, 10);
    } else {
      // Four parts (atom and bond, vertex and fragment) shared by DEF/USE; the shaders of
      // four atom classes and of the bond pairs C-C, C-N, C-O, C-H (caffeine has no N-N,
      // N-O, N-H... bonds: the methyls' H are on C).
      EXPECT_EQ(parts, 4);
      EXPECT_EQ(shaders, 4 + 4);
    }
  }
}

TEST(MoleculeScene, LevelsOfQualityScaleWithTheMolecule) {
  auto range_of = [](const Scene& s) {
    for (const Node& n : s.nodes)
      if (n.type == "LOD") return n.find("range")->value.as<float>();
    return std::vector<float>{};
  };
  MoleculeSceneOptions o;
  o.loq = true;
  o.profile = Profile::kClassic;
  auto small = range_of(molecule_scene(load(data_path("cml/ethane.cml")), o));
  auto big = range_of(
      molecule_scene(chem::load_molecule(read_input(data_path("pdb/1CRN.pdb")), "1crn.pdb"), o));
  ASSERT_EQ(small.size(), 2u);
  ASSERT_EQ(big.size(), 2u);
  EXPECT_LT(small[0], small[1]);
  EXPECT_GT(big[0], 3 * small[0]);
}

// Above the threshold auto picks instanced, unless labels or levels of quality are asked for:
// those only the classic profile draws, and asking the instanced profile for them is an error.
TEST(MoleculeScene, LabelsAndLoqKeepTheClassicProfile) {
  chem::Molecule mol = chem::load_molecule(read_input(data_path("pdb/1CRN.pdb")), "1crn.pdb");
  auto count = [](const Scene& s, std::string_view type) {
    return std::count_if(s.nodes.begin(), s.nodes.end(),
                         [&](const Node& n) { return n.type == type; });
  };
  MoleculeSceneOptions o;
  o.instanced_threshold = 100;  // 1CRN's 327 atoms are above it
  EXPECT_GT(count(molecule_scene(mol, o), "InstancedShape"), 0);
  o.labels = true;
  Scene labelled = molecule_scene(mol, o);
  EXPECT_EQ(count(labelled, "InstancedShape"), 0);
  EXPECT_EQ(count(labelled, "Text"), 4);  // one per atom prototype: C, N, O, S
  o.labels = false;
  o.loq = true;
  EXPECT_EQ(count(molecule_scene(mol, o), "InstancedShape"), 0);
  o.profile = Profile::kInstanced;
  EXPECT_THROW(molecule_scene(mol, o), Error);
  o.loq = false;
  o.labels = true;
  EXPECT_THROW(molecule_scene(mol, o), Error);
}

TEST(MoleculeScene, BsContactVrml97KeepsTheShader) {
  Scene s = molecule_scene(load(data_path("cml/caffeine.cml")), classic());
  std::string wrl = write_vrml97(s, Vrml97Options{true});
  EXPECT_NE(wrl.find("ShaderAppearance {"), std::string::npos);
  EXPECT_NE(wrl.find("fragmentShader FragmentShader {"), std::string::npos);
  EXPECT_NE(wrl.find("exposedField SFColor baseColor IS baseColor"), std::string::npos);
  Scene back = read_vrml(wrl);
  EXPECT_TRUE(back.warnings.empty());
  Scene plain = read_vrml(write_vrml97(s));
  CompareOptions o;
  o.compare_head = false;
  EXPECT_FALSE(compare_scenes(s, plain, o));
  // What VRML97 lacks is said (the CLI warns with it): the shaders not in BS Contact's form,
  // the atom prototypes' metadata in both.
  EXPECT_EQ(vrml97_missing_nodes(s),
            (std::vector<std::string>{"ComposedShader (5 nodes)", "MetadataString (4 nodes)",
                                      "ShaderPart (10 nodes)"}));
  EXPECT_EQ(vrml97_missing_nodes(s, Vrml97Options{true}),
            std::vector<std::string>{"MetadataString (4 nodes)"});
  EXPECT_TRUE(
      vrml97_missing_nodes(read_vrml("#VRML V2.0 utf8\nShape { geometry Box { } }\n")).empty());
}

TEST(Cli, ConvertAndX3d2vrmlWithExitCodes) {
  std::string cli = SHADERX3D_CLI;
  std::string x3d = testing::temp_path("cli_1crn.x3d");
  std::string wrl = testing::temp_path("cli_1crn.wrl");
  std::string out;
  EXPECT_EQ(
      run(cli + " convert " + data_path("pdb/1CRN.pdb") + " -o " + x3d + " --style sticks --loq",
          &out),
      0)
      << out;
  EXPECT_EQ(testing::validate_x3d(read_input(x3d), "cli_copy.x3d"), "");
  EXPECT_EQ(run(cli + " x3d2vrml " + x3d + " -o " + wrl + " --bs-contact", &out), 0) << out;
  EXPECT_EQ(read_input(wrl).rfind("#VRML V2.0 utf8", 0), 0u);
  EXPECT_NE(out.find("warning: VRML97 has no MetadataString ("), std::string::npos) << out;
  EXPECT_EQ(out.find("ComposedShader"), std::string::npos) << out;  // BS Contact's form
  // The compressed names write gzip of the same text, and read back as their plain forms.
  std::string x3dz = testing::temp_path("cli_1crn.x3dz");
  std::string wrz = testing::temp_path("cli_1crn.wrz");
  EXPECT_EQ(run(cli + " convert " + x3d + " -o " + x3dz, &out), 0) << out;
  EXPECT_EQ(run(cli + " x3d2vrml " + x3dz + " -o " + wrz + " --bs-contact", &out), 0) << out;
  for (const std::string& packed : {x3dz, wrz}) {
    std::string raw;
    ASSERT_EQ(run("gzip -dc " + packed, &raw), 0) << raw;
    EXPECT_EQ(raw, read_input(packed == x3dz ? x3d : wrl)) << packed;
  }
  EXPECT_EQ(run(cli + " cml2x3d " + data_path("cml/caffeine.cml") + " --labels -o " +
                    testing::temp_path("cli_caf.x3dv"),
                &out),
            0)
      << out;
  EXPECT_EQ(run(cli + " convert " + data_path("cml/caffeine.cml") + " -o x.obj", &out), 2) << out;
  EXPECT_EQ(
      run(cli + " convert " + data_path("cml/caffeine.cml") + " --style bogus -o x.x3d", &out), 2);
  EXPECT_EQ(run(cli + " x3d2vrml " + x3d + " -o " + testing::temp_path("cli_x.x3d"), &out), 2);
  EXPECT_NE(out.find("writes .wrl or .x3dv, not .x3d"), std::string::npos) << out;
  EXPECT_EQ(run(cli + " x3d2vrml " + x3d + " --x3dv --bs-contact", &out), 2);
  EXPECT_NE(out.find("--bs-contact is a VRML97 form"), std::string::npos) << out;
  // Labels and LOQ are per-atom nodes: not silently dropped by the instanced profile.
  EXPECT_EQ(run(cli + " convert " + data_path("cml/caffeine.cml") +
                    " --profile instanced --loq -o " + testing::temp_path("cli_i.x3d"),
                &out),
            2);
  EXPECT_NE(out.find("--loq needs the classic profile"), std::string::npos) << out;
  std::string bad = testing::temp_path("bad.x3d");
  write_output(bad, "<X3D><Scene>\n<Box size='1 2'/></Scene></X3D>");
  EXPECT_EQ(run(cli + " x3d2vrml " + bad, &out), 1);
  EXPECT_NE(out.find("bad.x3d:2:"), std::string::npos) << out;
}

}  // namespace
}  // namespace sx3d::x3d

namespace sx3d::x3d {
namespace {

TEST(MoleculeScene, ExportedRadiiAreThePagesInEveryStyle) {
  // The page draws with render::style_params (chem/style.h); the classic export's per-atom
  // radius fields must be those numbers, rounded to the export's 3 decimals.
  chem::Molecule mol = load(data_path("cml/caffeine.cml"));
  for (chem::Style style :
       {chem::Style::kBallAndStick, chem::Style::kSpacefill, chem::Style::kSticks}) {
    SCOPED_TRACE(style_name(style));
    MoleculeSceneOptions o = classic();
    o.style = style;
    Scene s = molecule_scene(mol, o);
    render::StyleParams page = render::style_params(style);
    size_t atom = 0;
    for (const Node& n : s.nodes) {
      if (n.kind != NodeKind::kProtoInstance || n.type == "Bond") continue;
      ASSERT_LT(atom, mol.atoms.size());
      const Field* r = n.find("radius");
      ASSERT_NE(r, nullptr);
      float drawn =
          render::atom_radius(page, chem::element_info(mol.atoms[atom].element).vdw_radius);
      EXPECT_NEAR(r->value.as<float>()[0], drawn, 0.0005f + 1e-6f) << "atom " << atom;
      ++atom;
    }
    EXPECT_EQ(atom, mol.atoms.size());
  }
}

}  // namespace
}  // namespace sx3d::x3d
