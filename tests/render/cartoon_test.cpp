// The cartoon mesh (render/cartoon.h) on the real files: a valid, closed-looking, outward
// mesh whose every vertex names its residue's CA or P, the widths the secondary structure
// asks for, breaks at gaps, CA-only models, alternate locations, nucleic-acid bases, and the
// bounds on hostile and huge input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "base/io.h"
#include "chem/chem_test_util.h"
#include "chem/edit.h"
#include "chem/molecule.h"
#include "chem/secondary.h"
#include "render/cartoon.h"

namespace sx3d::render {
namespace {

using chem::Molecule;
using glm::vec3;

Molecule load(const std::string& sub) {
  return chem::test::load_file(chem::test::data_dir(sub));
}

TriangleMesh cartoon(const Molecule& mol) {
  std::vector<chem::Secondary> ss = chem::secondary_structure(mol);
  return build_cartoon(mol, ss, cartoon_detail(mol));
}

vec3 position(const MeshVertex& v) {
  return vec3(v.x, v.y, v.z);
}
vec3 normal(const MeshVertex& v) {
  return unpack_normal(v.normal);
}
bool is_guide(const chem::Atom& a) {
  return !std::strcmp(a.name, "CA") || !std::strcmp(a.name, "P") || !std::strcmp(a.name, "C4'") ||
         !std::strcmp(a.name, "C3'");
}

// What every cartoon must be: indices in range, whole triangles, each triangle one
// residue's, each vertex a guide atom of the first model, finite positions, unit normals,
// and counter-clockwise winding seen from the side the normals point to.
void expect_valid(const Molecule& mol, const TriangleMesh& mesh) {
  ASSERT_EQ(mesh.indices.size() % 3, 0u);
  const size_t n = mesh.vertices.size();
  for (uint32_t i : mesh.indices) ASSERT_LT(i, n);
  const chem::Model& first = mol.models.empty() ? chem::Model{} : mol.models[0];
  for (const MeshVertex& v : mesh.vertices) {
    ASSERT_TRUE(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z));
    ASSERT_LT(v.atom, mol.atoms.size());
    const chem::Atom& a = mol.atoms[v.atom];
    ASSERT_TRUE(is_guide(a)) << a.name;
    uint32_t chain = mol.residues[a.residue].chain;
    ASSERT_TRUE(chain >= first.chain_begin && chain < first.chain_end);
    ASSERT_NEAR(glm::length(normal(v)), 1.0f, 1e-4f);
  }
  size_t flipped = 0, counted = 0;
  for (size_t t = 0; t < mesh.indices.size(); t += 3) {
    const MeshVertex& a = mesh.vertices[mesh.indices[t]];
    const MeshVertex& b = mesh.vertices[mesh.indices[t + 1]];
    const MeshVertex& c = mesh.vertices[mesh.indices[t + 2]];
    ASSERT_EQ(a.atom, b.atom);
    ASSERT_EQ(a.atom, c.atom);
    vec3 g = glm::cross(position(b) - position(a), position(c) - position(a));
    if (glm::length(g) < 1e-4f) continue;  // the arrowhead's back is degenerate where flat
    ++counted;
    if (glm::dot(g, normal(a) + normal(b) + normal(c)) <= 0) ++flipped;
  }
  EXPECT_EQ(flipped, 0u) << "of " << counted << " triangles";
}

// Normals point away from the spline: every ring (a residue's vertices of one u) is centred
// on the spline, so a normal must not point toward its ring's centre. Proteins only: a base
// slab shares its residue's u values.
void expect_outward(const TriangleMesh& mesh) {
  struct Sum {
    vec3 p{0};
    int n = 0;
  };
  std::map<std::pair<uint32_t, uint16_t>, Sum> rings;
  for (const MeshVertex& v : mesh.vertices) {
    if (v.v == 65535) continue;  // the seam repeats v = 0
    Sum& s = rings[{v.atom, v.u}];
    s.p += position(v);
    ++s.n;
  }
  size_t inward = 0;
  for (const MeshVertex& v : mesh.vertices) {
    const Sum& s = rings[{v.atom, v.u}];
    vec3 out = position(v) - s.p / float(s.n);
    float len = glm::length(out);
    if (len < 1e-3f) continue;  // a cap's centre
    // Caps and the arrowhead's back face along the chain: perpendicular, not inward.
    if (glm::dot(normal(v), out) < -0.02f * len) ++inward;
  }
  EXPECT_EQ(inward, 0u) << "of " << mesh.vertices.size();
}

// The widest extent of residue r's ring at its guide atom (u = 0.5).
float width_at(const Molecule& mol, const TriangleMesh& mesh, uint32_t residue, uint16_t u) {
  std::vector<vec3> ps;
  for (const MeshVertex& v : mesh.vertices)
    if (mol.atoms[v.atom].residue == residue && v.u == u) ps.push_back(position(v));
  float w = 0;
  for (const vec3& a : ps)
    for (const vec3& b : ps) w = std::max(w, glm::length(a - b));
  return w;
}
const uint16_t kMiddle = pack_unorm16(0.5f);

uint32_t residue_index(const Molecule& mol, const char* chain, int seqnum) {
  for (uint32_t r = 0; r < mol.residues.size(); ++r)
    if (mol.residues[r].seqnum == seqnum &&
        !std::strcmp(mol.chains[mol.residues[r].chain].name, chain))
      return r;
  return UINT32_MAX;
}

// The atoms of residues with vertices.
std::set<uint32_t> named_atoms(const TriangleMesh& mesh) {
  std::set<uint32_t> s;
  for (const MeshVertex& v : mesh.vertices) s.insert(v.atom);
  return s;
}

uint32_t atom_named(const Molecule& mol, uint32_t residue, const char* name) {
  const chem::Residue& r = mol.residues[residue];
  for (uint32_t i = r.atom_begin; i < r.atom_end; ++i)
    if (!std::strcmp(mol.atoms[i].name, name)) return i;
  return UINT32_MAX;
}

// A molecule made in memory: `chains` chains of `per_chain` alanines whose CAs are `step`
// apart along x, at `origin`.
Molecule ca_chains(size_t chains, size_t per_chain, float step, float origin = 0) {
  Molecule mol;
  mol.models.push_back({1, 0, uint32_t(chains)});
  for (size_t c = 0; c < chains; ++c) {
    chem::Chain ch;
    chem::set_name(ch.name, std::string(1, char('A' + c % 26)));
    ch.residue_begin = uint32_t(mol.residues.size());
    for (size_t r = 0; r < per_chain; ++r) {
      chem::Residue res;
      chem::set_name(res.name, "ALA");
      res.seqnum = int32_t(r + 1);
      res.kind = uint8_t(chem::ResidueKind::AminoAcid);
      res.chain = uint32_t(c);
      res.atom_begin = uint32_t(mol.atoms.size());
      chem::Atom a;
      chem::set_name(a.name, "CA");
      a.element = 6;
      a.x = origin + float(r) * step;
      a.y = float(c) * 10.0f;
      a.z = float(r % 2);
      a.residue = uint32_t(mol.residues.size());
      mol.atoms.push_back(a);
      res.atom_end = uint32_t(mol.atoms.size());
      mol.residues.push_back(res);
    }
    ch.residue_end = uint32_t(mol.residues.size());
    mol.chains.push_back(ch);
  }
  return mol;
}

TEST(Cartoon, EveryFileGivesAValidOutwardMesh) {
  for (const char* f :
       {"pdb/1CRN.pdb", "pdb/4HHB.pdb", "pdb/1ORC.pdb", "pdb/1LVZ.pdb", "pdb/1AQ5.pdb.gz",
        "pdb/1D66.pdb", "pdb/304D.pdb", "mmcif/1CRN.cif", "mmcif/1RNA.cif", "mmcif/4YVS.cif"}) {
    SCOPED_TRACE(f);
    Molecule mol = load(f);
    TriangleMesh mesh = cartoon(mol);
    EXPECT_GT(mesh.vertices.size(), 100u);
    expect_valid(mol, mesh);
    bool nucleic = false;
    for (const chem::Residue& r : mol.residues)
      nucleic |= r.kind == uint8_t(chem::ResidueKind::Nucleotide);
    if (!nucleic) expect_outward(mesh);
  }
}

// Every amino acid with a CA and every nucleotide with a P has vertices naming that atom.
TEST(Cartoon, EveryResidueWithAGuideAtomIsDrawn) {
  for (const char* f : {"pdb/1CRN.pdb", "pdb/4HHB.pdb", "pdb/1D66.pdb", "pdb/304D.pdb"}) {
    SCOPED_TRACE(f);
    Molecule mol = load(f);
    TriangleMesh mesh = cartoon(mol);
    std::set<uint32_t> named = named_atoms(mesh);
    size_t polymer = 0;
    for (uint32_t r = 0; r < mol.residues.size(); ++r) {
      auto kind = chem::ResidueKind(mol.residues[r].kind);
      uint32_t guide = kind == chem::ResidueKind::AminoAcid    ? atom_named(mol, r, "CA")
                       : kind == chem::ResidueKind::Nucleotide ? atom_named(mol, r, "P")
                                                               : UINT32_MAX;
      if (kind == chem::ResidueKind::Nucleotide && guide == UINT32_MAX)
        guide = atom_named(mol, r, "C4'");
      if (guide == UINT32_MAX) continue;
      ++polymer;
      EXPECT_TRUE(named.count(guide)) << mol.residues[r].name << " " << mol.residues[r].seqnum;
    }
    EXPECT_EQ(named.size(), polymer);
    EXPECT_TRUE(mesh.skipped.empty()) << mesh.skipped[0];
  }
}

// 1CRN: helix 7-19 is a 2.4 A ribbon, coil a 0.6 A tube, strand 1-4 a 2 A band whose last
// residue carries a 3.2 A arrowhead.
TEST(Cartoon, WidthsFollowTheSecondaryStructure) {
  Molecule mol = load("pdb/1CRN.pdb");
  std::vector<chem::Secondary> ss = chem::secondary_structure(mol);
  ASSERT_TRUE(chem::is_helix(ss[9]));
  TriangleMesh mesh = build_cartoon(mol, ss, cartoon_detail(mol));
  float helix = width_at(mol, mesh, 9, kMiddle);  // residue 10
  EXPECT_NEAR(helix, 2 * kHelixHalfWidth, 0.1f);
  uint32_t coil = UINT32_MAX;
  for (uint32_t r = 1; r + 1 < ss.size(); ++r)
    if (ss[r - 1] == chem::Secondary::Coil && ss[r] == chem::Secondary::Coil &&
        ss[r + 1] == chem::Secondary::Coil) {
      coil = r;
      break;
    }
  ASSERT_NE(coil, UINT32_MAX);
  float tube = width_at(mol, mesh, coil, kMiddle);
  EXPECT_NEAR(tube, 2 * kCoilRadius, 0.05f);
  EXPECT_GT(helix, 3 * tube);
  // The strand's middle and its arrowhead (the last strand residue's widest ring).
  uint32_t first = UINT32_MAX, last = UINT32_MAX;
  for (uint32_t r = 0; r < ss.size(); ++r)
    if (chem::is_strand(ss[r])) {
      if (first == UINT32_MAX) first = r;
      last = r;
      if (r + 1 < ss.size() && !chem::is_strand(ss[r + 1])) break;
    }
  ASSERT_GE(last, first + 2);
  EXPECT_NEAR(width_at(mol, mesh, first + 1, kMiddle), 2 * kStrandHalfWidth, 0.1f);
  EXPECT_NEAR(width_at(mol, mesh, last, 0), 2 * kArrowHalfWidth, 0.1f);
  EXPECT_LT(width_at(mol, mesh, last, pack_unorm16(1.0f)), 2 * kCoilRadius + 0.05f);
  // A strand of one residue (an isolated bridge) is coil, not a lone arrowhead.
  ss[coil] = chem::Secondary::Bridge;
  TriangleMesh bridge = build_cartoon(mol, ss, cartoon_detail(mol));
  EXPECT_NEAR(width_at(mol, bridge, coil, kMiddle), 2 * kCoilRadius, 0.05f);
  EXPECT_EQ(bridge.vertices.size(), mesh.vertices.size());
}

// A residue of unknown type with a CA in a protein chain (a modified residue) is coil, even
// inside a helix; a calcium named CA in a ligand is not drawn.
TEST(Cartoon, UnknownResiduesWithACAAreCoil) {
  Molecule mol = load("pdb/1CRN.pdb");
  std::vector<chem::Secondary> ss = chem::secondary_structure(mol);
  ASSERT_TRUE(chem::is_helix(ss[9]));
  mol.residues[9].kind = uint8_t(chem::ResidueKind::Other);
  TriangleMesh mesh = build_cartoon(mol, ss, cartoon_detail(mol));
  expect_valid(mol, mesh);
  EXPECT_EQ(named_atoms(mesh).size(), 46u);
  EXPECT_NEAR(width_at(mol, mesh, 9, kMiddle), 2 * kCoilRadius, 0.05f);
  EXPECT_TRUE(mesh.skipped.empty());

  Molecule ion = ca_chains(1, 5, 3.8f);
  for (uint32_t r = 2; r < 5; ++r) {
    ion.residues[r].kind = uint8_t(chem::ResidueKind::Other);
    ion.atoms[r].element = 20;  // Ca
  }
  TriangleMesh two = build_cartoon(ion, {}, CartoonOptions{});
  EXPECT_EQ(named_atoms(two), (std::set<uint32_t>{0, 1}));
  EXPECT_TRUE(two.skipped.empty());
}

// A gap (residues 20-22 deleted): the segments end at 19 and start at 23, with caps, and no
// edge is long enough to cross the 10 A gap.
TEST(Cartoon, AGapStartsANewSegment) {
  Molecule mol = load("pdb/1CRN.pdb");
  chem::delete_selected(mol, "resi 20-22");
  TriangleMesh mesh = cartoon(mol);
  expect_valid(mol, mesh);
  EXPECT_TRUE(mesh.skipped.empty());
  uint32_t before = residue_index(mol, "A", 19), after = residue_index(mol, "A", 23);
  for (size_t t = 0; t < mesh.indices.size(); t += 3)
    for (int e = 0; e < 3; ++e) {
      const MeshVertex& a = mesh.vertices[mesh.indices[t + e]];
      const MeshVertex& b = mesh.vertices[mesh.indices[t + (e + 1) % 3]];
      ASSERT_LT(glm::length(position(a) - position(b)), 4.0f);
    }
  for (const MeshVertex& v : mesh.vertices) {
    uint32_t r = mol.atoms[v.atom].residue;
    if (r == before) {
      EXPECT_LE(v.u, kMiddle);
    }
    if (r == after) {
      EXPECT_GE(v.u, kMiddle);
    }
  }
  EXPECT_EQ(named_atoms(mesh).size(), 43u);
}

// Residues whose CA is gone are listed as one run and break the chain.
TEST(Cartoon, MissingCAIsSkippedAndSaid) {
  Molecule mol = load("pdb/1CRN.pdb");
  chem::delete_selected(mol, "resi 20-22 and name CA");
  TriangleMesh mesh = cartoon(mol);
  expect_valid(mol, mesh);
  ASSERT_EQ(mesh.skipped.size(), 1u);
  EXPECT_EQ(mesh.skipped[0], "chain A 20-22: no CA");
  EXPECT_EQ(named_atoms(mesh).size(), 43u);
}

// A CA-only model: the frame comes from the curvature; helices are still ribbons.
TEST(Cartoon, CAOnlyModelDraws) {
  Molecule full = load("pdb/1CRN.pdb");
  std::vector<chem::Secondary> ss = chem::secondary_structure(full);
  Molecule mol = full;
  chem::delete_selected(mol, "not name CA");
  ASSERT_EQ(mol.residues.size(), full.residues.size());
  TriangleMesh mesh = build_cartoon(mol, ss, cartoon_detail(mol));
  expect_valid(mol, mesh);
  expect_outward(mesh);
  EXPECT_EQ(named_atoms(mesh).size(), 46u);
  EXPECT_NEAR(width_at(mol, mesh, 9, kMiddle), 2 * kHelixHalfWidth, 0.1f);
  // The ribbon's width lies along the helix axis, as with C=O: residue 10's widest chord is
  // near the axis (CA(i+4) - CA(i), a turn and a bit along it).
  std::vector<vec3> ring;
  for (const MeshVertex& v : mesh.vertices)
    if (mol.atoms[v.atom].residue == 9 && v.u == kMiddle) ring.push_back(position(v));
  vec3 wa{0}, wb{0};
  float w = 0;
  for (const vec3& a : ring)
    for (const vec3& b : ring)
      if (glm::length(a - b) > w) w = glm::length(a - b), wa = a, wb = b;
  auto ca = [&](int i) {
    const chem::Atom& a = mol.atoms[mol.residues[i].atom_begin];
    return vec3(a.x, a.y, a.z);
  };
  vec3 axis = glm::normalize(ca(13) - ca(9) + ca(12) - ca(8));
  EXPECT_GT(std::abs(glm::dot(glm::normalize(wa - wb), axis)), 0.7f);
}

// Two CA atoms in one residue (altlocs A and B, all kept): the first one is drawn, once.
TEST(Cartoon, AlternateLocationsDrawOnce) {
  std::string text = read_input(chem::test::data_dir("pdb/1CRN.pdb"));
  // ATOM     61  CA  ARG A  10 ... -> two lines, altlocs A and B, B elsewhere.
  size_t at = text.find(" CA  ARG A  10");
  ASSERT_NE(at, std::string::npos);
  size_t start = text.rfind('\n', at) + 1, end = text.find('\n', at) + 1;
  std::string a = text.substr(start, end - start), b = a;
  a[16] = 'A';
  b[16] = 'B';
  b.replace(30, 8, "  0.000 ");
  text.replace(start, end - start, a + b);
  chem::ReadOptions all;
  all.all_altlocs = true;
  Molecule mol = chem::load_molecule(text, "altloc.pdb", all);
  Molecule plain = load("pdb/1CRN.pdb");
  TriangleMesh mesh = cartoon(mol), ref = cartoon(plain);
  expect_valid(mol, mesh);
  EXPECT_EQ(mesh.vertices.size(), ref.vertices.size());
  uint32_t r = residue_index(mol, "A", 10);
  std::set<uint32_t> atoms;
  for (const MeshVertex& v : mesh.vertices)
    if (mol.atoms[v.atom].residue == r) atoms.insert(v.atom);
  ASSERT_EQ(atoms.size(), 1u);
  EXPECT_EQ(mol.atoms[*atoms.begin()].altloc, 'A');
}

// Microheterogeneity (two residues of one number): one is drawn.
TEST(Cartoon, TwoResiduesOfOneNumberDrawOnce) {
  std::string text = read_input(chem::test::data_dir("pdb/1CRN.pdb"));
  size_t start = text.find("ATOM     60  N   ARG A  10");
  ASSERT_NE(start, std::string::npos);
  size_t end = text.find("ATOM     71");
  ASSERT_NE(end, std::string::npos);
  std::string copy = text.substr(start, end - start);
  for (size_t p = 0; p < copy.size(); p = copy.find('\n', p) + 1) {
    copy[p + 16] = 'B';
    copy.replace(p + 17, 3, "LYS");
  }
  text.insert(end, copy);
  chem::ReadOptions all;
  all.all_altlocs = true;
  Molecule mol = chem::load_molecule(text, "micro.pdb", all);
  ASSERT_EQ(mol.residues.size(), 47u);
  TriangleMesh mesh = cartoon(mol);
  expect_valid(mol, mesh);
  EXPECT_EQ(named_atoms(mesh).size(), 46u);
}

// Nucleic acids: a tube through P and a slab from it to each base's N1 (purines) or N3
// (pyrimidines), whose end is at that atom and whose vertices name the residue's P.
TEST(Cartoon, NucleicAcidsHaveBaseSlabs) {
  for (const char* f : {"pdb/1D66.pdb", "pdb/304D.pdb", "mmcif/1RNA.cif"}) {
    SCOPED_TRACE(f);
    Molecule mol = load(f);
    TriangleMesh mesh = cartoon(mol);
    size_t bases = 0;
    for (uint32_t r = 0; r < mol.residues.size(); ++r) {
      if (mol.residues[r].kind != uint8_t(chem::ResidueKind::Nucleotide)) continue;
      bool purine = atom_named(mol, r, "N9") != UINT32_MAX;
      uint32_t end = atom_named(mol, r, purine ? "N1" : "N3");
      if (end == UINT32_MAX) continue;
      const chem::Atom& e = mol.atoms[end];
      float nearest = 1e9f;
      for (const MeshVertex& v : mesh.vertices)
        if (mol.atoms[v.atom].residue == r)
          nearest = std::min(nearest, glm::length(position(v) - vec3(e.x, e.y, e.z)));
      EXPECT_LT(nearest, 0.7f) << mol.residues[r].name << " " << mol.residues[r].seqnum;
      ++bases;
    }
    EXPECT_GE(bases, 8u);
  }
}

// 1LVZ has 20 models: the first one is drawn, and skipped says so.
TEST(Cartoon, FirstModelOnly) {
  chem::ReadOptions all;
  all.model = chem::kAllModels;
  Molecule mol = chem::test::load_file(chem::test::data_dir("pdb/1LVZ.pdb"), all);
  ASSERT_EQ(mol.models.size(), 20u);
  TriangleMesh mesh = cartoon(mol);
  expect_valid(mol, mesh);
  ASSERT_FALSE(mesh.skipped.empty());
  EXPECT_EQ(mesh.skipped[0], "models 2-20: not drawn, the cartoon shows the first model");
}

TEST(Cartoon, EmptyAndSingleResidue) {
  Molecule empty;
  TriangleMesh none = build_cartoon(empty, {}, CartoonOptions{});
  EXPECT_TRUE(none.vertices.empty());
  EXPECT_TRUE(none.skipped.empty());

  Molecule one = load("pdb/1CRN.pdb");
  chem::delete_selected(one, "not resi 1");
  TriangleMesh single = cartoon(one);
  EXPECT_TRUE(single.vertices.empty());
  ASSERT_EQ(single.skipped.size(), 1u);
  EXPECT_EQ(single.skipped[0], "chain A 1: a single residue, no neighbour to draw a tube to");

  Molecule two = load("pdb/1CRN.pdb");
  chem::delete_selected(two, "not resi 1-2");
  TriangleMesh pair = cartoon(two);
  expect_valid(two, pair);
  EXPECT_EQ(named_atoms(pair).size(), 2u);
  // Residues past the end of ss are coil, and a short ss does not crash.
  CartoonOptions o = cartoon_detail(two);
  std::vector<chem::Secondary> coil(two.residues.size(), chem::Secondary::Coil);
  EXPECT_EQ(build_cartoon(two, {}, o).vertices.size(), build_cartoon(two, coil, o).vertices.size());
}

// Thousands of chains of one residue: nothing to draw, a bounded list that says so.
TEST(Cartoon, ThousandsOfSingleResiduesAreBounded) {
  Molecule mol = ca_chains(5000, 1, 3.8f);
  TriangleMesh mesh = build_cartoon(mol, {}, cartoon_detail(mol));
  EXPECT_TRUE(mesh.vertices.empty());
  ASSERT_EQ(mesh.skipped.size(), kMaxSkippedLines + 1);
  EXPECT_EQ(mesh.skipped.back(), "and 4980 more runs of residues not drawn");
}

// Far coordinates, all CAs on one point, a straight line: finite, valid meshes.
TEST(Cartoon, DegenerateChainsStayFinite) {
  for (float step : {0.0f, 3.8f}) {
    Molecule mol = ca_chains(3, 30, step, 9.9e5f);
    for (chem::Atom& a : mol.atoms) a.z = 0;  // straight: no curvature to take a frame from
    TriangleMesh mesh = build_cartoon(mol, {}, CartoonOptions{});
    expect_valid(mol, mesh);
    EXPECT_EQ(named_atoms(mesh).size(), 90u);
  }
}

// max_vertices is a hard bound; what it leaves out is said.
TEST(Cartoon, VertexBoundHolds) {
  Molecule mol = load("pdb/1AON.pdb.gz");
  std::vector<chem::Secondary> ss = chem::secondary_structure(mol);
  CartoonOptions o = cartoon_detail(mol);
  o.max_vertices = 300'000;
  TriangleMesh mesh = build_cartoon(mol, ss, o);
  EXPECT_LE(mesh.vertices.size(), o.max_vertices);
  EXPECT_GT(mesh.vertices.size(), o.max_vertices / 2);
  ASSERT_FALSE(mesh.skipped.empty());
  EXPECT_NE(mesh.skipped[0].find("past the cartoon's vertex bound"), std::string::npos);
  EXPECT_LE(mesh.skipped.size(), kMaxSkippedLines + 1);
}

// 1AON x 17 (1,000,790 atoms) made in memory as the browser benchmark's input is: the
// coarse detail keeps it within the documented bound (cartoon.h: about 2.9M vertices).
TEST(Cartoon, MillionAtomsStayWithinTheBound) {
  Molecule one = load("pdb/1AON.pdb.gz");
  std::vector<chem::Secondary> ss1 = chem::secondary_structure(one);
  const int copies = 17;
  Molecule mol;
  mol.models.push_back({1, 0, 0});
  std::vector<chem::Secondary> ss;
  for (int c = 0; c < copies; ++c) {
    float dx = float(c % 3) * 200, dy = float(c / 3 % 3) * 200, dz = float(c / 9) * 200;
    uint32_t chain0 = uint32_t(mol.chains.size()), res0 = uint32_t(mol.residues.size()),
             atom0 = uint32_t(mol.atoms.size());
    for (chem::Chain ch : one.chains) {
      ch.residue_begin += res0;
      ch.residue_end += res0;
      mol.chains.push_back(ch);
    }
    for (chem::Residue r : one.residues) {
      r.chain += chain0;
      r.atom_begin += atom0;
      r.atom_end += atom0;
      mol.residues.push_back(r);
    }
    for (chem::Atom a : one.atoms) {
      a.residue += res0;
      a.x += dx, a.y += dy, a.z += dz;
      mol.atoms.push_back(a);
    }
    ss.insert(ss.end(), ss1.begin(), ss1.end());
  }
  mol.models[0].chain_end = uint32_t(mol.chains.size());
  ASSERT_EQ(mol.atoms.size(), 1'000'790u);
  CartoonOptions o = cartoon_detail(mol);
  TriangleMesh mesh = build_cartoon(mol, ss, o);
  EXPECT_TRUE(mesh.skipped.empty());
  EXPECT_GT(mesh.vertices.size(), 1'500'000u);  // 15 a residue and the caps
  EXPECT_LE(mesh.vertices.size(), 2'500'000u);
  EXPECT_LE(mesh.indices.size(), 20'000'000u);
  // Every copy's residues are drawn.
  EXPECT_EQ(named_atoms(mesh).size(), size_t(copies) * named_atoms(cartoon(one)).size());
}

TEST(Cartoon, DetailFallsWithSize) {
  CartoonOptions small = cartoon_detail(46), mid = cartoon_detail(16'000),
                 big = cartoon_detail(136'000);
  EXPECT_EQ(small.segments_per_residue, 8);
  EXPECT_EQ(small.sides, 16);
  EXPECT_LE(cartoon_vertices_per_residue(mid) * 16'000, kDetailVertexBudget);  // 1AON x 2
  EXPECT_LT(cartoon_vertices_per_residue(mid), cartoon_vertices_per_residue(small));
  // A million atoms fit no tier: the coarsest, 2 rings x 4 sides.
  EXPECT_EQ(big.segments_per_residue, 2);
  EXPECT_EQ(big.sides, 4);
}

}  // namespace
}  // namespace sx3d::render
