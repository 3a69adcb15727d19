// Representations (render/representation.h): which atoms a cartoon or a surface stands for,
// checked against the selection language's own answer, and the default style of a file.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "base/io.h"
#include "chem/molecule.h"
#include "chem/secondary.h"
#include "chem/selection.h"
#include "render/color_schemes.h"
#include "render/representation.h"
#include "x3d/x3d_test_util.h"
#include "x3d/x3d_xml.h"

namespace sx3d::render {
namespace {

chem::Molecule load(const std::string& name) {
  std::string bytes = read_input(std::string(SHADERX3D_DATA_DIR) + "/pdb/" + name);
  return chem::load_molecule(bytes, name);
}

TEST(Representation, TheCartoonStandsForItsResiduesAndNotForLigandsOrWater) {
  chem::Molecule mol = load("4HHB.pdb");
  Representation r =
      build_representation(mol, chem::MeshKind::kCartoon, chem::secondary_structure(mol));
  ASSERT_FALSE(r.mesh.vertices.empty());
  // Every amino acid of 4HHB has a CA and a neighbour: the cartoon draws them all.
  EXPECT_EQ(r.mesh_atoms, chem::select_atoms(mol, "protein"));
  MoleculeGeometry g = build_geometry(mol);
  mark_mesh_atoms(g.atoms, r);
  for (uint32_t i : chem::select_atoms(mol, "resname HEM or water")) {
    EXPECT_FALSE(g.atoms[i].in_mesh());
    EXPECT_FALSE(g.atoms[i].no_impostor());
  }
  for (uint32_t i : r.mesh_atoms) EXPECT_TRUE(g.atoms[i].no_impostor());
  // Back to atoms: no flag stays.
  mark_mesh_atoms(g.atoms, Representation());
  for (const AtomRecord& a : g.atoms) EXPECT_FALSE(a.in_mesh());
}

TEST(Representation, TheSurfaceWrapsEachChainsPolymer) {
  chem::Molecule mol = load("1CRN.pdb");
  Representation r = build_representation(mol, chem::MeshKind::kSurface, {});
  ASSERT_FALSE(r.mesh.vertices.empty());
  EXPECT_EQ(r.mesh_atoms, chem::select_atoms(mol, "protein or nucleic"));
  for (uint32_t i : r.mesh.indices) ASSERT_LT(i, r.mesh.vertices.size());
  for (const MeshVertex& v : r.mesh.vertices)
    EXPECT_TRUE(std::binary_search(r.mesh_atoms.begin(), r.mesh_atoms.end(), v.atom));
  // 1D66: two DNA strands and two protein chains, each its own closed piece, joined in one mesh.
  chem::Molecule dna = load("1D66.pdb");
  Representation s = build_representation(dna, chem::MeshKind::kSurface, {});
  EXPECT_EQ(s.mesh_atoms, chem::select_atoms(dna, "(protein or nucleic) and model 1"));
  for (uint32_t i : s.mesh.indices) ASSERT_LT(i, s.mesh.vertices.size());
}

// The export writes what is shown: the mesh's triangles, normals and colours, and as atoms
// only those the mesh does not stand for; valid X3D 4.0.
TEST(Representation, TheExportCarriesTheMeshAndTheAtomsBesideIt) {
  chem::Molecule mol = load("4HHB.pdb");
  Representation r =
      build_representation(mol, chem::MeshKind::kCartoon, chem::secondary_structure(mol));
  chem::Molecule rest = atoms_beside_mesh(mol, r);
  EXPECT_EQ(rest.atoms.size(), mol.atoms.size() - r.mesh_atoms.size());
  EXPECT_EQ(chem::select_atoms(rest, "resname HEM").size(), 172u);
  EXPECT_TRUE(chem::select_atoms(rest, "protein").empty());
  x3d::MoleculeSceneOptions options;
  options.style = chem::Style::kCartoon;
  x3d::Scene scene = representation_scene(mol, options, {}, ShadingTable::defaults(), 1.0f, &r);
  std::string text = x3d::write_x3d_xml(scene);
  EXPECT_EQ(x3d::testing::validate_x3d(text, "cartoon.x3d"), "");
  x3d::Scene back = x3d::read_x3d_xml(text, {});
  size_t sets = 0;
  for (size_t i = 0; i < back.nodes.size(); ++i) {
    const x3d::Node& n = back.node(x3d::NodeId(i));
    if (n.type != "IndexedFaceSet") continue;
    ++sets;
    const x3d::Field* index = n.find("coordIndex");
    ASSERT_NE(index, nullptr);
    EXPECT_EQ(index->value.size(), r.mesh.indices.size() / 3 * 4);  // each triangle ends in -1
  }
  EXPECT_EQ(sets, 1u);
  // By chain by default: the mesh's colours are not all one.
  x3d::MeshShape m =
      export_mesh(mol, r, scheme_colors(mol, ColorScheme::kChain), ShadingTable::defaults());
  ASSERT_EQ(m.colors.size(), r.mesh.vertices.size() * 3);
  EXPECT_NE(m.colors.front(), m.colors[m.colors.size() - 3]);
}

TEST(Representation, ProteinsOpenAsACartoonAndSmallMoleculesAsAtoms) {
  EXPECT_EQ(default_style(load("4HHB.pdb")), chem::Style::kCartoon);
  EXPECT_EQ(default_style(load("1D66.pdb")), chem::Style::kCartoon);
  EXPECT_EQ(default_style(load("1CRN.pdb")), chem::Style::kBallAndStick);  // 327 atoms
  EXPECT_EQ(default_style(chem::Molecule()), chem::Style::kBallAndStick);
}

}  // namespace
}  // namespace sx3d::render
