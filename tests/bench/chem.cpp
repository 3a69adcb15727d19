// Read + perceive + CML write on 1CRN, 1AON (PDB and mmCIF) and a >= 1M-atom mmCIF tiled
// from 1AON (generated here into /tmp with gemmi), beside gemmi reading the same bytes and
// Open Babel's pdb -> cml, in the same run. Counters: atoms/s, model+bonds bytes per atom,
// and the peak heap of the whole operation (counted by the operator new below).
#include <benchmark/benchmark.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <new>
#include <string>

#include "base/io.h"
#include "chem/molecule.h"

namespace {

std::atomic<size_t> g_current{0}, g_peak{0};

void note_alloc(size_t n) {
  size_t now = g_current.fetch_add(n) + n;
  size_t peak = g_peak.load();
  while (now > peak && !g_peak.compare_exchange_weak(peak, now)) {
  }
}

}  // namespace

// Heap accounting: the size is stored in front of each block.
void* operator new(size_t n) {
  void* p = std::malloc(n + 16);
  if (!p) throw std::bad_alloc();
  *static_cast<size_t*>(p) = n;
  note_alloc(n);
  return static_cast<char*>(p) + 16;
}
void operator delete(void* p) noexcept {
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

const int kRegistered = [] {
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
