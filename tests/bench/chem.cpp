// Read + perceive + CML write on 1CRN, 1AON (PDB and mmCIF) and a >= 1M-atom mmCIF tiled
// from 1AON (generated here into /tmp with gemmi), beside gemmi reading the same bytes and
// Open Babel's pdb -> cml, in the same run. Counters: atoms/s, model+bonds bytes per atom,
// and the peak heap of the whole operation (counted by the operator new below).
//
// ours_dssp: compute_dssp (chem/secondary.h) alone, single-threaded, on 1CRN, 1AON and 17
// copies of 1AON laid out in memory as tests/browser/bench/make_data.js lays them out
// (1,000,790 atoms, 136,493 residues). Measured (Release, g++ 12, the project's 2-core build
// machine shared with other builds, median of 9; wall and CPU time alike):
//   1CRN         46 residues    0.016 ms
//   1AON      8,029 residues    5.8 ms   peak heap  1.6 MB
//   1AON x 17  136,493 residues  107 ms   peak heap 31 MB   (first-frame budget: 150 ms)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <new>
#include <string>

#include "base/io.h"
#include "chem/molecule.h"
#include "chem/secondary.h"

namespace {

std::atomic<size_t> g_current{0}, g_peak{0};

void note_alloc(size_t n) {
  size_t now = g_current.fetch_add(n) + n;
  size_t peak = g_peak.load();
  while (now > peak && !g_peak.compare_exchange_weak(peak, now)) {
  }
}

}  // namespace

// Heap accounting: the size is stored in front of each block. Not inlined: g++ 12 would see
// through them into the standard containers and warn of a mismatched free (-Werror).
[[gnu::noinline]] void* operator new(size_t n) {
  void* p = std::malloc(n + 16);
  if (!p) throw std::bad_alloc();
  *static_cast<size_t*>(p) = n;
  note_alloc(n);
  return static_cast<char*>(p) + 16;
}
[[gnu::noinline]] void operator delete(void* p) noexcept {
  if (!p) return;
  char* base = static_cast<char*>(p) - 16;
  g_current.fetch_sub(*reinterpret_cast<size_t*>(base));
  std::free(base);
}
void operator delete(void* p, size_t) noexcept {
  operator delete(p);
}
void* operator new[](size_t n) {
  return operator new(n);
}
void operator delete[](void* p) noexcept {
  operator delete(p);
}
void operator delete[](void* p, size_t) noexcept {
  operator delete(p);
}

namespace {

const std::string kTmp = "/tmp/sx3d_bench_chem";
const std::string kData = std::string(SHADERX3D_DATA_DIR) + "/";

std::string run(const std::string& command) {
  std::string out;
  FILE* p = popen(command.c_str(), "r");
  if (!p) return out;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  pclose(p);
  return out;
}

struct Input {
  std::string path;   // uncompressed copy under /tmp (what gemmi and obabel read)
  std::string bytes;  // what we read
};

// name -> input; the tiled mmCIF is made once with gemmi (1AON x 17 = 1,000,790 atoms).
const std::map<std::string, Input>& inputs() {
  static const std::map<std::string, Input> in = [] {
    std::filesystem::create_directories(kTmp);
    std::map<std::string, Input> m;
    auto add = [&](const std::string& name, const std::string& source) {
      Input i;
      i.bytes = sx3d::read_input(source);
      i.path = kTmp + "/" + name;
      sx3d::write_output(i.path, i.bytes);
      m[name] = std::move(i);
    };
    add("1crn.pdb", kData + "pdb/1CRN.pdb");
    add("1aon.pdb", kData + "pdb/1AON.pdb.gz");
    add("1aon.cif", kData + "mmcif/1AON.cif.gz");
    std::string tiled = kTmp + "/tiled_1aon_x17.cif";
    if (!std::filesystem::exists(tiled)) {
      std::string script = kTmp + "/tile.py";
      sx3d::write_output(script,
                         "import sys, gemmi\n"
                         "st = gemmi.read_structure(sys.argv[1])\n"
                         "model = st[0]\n"
                         "n = len(model)\n"
                         "for k in range(1, 17):\n"
                         "    for i in range(n):\n"
                         "        model.add_chain(model[i])\n"
                         "        ch = model[len(model) - 1]\n"
                         "        ch.name = model[i].name + str(k)\n"
                         "        for res in ch:\n"
                         "            for a in res:\n"
                         "                a.pos = gemmi.Position(a.pos.x + 200 * (k % 4), a.pos.y "
                         "+ 200 * (k // 4),"
                         " a.pos.z)\n"
                         "st.setup_entities()\n"
                         "st.make_mmcif_document().write_file(sys.argv[2])\n");
      run("/usr/bin/python3 " + script + " " + kTmp + "/1aon.cif " + tiled);
    }
    Input t;
    t.path = tiled;
    t.bytes = sx3d::read_input(tiled);
    m["tiled_1M.cif"] = std::move(t);
    return m;
  }();
  return in;
}

size_t model_bytes(const sx3d::chem::Molecule& mol) {
  using namespace sx3d::chem;
  return mol.atoms.capacity() * sizeof(Atom) + mol.residues.capacity() * sizeof(Residue) +
         mol.chains.capacity() * sizeof(Chain) + mol.models.capacity() * sizeof(Model) +
         mol.bonds.capacity() * sizeof(Bond) + mol.kept_text.capacity() +
         mol.kept.capacity() * sizeof(KeptRecord);
}

enum Stage { kRead, kReadPerceive, kReadPerceiveCml };

void BM_Ours(benchmark::State& state, const std::string& name, Stage stage) {
  const Input& in = inputs().at(name);
  size_t atoms = 0, bytes = 0, peak = 0, cml = 0;
  for (auto _ : state) {
    size_t base = g_current.load();
    g_peak.store(base);
    sx3d::chem::Molecule mol = sx3d::chem::read_molecule(in.bytes, name);
    if (stage != kRead) sx3d::chem::perceive_bonds(mol);
    if (stage == kReadPerceiveCml) {
      std::string out = sx3d::chem::write_cml(mol);
      cml = out.size();
      benchmark::DoNotOptimize(out.data());
    }
    peak = g_peak.load() - base;
    atoms = mol.atoms.size();
    bytes = model_bytes(mol);
    benchmark::DoNotOptimize(mol.atoms.data());
  }
  state.counters["atoms"] = static_cast<double>(atoms);
  state.counters["atoms/s"] =
      benchmark::Counter(static_cast<double>(atoms), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["model_B/atom"] = static_cast<double>(bytes) / static_cast<double>(atoms);
  state.counters["peak_heap_MB"] = static_cast<double>(peak) / 1e6;
  if (cml) state.counters["cml_MB"] = static_cast<double>(cml) / 1e6;
}

// gemmi 0.5.7 (Debian python3-gemmi: the C++ parser behind pybind11), timed inside python
// on the same bytes in memory: read_pdb_string / cif.read_string + make_structure_from_block.
// Its time is CPU time (best of several), to compare with our CPU column on a shared host.
void BM_Gemmi(benchmark::State& state, const std::string& name) {
  const Input& in = inputs().at(name);
  bool cif = name.find(".cif") != std::string::npos;
  std::string script = kTmp + "/gemmi_time.py";
  sx3d::write_output(script,
                     "import sys, time, gemmi\n"
                     "s = open(sys.argv[1]).read()\n"
                     "reps = int(sys.argv[3])\n"
                     "best = 1e9\n"
                     "for _ in range(reps):\n"
                     "    t = time.process_time()\n"
                     "    if sys.argv[2] == 'cif':\n"
                     "        st = gemmi.make_structure_from_block(gemmi.cif.read_string(s)[0])\n"
                     "    else:\n"
                     "        st = gemmi.read_pdb_string(s)\n"
                     "    best = min(best, time.process_time() - t)\n"
                     "print(best, st[0].count_atom_sites())\n");
  int reps = in.bytes.size() > 20'000'000 ? 2 : in.bytes.size() > 1'000'000 ? 5 : 50;
  double seconds = 0;
  size_t atoms = 0;
  for (auto _ : state) {
    std::string out = run("/usr/bin/python3 " + script + " " + in.path + " " +
                          (cif ? "cif" : "pdb") + " " + std::to_string(reps));
    std::sscanf(out.c_str(), "%lf %zu", &seconds, &atoms);
    state.SetIterationTime(seconds);
  }
  state.counters["atoms"] = static_cast<double>(atoms);
  state.counters["atoms/s"] = static_cast<double>(atoms) / seconds;
}

// Open Babel 3.1.1: obabel -ipdb X -ocml, the whole process (it perceives bonds by distance).
void BM_OpenBabelPdbToCml(benchmark::State& state, const std::string& name) {
  const Input& in = inputs().at(name);
  for (auto _ : state) {
    auto t0 = std::chrono::steady_clock::now();
    run("obabel -ipdb " + in.path + " -ocml -O " + kTmp + "/obabel_out.cml 2>/dev/null");
    auto t1 = std::chrono::steady_clock::now();
    state.SetIterationTime(std::chrono::duration<double>(t1 - t0).count());
  }
}

// `copies` translated copies of mol on a grid as make_data.js makes them: x, then y, then z,
// as near a cube as the count allows, 10 A between bounding boxes; each copy's chains are
// named with the copy number after them ("A1", "A17"), one model.
sx3d::chem::Molecule tile(const sx3d::chem::Molecule& mol, int copies) {
  using namespace sx3d::chem;
  float lo[3] = {1e30f, 1e30f, 1e30f}, hi[3] = {-1e30f, -1e30f, -1e30f};
  for (const Atom& a : mol.atoms) {
    const float p[3] = {a.x, a.y, a.z};
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  }
  int nx = int(std::ceil(std::cbrt(double(copies))));
  int ny = int(std::ceil(std::sqrt(double(copies) / nx)));
  Molecule out;
  out.name = mol.name;
  out.format = mol.format;
  out.models.push_back({1, 0, 0});
  for (int k = 0; k < copies; ++k) {
    const float off[3] = {float(k % nx) * (hi[0] - lo[0] + 10),
                          float(k / nx % ny) * (hi[1] - lo[1] + 10),
                          float(k / (nx * ny)) * (hi[2] - lo[2] + 10)};
    for (uint32_t c = mol.models[0].chain_begin; c < mol.models[0].chain_end; ++c) {
      Chain ch = mol.chains[c];
      set_name(ch.name, std::string(mol.chains[c].name) + std::to_string(k + 1));
      ch.model = 0;
      ch.residue_begin = uint32_t(out.residues.size());
      for (uint32_t r = mol.chains[c].residue_begin; r < mol.chains[c].residue_end; ++r) {
        Residue res = mol.residues[r];
        res.chain = uint32_t(out.chains.size());
        uint32_t first = uint32_t(out.atoms.size());
        for (uint32_t i = res.atom_begin; i < res.atom_end; ++i) {
          Atom a = mol.atoms[i];
          a.x += off[0], a.y += off[1], a.z += off[2];
          a.residue = uint32_t(out.residues.size());
          out.atoms.push_back(a);
        }
        res.atom_begin = first;
        res.atom_end = uint32_t(out.atoms.size());
        out.residues.push_back(res);
      }
      ch.residue_end = uint32_t(out.residues.size());
      out.chains.push_back(ch);
    }
  }
  out.models[0].chain_end = uint32_t(out.chains.size());
  return out;
}

const std::map<std::string, sx3d::chem::Molecule>& dssp_inputs() {
  static const std::map<std::string, sx3d::chem::Molecule> m = [] {
    std::map<std::string, sx3d::chem::Molecule> m;
    m["1crn"] = sx3d::chem::load_molecule(sx3d::read_input(kData + "pdb/1CRN.pdb"), "1crn.pdb");
    m["1aon"] =
        sx3d::chem::load_molecule(sx3d::read_input(kData + "mmcif/1AON.cif.gz"), "1aon.cif");
    m["1aon_x17"] = tile(m["1aon"], 17);
    return m;
  }();
  return m;
}

void BM_Dssp(benchmark::State& state, const std::string& name) {
  const sx3d::chem::Molecule& mol = dssp_inputs().at(name);
  size_t peak = 0, helix = 0, strand = 0;
  for (auto _ : state) {
    size_t base = g_current.load();
    g_peak.store(base);
    std::vector<sx3d::chem::Secondary> ss = sx3d::chem::compute_dssp(mol);
    peak = g_peak.load() - base;
    helix = strand = 0;
    for (sx3d::chem::Secondary s : ss) helix += is_helix(s), strand += is_strand(s);
    benchmark::DoNotOptimize(ss.data());
  }
  state.counters["atoms"] = static_cast<double>(mol.atoms.size());
  state.counters["residues"] = static_cast<double>(mol.residues.size());
  state.counters["helix"] = static_cast<double>(helix);
  state.counters["strand"] = static_cast<double>(strand);
  state.counters["peak_heap_MB"] = static_cast<double>(peak) / 1e6;
}

const int kRegistered = [] {
  for (const char* name : {"1crn", "1aon", "1aon_x17"})
    benchmark::RegisterBenchmark((std::string("ours_dssp/") + name).c_str(), BM_Dssp,
                                 std::string(name))
        ->Unit(benchmark::kMillisecond);
  for (const char* name : {"1crn.pdb", "1aon.pdb", "1aon.cif", "tiled_1M.cif"}) {
    std::string n = name;
    benchmark::RegisterBenchmark(("ours_read/" + n).c_str(), BM_Ours, n, kRead)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("ours_read_perceive/" + n).c_str(), BM_Ours, n, kReadPerceive)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("ours_read_perceive_cml/" + n).c_str(), BM_Ours, n,
                                 kReadPerceiveCml)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("gemmi_read/" + n).c_str(), BM_Gemmi, n)
        ->UseManualTime()
        ->Iterations(1)
        ->Unit(benchmark::kMillisecond);
  }
  for (const char* name : {"1crn.pdb", "1aon.pdb"})
    benchmark::RegisterBenchmark((std::string("obabel_pdb2cml/") + name).c_str(),
                                 BM_OpenBabelPdbToCml, std::string(name))
        ->UseManualTime()
        ->Iterations(1)
        ->Unit(benchmark::kMillisecond);
  return 0;
}();

}  // namespace

BENCHMARK_MAIN();
