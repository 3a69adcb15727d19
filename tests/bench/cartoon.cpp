// build_cartoon (render/cartoon.h) on 1CRN, 1AON and 1AON x 17 (1,000,790 atoms, made in
// memory as tests/browser/bench/make_data.js lays the copies out), at the detail
// cartoon_detail picks, single-threaded as the page's WebAssembly is. The secondary
// structure is computed once, outside the timing. Counters: vertices, indices, mesh bytes
// (24 per vertex, 4 per index) and residues drawn per second.
//
// Measured (Release, g++ 12, on this project's 2-core build VM under a load of 8, so CPU
// time, the median of 5):
//   input      residues  detail   vertices     indices     mesh      warm      cold
//   1CRN             46  8 x 16       7,006       34,848   0.31 MB   0.09 ms   0.09 ms
//   1AON          8,015  8 x 16   1,233,440    6,167,520   54.3 MB   21.5 ms    170 ms
//   1AON x 17   136,255  2 x 6    2,926,800    9,963,970  110.1 MB   69.7 ms    397 ms
// cold is almost all the kernel's first touch of fresh pages (a loop that only writes one
// byte per 4 KB page of 110 MB takes 240 ms on that VM); with glibc's transparent huge pages
// (GLIBC_TUNABLES=glibc.malloc.hugetlb=1) the cold builds are 36 ms and 94 ms.
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <map>
#include <string>
#include <vector>

#include "base/io.h"
#include "chem/molecule.h"
#include "chem/secondary.h"
#include "render/cartoon.h"

namespace {

using sx3d::chem::Molecule;
using sx3d::chem::Secondary;

struct Input {
  Molecule mol;
  std::vector<Secondary> ss;
};

Input load(const std::string& path) {
  Input in;
  in.mol = sx3d::chem::load_molecule(sx3d::read_input(path), path);
  in.ss = sx3d::chem::secondary_structure(in.mol);
  return in;
}

// `copies` translated copies of one molecule on a grid 200 A apart, each with its own chains.
Input tile(const Input& one, int copies) {
  Input out;
  Molecule& mol = out.mol;
  mol.models.push_back({1, 0, 0});
  for (int c = 0; c < copies; ++c) {
    float dx = float(c % 3) * 200, dy = float(c / 3 % 3) * 200, dz = float(c / 9) * 200;
    uint32_t chain0 = uint32_t(mol.chains.size()), res0 = uint32_t(mol.residues.size()),
             atom0 = uint32_t(mol.atoms.size());
    for (sx3d::chem::Chain ch : one.mol.chains) {
      ch.residue_begin += res0;
      ch.residue_end += res0;
      mol.chains.push_back(ch);
    }
    for (sx3d::chem::Residue r : one.mol.residues) {
      r.chain += chain0;
      r.atom_begin += atom0;
      r.atom_end += atom0;
      mol.residues.push_back(r);
    }
    for (sx3d::chem::Atom a : one.mol.atoms) {
      a.residue += res0;
      a.x += dx, a.y += dy, a.z += dz;
      mol.atoms.push_back(a);
    }
    out.ss.insert(out.ss.end(), one.ss.begin(), one.ss.end());
  }
  mol.models[0].chain_end = uint32_t(mol.chains.size());
  return out;
}

const std::map<std::string, Input>& inputs() {
  static const std::map<std::string, Input> m = [] {
    std::map<std::string, Input> m;
    const std::string data = std::string(SHADERX3D_DATA_DIR) + "/pdb/";
    m["1crn"] = load(data + "1CRN.pdb");
    m["1aon"] = load(data + "1AON.pdb.gz");
    m["1aon_x17"] = tile(m["1aon"], 17);
    return m;
  }();
  return m;
}

// warm: the mesh's blocks come from the heap and are reused from one build to the next, as
// in the page, whose WebAssembly memory only grows and already held the file's text. cold:
// every block is a fresh mmap whose pages fault in as they are first written, which on this
// project's build machine (a VM) costs about 2.2 ms per MB, more than the build itself.
void BM_Cartoon(benchmark::State& state, const std::string& name, bool warm) {
  const Input& in = inputs().at(name);
  mallopt(M_MMAP_THRESHOLD, warm ? 1 << 30 : 128 << 10);
  mallopt(M_TRIM_THRESHOLD, warm ? 1 << 30 : 128 << 10);
  sx3d::render::CartoonOptions options = sx3d::render::cartoon_detail(in.mol);
  size_t vertices = 0, indices = 0;
  for (auto _ : state) {
    sx3d::render::TriangleMesh mesh = sx3d::render::build_cartoon(in.mol, in.ss, options);
    vertices = mesh.vertices.size();
    indices = mesh.indices.size();
    benchmark::DoNotOptimize(mesh.vertices.data());
  }
  size_t residues = 0;
  for (const sx3d::chem::Residue& r : in.mol.residues)
    residues += r.kind == uint8_t(sx3d::chem::ResidueKind::AminoAcid) ||
                r.kind == uint8_t(sx3d::chem::ResidueKind::Nucleotide);
  state.counters["atoms"] = double(in.mol.atoms.size());
  state.counters["residues"] = double(residues);
  state.counters["rings"] = options.segments_per_residue;
  state.counters["sides"] = options.sides;
  state.counters["vertices"] = double(vertices);
  state.counters["indices"] = double(indices);
  state.counters["MB"] = double(vertices * sizeof(sx3d::render::MeshVertex) + indices * 4) / 1e6;
  state.counters["residues/s"] =
      benchmark::Counter(double(residues), benchmark::Counter::kIsIterationInvariantRate);
}

const int kRegistered = [] {
  for (bool warm : {true, false})
    for (const char* name : {"1crn", "1aon", "1aon_x17"})
      benchmark::RegisterBenchmark(
          (std::string(warm ? "build_cartoon/" : "build_cartoon_cold/") + name).c_str(), BM_Cartoon,
          std::string(name), warm)
          ->Unit(benchmark::kMillisecond);
  return 0;
}();

}  // namespace

BENCHMARK_MAIN();
