// The molecular surface (render/molecular_surface.h) on analytic shapes and real proteins:
// spheres of the right area and volume, closed oriented manifolds, outward normals, the nearest
// atom per vertex, convergence with the spacing, per-chain wrapping, the grid cap, and the SES
// against an independent definition (the distance from a vertex to the outside of the
// probe-inflated spheres, found by casting rays).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <string>
#include <vector>

#include "base/io.h"
#include "chem/elements.h"
#include "chem/molecule.h"
#include "render/molecular_surface.h"

namespace sx3d::render {
namespace {

constexpr double kPi = 3.14159265358979323846;

chem::Molecule load(const std::string& path) {
  return chem::load_molecule(read_input(std::string(SHADERX3D_DATA_DIR) + "/" + path), path);
}

// Atoms at the given places, one residue, one chain.
chem::Molecule atoms_at(const std::vector<std::pair<const char*, glm::vec3>>& list) {
  chem::Molecule mol;
  mol.models.push_back({1, 0, 1});
  chem::Chain chain;
  chem::set_name(chain.name, "A");
  chain.residue_end = 1;
  mol.chains.push_back(chain);
  chem::Residue res;
  chem::set_name(res.name, "UNL");
  res.atom_end = uint32_t(list.size());
  mol.residues.push_back(res);
  for (const auto& [symbol, p] : list) {
    chem::Atom a;
    a.x = p.x;
    a.y = p.y;
    a.z = p.z;
    a.element = chem::element_from_symbol(symbol);
    mol.atoms.push_back(a);
  }
  return mol;
}

std::vector<uint32_t> all_atoms(const chem::Molecule& mol) {
  std::vector<uint32_t> v(mol.atoms.size());
  std::iota(v.begin(), v.end(), 0u);
  return v;
}

float vdw(const chem::Molecule& mol, uint32_t i) {
  return chem::element_info(mol.atoms[i].element).vdw_radius;
}

glm::vec3 pos(const MeshVertex& v) {
  return glm::vec3(v.x, v.y, v.z);
}

// Every undirected edge in exactly two triangles, once in each direction (closed, manifold,
// consistently wound); no triangle repeats a vertex. Returns the number of violations.
size_t manifold_violations(const TriangleMesh& mesh) {
  std::vector<uint64_t> directed;
  size_t bad = 0;
  for (size_t t = 0; t < mesh.indices.size(); t += 3) {
    for (int k = 0; k < 3; ++k) {
      uint64_t a = mesh.indices[t + k], b = mesh.indices[t + (k + 1) % 3];
      if (a == b) ++bad;
      directed.push_back(a << 32 | b);
    }
  }
  std::sort(directed.begin(), directed.end());
  for (size_t e = 0; e < directed.size(); ++e) {
    if (e > 0 && directed[e] == directed[e - 1]) ++bad;  // an edge in two triangles one way
    uint64_t back = directed[e] << 32 | directed[e] >> 32;
    if (!std::binary_search(directed.begin(), directed.end(), back)) ++bad;  // an open edge
  }
  return bad;
}

// Connected components of the mesh (by shared vertices).
size_t mesh_components(const TriangleMesh& mesh) {
  std::vector<uint32_t> parent(mesh.vertices.size());
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (size_t t = 0; t < mesh.indices.size(); t += 3)
    for (int k = 1; k < 3; ++k) parent[find(mesh.indices[t + k])] = find(mesh.indices[t]);
  size_t n = 0;
  for (uint32_t v = 0; v < parent.size(); ++v) n += find(v) == v;
  return n;
}

SurfaceOptions ses(float spacing) {
  SurfaceOptions o;
  o.kind = SurfaceKind::Ses;
  o.spacing = spacing;
  return o;
}

SurfaceOptions gaussian(float spacing) {
  SurfaceOptions o;
  o.kind = SurfaceKind::Gaussian;
  o.spacing = spacing;
  return o;
}

TEST(MolecularSurface, EmptyListGivesEmptyMesh) {
  chem::Molecule mol = atoms_at({{"C", {0, 0, 0}}});
  TriangleMesh mesh = build_surface(mol, {}, ses(0.5f));
  EXPECT_TRUE(mesh.vertices.empty());
  EXPECT_TRUE(mesh.indices.empty());
  EXPECT_TRUE(mesh.skipped.empty());
}

TEST(MolecularSurface, SingleAtomIsItsVanDerWaalsSphere) {
  chem::Molecule mol = atoms_at({{"C", {1.3f, -2.1f, 0.4f}}});
  const double r = vdw(mol, 0);  // 1.7 A
  std::vector<uint32_t> list = {0};
  for (SurfaceKind kind : {SurfaceKind::Ses, SurfaceKind::Gaussian}) {
    for (float h : {0.6f, 0.4f, 0.25f}) {
      SurfaceOptions o = kind == SurfaceKind::Ses ? ses(h) : gaussian(h);
      SurfaceInfo info;
      TriangleMesh mesh = build_surface(mol, list, o, &info);
      EXPECT_EQ(info.spacing, h);
      MeshMeasures m = measure_mesh(mesh);
      double area = 4 * kPi * r * r, volume = 4.0 / 3.0 * kPi * r * r * r;
      // Marching cubes on a sphere of radius r at spacing h: a vertex interpolated linearly
      // along an edge lies up to h^2 / (8 r) inside, and a flat triangle of side about h
      // sags as much again, so the radius falls short by at most h^2 / (4 r): the area by
      // 2 h^2 / (4 r^2) and the volume by 3 h^2 / (4 r^2), relative. Never more.
      double q = (h / r) * (h / r);
      EXPECT_LE(m.area / area, 1.0 + 1e-3) << "spacing " << h;
      EXPECT_GE(m.area / area, 1.0 - 0.5 * q) << "spacing " << h;
      EXPECT_LE(m.volume / volume, 1.0 + 1e-3) << "spacing " << h;
      EXPECT_GE(m.volume / volume, 1.0 - 0.75 * q) << "spacing " << h;
      EXPECT_EQ(manifold_violations(mesh), 0u);
      for (const MeshVertex& v : mesh.vertices) {
        glm::vec3 d = pos(v) - glm::vec3(1.3f, -2.1f, 0.4f);
        EXPECT_LE(glm::length(d), r + 1e-4);
        EXPECT_GE(glm::length(d), r - 1.1 * h * h / (8 * r));
        glm::vec3 n = unpack_normal(v.normal);
        EXPECT_GT(glm::dot(n, glm::normalize(d)), 0.995f);
        EXPECT_EQ(v.atom, 0u);
      }
    }
  }
}

TEST(MolecularSurface, CrambinIsClosedOrientedAndOutward) {
  chem::Molecule mol = load("pdb/1CRN.pdb");
  std::vector<uint32_t> list = all_atoms(mol);
  for (SurfaceKind kind : {SurfaceKind::Ses, SurfaceKind::Gaussian}) {
    SurfaceOptions o = kind == SurfaceKind::Ses ? ses(0.5f) : gaussian(0.5f);
    TriangleMesh mesh = build_surface(mol, list, o);
    ASSERT_GT(mesh.indices.size(), 3000u);
    EXPECT_TRUE(mesh.skipped.empty());
    EXPECT_EQ(manifold_violations(mesh), 0u);
    MeshMeasures m = measure_mesh(mesh);
    EXPECT_GT(m.volume, 3000.0);  // positive: wound counter-clockwise from outside
    // Normals: unit, and on the outer side of the triangles they belong to.
    size_t agree = 0, faces = 0;
    for (size_t t = 0; t < mesh.indices.size(); t += 3) {
      glm::vec3 a = pos(mesh.vertices[mesh.indices[t]]),
                b = pos(mesh.vertices[mesh.indices[t + 1]]),
                c = pos(mesh.vertices[mesh.indices[t + 2]]);
      glm::vec3 f = glm::cross(b - a, c - a);
      if (glm::length(f) < 1e-6f) continue;
      f = glm::normalize(f);
      for (int k = 0; k < 3; ++k) {
        glm::vec3 n = unpack_normal(mesh.vertices[mesh.indices[t + k]].normal);
        EXPECT_NEAR(glm::length(n), 1.0f, 1e-4f);
        agree += glm::dot(n, f) > 0.0f;
        ++faces;
      }
    }
    EXPECT_GT(double(agree) / double(faces), 0.995) << int(kind);
    std::printf("kind %d: %zu vertices, %zu triangles, area %.1f, volume %.1f\n", int(kind),
                mesh.vertices.size(), mesh.indices.size() / 3, m.area, m.volume);
  }
}

TEST(MolecularSurface, FarApartAtomsAreTwoSpheres) {
  for (float apart : {30.0f, 1e6f}) {
    chem::Molecule mol = atoms_at({{"O", {0, 0, 0}}, {"O", {apart, apart, -apart}}});
    SurfaceInfo info;
    SurfaceOptions o = ses(0.4f);
    TriangleMesh mesh = build_surface(mol, all_atoms(mol), o, &info);
    EXPECT_EQ(mesh_components(mesh), 2u) << apart;
    EXPECT_EQ(manifold_violations(mesh), 0u);
    EXPECT_LE(info.grid_points, o.max_grid_points);
    EXPECT_EQ(info.spacing, 0.4f) << "no coarsening needed: each atom gets its own grid";
    double r = vdw(mol, 0);
    double ratio = measure_mesh(mesh).volume / (2 * 4.0 / 3.0 * kPi * r * r * r);
    EXPECT_LE(ratio, 1.0 + 1e-3);
    EXPECT_GE(ratio, 1.0 - 0.75 * (0.4 / r) * (0.4 / r));
    std::printf("%g apart: %zu clusters, %zu grid points\n", apart, info.clusters,
                info.grid_points);
  }
}

// Distance from p to the outside of the union of balls (c, R), found independently of the
// builder: the nearest outside point is where some ray from p first leaves the union, so
// minimise that exit distance over directions (a coarse sphere of directions, then a local
// search around the best few).
double distance_to_outside(glm::dvec3 p, const std::vector<glm::dvec4>& balls) {
  std::vector<glm::dvec4> near;
  for (const glm::dvec4& b : balls)
    if (glm::length(glm::dvec3(b) - p) < b.w + 4.0) near.push_back(b);
  std::vector<std::pair<double, double>> spans;
  auto exit = [&](glm::dvec3 u) {
    spans.clear();
    for (const glm::dvec4& b : near) {
      glm::dvec3 oc = p - glm::dvec3(b);
      double bq = glm::dot(oc, u), cq = glm::dot(oc, oc) - b.w * b.w, disc = bq * bq - cq;
      if (disc <= 0) continue;
      double sq = std::sqrt(disc), t0 = -bq - sq, t1 = -bq + sq;
      if (t1 > 0) spans.push_back({t0, t1});
    }
    std::sort(spans.begin(), spans.end());
    double end = 0;
    for (const auto& [t0, t1] : spans) {
      if (t0 > end) break;
      end = std::max(end, t1);
    }
    return end;
  };
  const int kDirections = 600;
  std::vector<std::pair<double, glm::dvec3>> tried;
  for (int k = 0; k < kDirections; ++k) {  // Fibonacci sphere
    double z = 1 - (k + 0.5) * 2.0 / kDirections, r = std::sqrt(1 - z * z);
    double phi = k * kPi * (3 - std::sqrt(5.0));
    glm::dvec3 u(r * std::cos(phi), r * std::sin(phi), z);
    tried.push_back({exit(u), u});
  }
  std::sort(tried.begin(), tried.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  double best = tried[0].first;
  for (int start = 0; start < 6; ++start) {
    glm::dvec3 u = tried[start].second;
    double d = tried[start].first, step = 0.1;
    while (step > 1e-5) {
      glm::dvec3 a = glm::normalize(
          glm::cross(u, std::abs(u.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
      glm::dvec3 b = glm::cross(u, a);
      bool better = false;
      for (int k = 0; k < 8; ++k) {
        double ang = k * kPi / 4;
        glm::dvec3 v = glm::normalize(u + step * (std::cos(ang) * a + std::sin(ang) * b));
        double e = exit(v);
        if (e < d) {
          d = e;
          u = v;
          better = true;
        }
      }
      if (!better) step *= 0.5;
    }
    best = std::min(best, d);
  }
  return best;
}

// The SES is where the probe's centre, kept outside the probe-inflated spheres, comes no
// closer than the probe radius: every vertex is the probe radius from their outside. Checked
// by the ray casting above, which shares nothing with the builder.
TEST(MolecularSurface, SesVerticesAreAProbeRadiusFromTheAccessibleOutside) {
  chem::Molecule mol = load("pdb/1CRN.pdb");
  const float h = 0.5f, probe = 1.4f;
  TriangleMesh mesh = build_surface(mol, all_atoms(mol), ses(h));
  std::vector<glm::dvec4> balls;
  for (uint32_t i = 0; i < mol.atoms.size(); ++i)
    balls.push_back({mol.atoms[i].x, mol.atoms[i].y, mol.atoms[i].z, vdw(mol, i) + probe});
  std::vector<double> error;
  for (size_t v = 0; v < mesh.vertices.size(); v += 13)
    error.push_back(
        std::abs(distance_to_outside(glm::dvec3(pos(mesh.vertices[v])), balls) - probe));
  std::sort(error.begin(), error.end());
  double mean = std::accumulate(error.begin(), error.end(), 0.0) / double(error.size());
  double p99 = error[error.size() * 99 / 100], worst = error.back();
  // The builder's errors on smooth patches: a vertex interpolated on a cell edge, up to
  // h^2 / (8 probe) on the probe's patches (0.022 A), and its arc samples every h, as much
  // again. Where two re-entrant patches meet in a crease the distance has a kink, and a vertex
  // interpolated across it cuts the corner by up to h / 5 (a handful of vertices).
  EXPECT_LT(mean, 0.01);
  EXPECT_LT(p99, 2 * h * h / (8 * probe) + 0.005);
  EXPECT_LT(worst, h / 5);
  std::printf("%zu vertices: |distance - probe| mean %.4f A, 99%% under %.4f A, max %.4f A\n",
              error.size(), mean, p99, worst);
}

// Every vertex names the wrapped atom whose van der Waals sphere is nearest to it.
TEST(MolecularSurface, EachVertexNamesItsNearestAtom) {
  chem::Molecule mol = load("pdb/1CRN.pdb");
  std::vector<uint32_t> list = all_atoms(mol);
  for (SurfaceKind kind : {SurfaceKind::Ses, SurfaceKind::Gaussian}) {
    TriangleMesh mesh =
        build_surface(mol, list, kind == SurfaceKind::Ses ? ses(0.5f) : gaussian(0.5f));
    size_t wrong = 0;
    for (const MeshVertex& v : mesh.vertices) {
      double best = 1e30;
      for (uint32_t i : list) {
        const chem::Atom& a = mol.atoms[i];
        double d = glm::length(glm::dvec3(v.x - a.x, v.y - a.y, v.z - a.z)) - vdw(mol, i);
        best = std::min(best, d);
      }
      const chem::Atom& a = mol.atoms[v.atom];
      double mine = glm::length(glm::dvec3(v.x - a.x, v.y - a.y, v.z - a.z)) - vdw(mol, v.atom);
      wrong += mine > best + 1e-5;
    }
    EXPECT_EQ(wrong, 0u) << int(kind);
  }
}

// Area and volume settle as the spacing shrinks: each halving of the spacing at least halves
// the distance to the finest result.
TEST(MolecularSurface, AreaAndVolumeConvergeWithSpacing) {
  chem::Molecule mol = load("pdb/1CRN.pdb");
  std::vector<uint32_t> list = all_atoms(mol);
  for (SurfaceKind kind : {SurfaceKind::Ses, SurfaceKind::Gaussian}) {
    std::vector<MeshMeasures> m;
    std::vector<float> spacings = {1.0f, 0.7f, 0.5f, 0.35f, 0.25f};
    for (float h : spacings)
      m.push_back(
          measure_mesh(build_surface(mol, list, kind == SurfaceKind::Ses ? ses(h) : gaussian(h))));
    const MeshMeasures& fine = m.back();
    for (size_t k = 0; k + 2 < m.size(); ++k) {
      double da0 = std::abs(m[k].area - fine.area), da1 = std::abs(m[k + 1].area - fine.area);
      double dv0 = std::abs(m[k].volume - fine.volume),
             dv1 = std::abs(m[k + 1].volume - fine.volume);
      EXPECT_LT(da1, da0) << int(kind) << " spacing " << spacings[k + 1];
      EXPECT_LT(dv1, dv0) << int(kind) << " spacing " << spacings[k + 1];
    }
    EXPECT_NEAR(m[m.size() - 2].area / fine.area, 1.0, 0.01);
    EXPECT_NEAR(m[m.size() - 2].volume / fine.volume, 1.0, 0.01);
    for (size_t k = 0; k < m.size(); ++k)
      std::printf("kind %d spacing %.2f: area %.1f volume %.1f\n", int(kind), spacings[k],
                  m[k].area, m[k].volume);
  }
}

// Wrapping one chain of haemoglobin: only that chain's atoms are named, and it is closed.
TEST(MolecularSurface, OneChainNamesOnlyItsAtoms) {
  chem::Molecule mol = load("pdb/4HHB.pdb");
  const chem::Chain& chain = mol.chains[1];  // B
  std::vector<uint32_t> list;
  for (uint32_t r = chain.residue_begin; r < chain.residue_end; ++r)
    for (uint32_t i = mol.residues[r].atom_begin; i < mol.residues[r].atom_end; ++i)
      list.push_back(i);
  ASSERT_GT(list.size(), 1000u);
  TriangleMesh mesh = build_surface(mol, list, ses(0.6f));
  ASSERT_GT(mesh.vertices.size(), 1000u);
  for (const MeshVertex& v : mesh.vertices)
    ASSERT_TRUE(std::binary_search(list.begin(), list.end(), v.atom)) << v.atom;
  EXPECT_EQ(manifold_violations(mesh), 0u);
  EXPECT_GT(measure_mesh(mesh).volume, 0.0);
}

TEST(MolecularSurface, BadIndicesAndRepeatsAreSaid) {
  chem::Molecule mol = atoms_at({{"C", {0, 0, 0}}, {"N", {1.4f, 0, 0}}});
  std::vector<uint32_t> list = {1, 0, 7, 1, 99};
  SurfaceInfo info;
  TriangleMesh mesh = build_surface(mol, list, ses(0.5f), &info);
  EXPECT_EQ(info.atoms, 2u);
  ASSERT_EQ(mesh.skipped.size(), 2u);
  EXPECT_NE(mesh.skipped[0].find("2 atom indices past"), std::string::npos) << mesh.skipped[0];
  EXPECT_NE(mesh.skipped[1].find("1 repeated"), std::string::npos) << mesh.skipped[1];
  EXPECT_EQ(manifold_violations(mesh), 0u);
  EXPECT_EQ(mesh_components(mesh), 1u);
}

// Two atoms at the same place (a file that lists an atom twice): one sphere, not none.
TEST(MolecularSurface, CoincidentAtomsGiveOneSphere) {
  chem::Molecule mol = atoms_at({{"O", {2, 3, 4}}, {"O", {2, 3, 4}}});
  for (SurfaceKind kind : {SurfaceKind::Ses}) {
    SurfaceOptions o;
    o.kind = kind;
    o.spacing = 0.3f;
    TriangleMesh mesh = build_surface(mol, all_atoms(mol), o);
    double r = vdw(mol, 0);
    EXPECT_NEAR(measure_mesh(mesh).volume / (4.0 / 3.0 * kPi * r * r * r), 1.0, 0.05);
    EXPECT_EQ(mesh_components(mesh), 1u);
  }
}

// The grid cap holds: a cap too small for the spacing asked coarsens it and says so; atoms
// scattered over 2e6 A get a grid each, and never gigabytes.
TEST(MolecularSurface, GridCapHolds) {
  chem::Molecule mol = load("pdb/1CRN.pdb");
  SurfaceOptions o = ses(0.3f);
  o.max_grid_points = 20000;
  SurfaceInfo info;
  TriangleMesh mesh = build_surface(mol, all_atoms(mol), o, &info);
  EXPECT_LE(info.grid_points, o.max_grid_points);
  EXPECT_GT(info.spacing, 0.3f);
  ASSERT_EQ(mesh.skipped.size(), 1u);
  EXPECT_NE(mesh.skipped[0].find("coarsened from 0.30"), std::string::npos) << mesh.skipped[0];
  EXPECT_EQ(manifold_violations(mesh), 0u);

  std::vector<std::pair<const char*, glm::vec3>> scattered;
  uint32_t seed = 12345;
  auto next = [&] {
    seed = seed * 1664525u + 1013904223u;
    return float(seed >> 8) / float(1 << 24) * 2e6f - 1e6f;
  };
  for (int k = 0; k < 3000; ++k) scattered.push_back({"C", {next(), next(), next()}});
  scattered.push_back({"C", {1e6f, 1e6f, 1e6f}});
  scattered.push_back({"C", {-1e6f, -1e6f, -1e6f}});
  chem::Molecule spread = atoms_at(scattered);
  for (SurfaceKind kind : {SurfaceKind::Ses, SurfaceKind::Gaussian}) {
    SurfaceOptions so = kind == SurfaceKind::Ses ? ses(0.5f) : gaussian(0.5f);
    SurfaceInfo si;
    TriangleMesh m = build_surface(spread, all_atoms(spread), so, &si);
    EXPECT_LE(si.grid_points, so.max_grid_points);
    EXPECT_EQ(si.clusters, scattered.size());
    EXPECT_EQ(mesh_components(m), scattered.size());
    EXPECT_EQ(manifold_violations(m), 0u);
  }
}

// A scratch shared between builds (chain after chain) changes nothing but the memory's reuse.
TEST(MolecularSurface, SharedScratchGivesTheSameMesh) {
  chem::Molecule mol = load("pdb/4HHB.pdb");
  SurfaceScratch scratch;
  std::vector<std::vector<uint32_t>> chains;
  for (const chem::Chain& c : mol.chains) {
    chains.emplace_back();
    for (uint32_t r = c.residue_begin; r < c.residue_end; ++r)
      for (uint32_t i = mol.residues[r].atom_begin; i < mol.residues[r].atom_end; ++i)
        chains.back().push_back(i);
  }
  for (SurfaceKind kind : {SurfaceKind::Ses, SurfaceKind::Gaussian}) {
    for (const auto& list : chains) {
      SurfaceOptions o = kind == SurfaceKind::Ses ? ses(0.7f) : gaussian(0.7f);
      TriangleMesh shared = build_surface(mol, list, o, nullptr, &scratch);
      TriangleMesh own = build_surface(mol, list, o);
      ASSERT_EQ(shared.vertices.size(), own.vertices.size());
      ASSERT_EQ(shared.indices, own.indices);
      for (size_t v = 0; v < own.vertices.size(); ++v)
        ASSERT_EQ(std::memcmp(&shared.vertices[v], &own.vertices[v], sizeof(MeshVertex)), 0);
    }
  }
  EXPECT_GT(scratch.bytes(), 0u);
}

TEST(MolecularSurface, SpacingGrowsWithTheAtomCount) {
  for (SurfaceKind kind : {SurfaceKind::Ses, SurfaceKind::Gaussian}) {
    float last = 0;
    for (size_t n : {1ul, 327ul, 5000ul, 58870ul, 1000790ul, 100000000ul}) {
      float h = surface_spacing(n, kind);
      EXPECT_GE(h, last);
      EXPECT_GT(h, 0.0f);
      EXPECT_LE(h, 4.0f);
      last = h;
    }
  }
  EXPECT_EQ(default_surface_options(327).kind, SurfaceKind::Ses);
  EXPECT_EQ(default_surface_options(327).spacing, 0.5f);
  EXPECT_EQ(default_surface_options(58870).kind, SurfaceKind::Gaussian);
  EXPECT_NEAR(default_surface_options(58870).spacing, 1.08f, 0.01f);
  EXPECT_EQ(default_surface_options(1000790).kind, SurfaceKind::Gaussian);
  EXPECT_NEAR(default_surface_options(1000790).spacing, 2.79f, 0.01f);
}

}  // namespace
}  // namespace sx3d::render
