// The molecular surface builder (render/molecular_surface.h), one core, single-threaded as the
// page's WebAssembly is: 1CRN (327 atoms), 1AON (58,870 atoms) whole and chain by chain, and a
// million atoms (17 translated copies of 1AON, laid out as tests/browser/bench/make_data.js
// lays them, each copy with its own chain names) chain by chain at the spacing
// default_surface_options picks for the whole scene. Counters: vertices, triangles, mesh bytes
// (24 per vertex, 12 per triangle), the spacing used and the grid points.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "base/io.h"
#include "chem/molecule.h"
#include "render/molecular_surface.h"

namespace {

using sx3d::chem::Molecule;
using sx3d::render::SurfaceKind;
using sx3d::render::SurfaceOptions;

const Molecule& load(const std::string& name) {
  static std::vector<std::pair<std::string, Molecule>> cache;
  for (auto& [n, m] : cache)
    if (n == name) return m;
  std::string path = std::string(SHADERX3D_DATA_DIR) + "/pdb/" + name;
  cache.emplace_back(name, sx3d::chem::load_molecule(sx3d::read_input(path), name));
  return cache.back().second;
}

// copies of mol on a grid with a 10 A gap, filling x, then y, then z (make_data.js).
Molecule tile(const Molecule& mol, int copies) {
  float lo[3] = {1e30f, 1e30f, 1e30f}, hi[3] = {-1e30f, -1e30f, -1e30f};
  for (const auto& a : mol.atoms) {
    float p[3] = {a.x, a.y, a.z};
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  }
  int nx = int(std::ceil(std::cbrt(double(copies))));
  int ny = int(std::ceil(std::sqrt(double(copies) / nx)));
  Molecule out;
  out.models.push_back({1, 0, 0});
  for (int c = 0; c < copies; ++c) {
    float off[3] = {(c % nx) * (hi[0] - lo[0] + 10), (c / nx % ny) * (hi[1] - lo[1] + 10),
                    (c / nx / ny) * (hi[2] - lo[2] + 10)};
    for (const auto& ch : mol.chains) {
      sx3d::chem::Chain nc = ch;
      std::string name = std::string(ch.name) + std::to_string(c + 1);
      sx3d::chem::set_name(nc.name, name);
      nc.residue_begin = uint32_t(out.residues.size());
      for (uint32_t r = ch.residue_begin; r < ch.residue_end; ++r) {
        sx3d::chem::Residue nr = mol.residues[r];
        nr.chain = uint32_t(out.chains.size());
        nr.atom_begin = uint32_t(out.atoms.size());
        for (uint32_t i = mol.residues[r].atom_begin; i < mol.residues[r].atom_end; ++i) {
          sx3d::chem::Atom a = mol.atoms[i];
          a.x += off[0];
          a.y += off[1];
          a.z += off[2];
          a.residue = uint32_t(out.residues.size());
          out.atoms.push_back(a);
        }
        nr.atom_end = uint32_t(out.atoms.size());
        out.residues.push_back(nr);
      }
      nc.residue_end = uint32_t(out.residues.size());
      out.chains.push_back(nc);
    }
  }
  out.models[0].chain_end = uint32_t(out.chains.size());
  return out;
}

const Molecule& million() {
  static const Molecule m = tile(load("1AON.pdb.gz"), 17);
  return m;
}

std::vector<std::vector<uint32_t>> chains_of(const Molecule& mol) {
  std::vector<std::vector<uint32_t>> out;
  for (const auto& ch : mol.chains) {
    std::vector<uint32_t> list;
    for (uint32_t r = ch.residue_begin; r < ch.residue_end; ++r)
      for (uint32_t i = mol.residues[r].atom_begin; i < mol.residues[r].atom_end; ++i)
        list.push_back(i);
    if (!list.empty()) out.push_back(std::move(list));
  }
  return out;
}

void run(benchmark::State& state, const Molecule& mol, bool per_chain, SurfaceOptions options,
         bool reuse = true) {
  std::vector<std::vector<uint32_t>> lists;
  if (per_chain) {
    lists = chains_of(mol);
  } else {
    lists.emplace_back(mol.atoms.size());
    for (uint32_t i = 0; i < mol.atoms.size(); ++i) lists.back()[i] = i;
  }
  size_t vertices = 0, triangles = 0, points = 0;
  float spacing = 0;
  sx3d::render::SurfaceScratch scratch;  // one per run, as a caller wrapping chain after chain
  for (auto _ : state) {
    vertices = triangles = points = 0;
    for (const auto& list : lists) {
      sx3d::render::SurfaceInfo info;
      sx3d::render::TriangleMesh mesh =
          sx3d::render::build_surface(mol, list, options, &info, reuse ? &scratch : nullptr);
      vertices += mesh.vertices.size();
      triangles += mesh.indices.size() / 3;
      points += info.grid_points;
      spacing = std::max(spacing, info.spacing);
      benchmark::DoNotOptimize(mesh.vertices.data());
    }
  }
  state.counters["atoms"] = double(mol.atoms.size());
  state.counters["calls"] = double(lists.size());
  state.counters["vertices"] = double(vertices);
  state.counters["triangles"] = double(triangles);
  state.counters["mesh_MB"] = double(vertices * 24 + triangles * 12) / 1e6;
  state.counters["spacing"] = spacing;
  state.counters["grid_points"] = double(points);
}

SurfaceOptions with(SurfaceKind kind, float spacing) {
  SurfaceOptions o;
  o.kind = kind;
  o.spacing = spacing;
  return o;
}

const Molecule& crn() {
  return load("1CRN.pdb");
}
const Molecule& aon() {
  return load("1AON.pdb.gz");
}

// The defaults (default_surface_options for the whole scene), as the page would build them.
void BM_1crn_default(benchmark::State& s) {
  run(s, crn(), false, sx3d::render::default_surface_options(crn().atoms.size()));
}
void BM_1aon_default(benchmark::State& s) {
  run(s, aon(), false, sx3d::render::default_surface_options(aon().atoms.size()));
}
void BM_1aon_default_per_chain(benchmark::State& s) {
  run(s, aon(), true, sx3d::render::default_surface_options(aon().atoms.size()));
}
void BM_1aon_default_per_chain_fresh(benchmark::State& s) {  // no scratch shared
  run(s, aon(), true, sx3d::render::default_surface_options(aon().atoms.size()), false);
}
void BM_1M_default_per_chain(benchmark::State& s) {
  run(s, million(), true, sx3d::render::default_surface_options(million().atoms.size()));
}
// One kind at a spacing (the argument, in hundredths of an Angstrom).
void BM_1crn_ses(benchmark::State& s) {
  run(s, crn(), false, with(SurfaceKind::Ses, float(s.range(0)) / 100));
}
void BM_1crn_gaussian(benchmark::State& s) {
  run(s, crn(), false, with(SurfaceKind::Gaussian, float(s.range(0)) / 100));
}
void BM_1aon_ses(benchmark::State& s) {
  run(s, aon(), false, with(SurfaceKind::Ses, float(s.range(0)) / 100));
}
void BM_1aon_gaussian(benchmark::State& s) {
  run(s, aon(), false, with(SurfaceKind::Gaussian, float(s.range(0)) / 100));
}
void BM_1M_gaussian_per_chain(benchmark::State& s) {
  run(s, million(), true, with(SurfaceKind::Gaussian, float(s.range(0)) / 100));
}

BENCHMARK(BM_1crn_default)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_1aon_default)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_1aon_default_per_chain)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_1aon_default_per_chain_fresh)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_1M_default_per_chain)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_1crn_ses)->Arg(70)->Arg(35)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_1crn_gaussian)->Arg(50)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_1aon_ses)->Arg(100)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_1aon_gaussian)->Arg(70)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_1M_gaussian_per_chain)->Arg(200)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
