// CML/molecule -> X3D scene and X3D writing, for 100k and 1M atoms. The molecule is 1AON
// (GroEL-GroES, 58,870 atoms, bonds perceived) copied side by side until the atom count is
// reached, so sizes per atom are those of a real protein. Counters: atoms/s, bytes of file
// per atom (target for the instanced profile: >= 5M atoms/s, about 40 bytes per atom).
// Rates are per wall-clock second (UseRealTime): natively the big passes run on two threads,
// and CPU time counts only the main one.
#include <benchmark/benchmark.h>

#include "base/io.h"
#include "chem/molecule.h"
#include "x3d/molecule_scene.h"
#include "x3d/x3d_xml.h"

namespace {

using namespace sx3d;

const chem::Molecule& base_molecule() {
  static const chem::Molecule mol = [] {
    std::string bytes = read_input(std::string(SHADERX3D_DATA_DIR) + "/pdb/1AON.pdb.gz");
    return chem::load_molecule(bytes, "1aon.pdb");
  }();
  return mol;
}

chem::Molecule molecule_of(size_t atoms) {
  const chem::Molecule& base = base_molecule();
  chem::Molecule mol;
  mol.name = "bench";
  mol.models.push_back({});
  size_t copy = 0;
  while (mol.atoms.size() < atoms) {
    auto atom_offset = static_cast<uint32_t>(mol.atoms.size());
    auto residue_offset = static_cast<uint32_t>(mol.residues.size());
    auto chain_offset = static_cast<uint32_t>(mol.chains.size());
    for (chem::Chain c : base.chains) {
      c.residue_begin += residue_offset;
      c.residue_end += residue_offset;
      c.model = 0;
      mol.chains.push_back(c);
    }
    for (chem::Residue r : base.residues) {
      r.chain += chain_offset;
      r.atom_begin += atom_offset;
      r.atom_end += atom_offset;
      mol.residues.push_back(r);
    }
    float dx = 200.0f * static_cast<float>(copy % 10), dy = 200.0f * static_cast<float>(copy / 10);
    for (chem::Atom a : base.atoms) {
      if (mol.atoms.size() >= atoms) break;
      a.x += dx;
      a.y += dy;
      a.residue += residue_offset;
      mol.atoms.push_back(a);
    }
    for (chem::Bond b : base.bonds) {
      b.a += atom_offset;
      b.b += atom_offset;
      if (b.b < mol.atoms.size()) mol.bonds.push_back(b);
    }
    ++copy;
  }
  mol.models[0].chain_end = static_cast<uint32_t>(mol.chains.size());
  // The last copy may end mid-residue: clip the ranges.
  for (chem::Residue& r : mol.residues) {
    r.atom_begin = std::min<uint32_t>(r.atom_begin, static_cast<uint32_t>(mol.atoms.size()));
    r.atom_end = std::min<uint32_t>(r.atom_end, static_cast<uint32_t>(mol.atoms.size()));
  }
  return mol;
}

// Atoms per wall-clock second, over all iterations (range(0) atoms each).
void count_atoms(benchmark::State& state) {
  state.counters["atoms_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * static_cast<double>(state.range(0)),
      benchmark::Counter::kIsRate);
}
double per_atom(const benchmark::State& state, size_t count) {
  return static_cast<double>(count) / static_cast<double>(state.range(0));
}

void run(benchmark::State& state, x3d::Profile profile, x3d::Style style) {
  chem::Molecule mol = molecule_of(static_cast<size_t>(state.range(0)));
  x3d::MoleculeSceneOptions o;
  o.profile = profile;
  o.style = style;
  size_t bytes = 0;
  for (auto _ : state) {
    x3d::Scene scene = x3d::molecule_scene(mol, o);
    std::string text = x3d::write_x3d_xml(scene);
    bytes = text.size();
    benchmark::DoNotOptimize(text.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * state.range(0));
  count_atoms(state);
  state.counters["bytes_per_atom"] = per_atom(state, bytes);
  state.counters["bonds_per_atom"] = per_atom(state, mol.bonds.size());
}

// The compressed file (.x3dz): scene, text and gzip, as `convert -o out.x3dz` does.
void x3dz(benchmark::State& state, x3d::Style style) {
  chem::Molecule mol = molecule_of(static_cast<size_t>(state.range(0)));
  x3d::MoleculeSceneOptions o;
  o.profile = x3d::Profile::kInstanced;
  o.style = style;
  size_t bytes = 0;
  for (auto _ : state) {
    std::string packed = gzip(x3d::write_x3d_xml(x3d::molecule_scene(mol, o)));
    bytes = packed.size();
    benchmark::DoNotOptimize(packed.data());
  }
  count_atoms(state);
  state.counters["bytes_per_atom"] = per_atom(state, bytes);
}

// Scene building alone (what the page does: no text).
void scene_only(benchmark::State& state, x3d::Profile profile) {
  chem::Molecule mol = molecule_of(static_cast<size_t>(state.range(0)));
  x3d::MoleculeSceneOptions o;
  o.profile = profile;
  for (auto _ : state) {
    x3d::Scene scene = x3d::molecule_scene(mol, o);
    benchmark::DoNotOptimize(scene.nodes.data());
  }
  count_atoms(state);
}

// Writing alone.
void write_only(benchmark::State& state, x3d::Profile profile) {
  chem::Molecule mol = molecule_of(static_cast<size_t>(state.range(0)));
  x3d::MoleculeSceneOptions o;
  o.profile = profile;
  x3d::Scene scene = x3d::molecule_scene(mol, o);
  for (auto _ : state) {
    std::string text = x3d::write_x3d_xml(scene);
    benchmark::DoNotOptimize(text.data());
  }
  count_atoms(state);
}

BENCHMARK_CAPTURE(run, instanced_ball_and_stick, x3d::Profile::kInstanced,
                  x3d::Style::kBallAndStick)
    ->Arg(100000)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(run, instanced_spacefill, x3d::Profile::kInstanced, x3d::Style::kSpacefill)
    ->Arg(100000)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(run, classic_ball_and_stick, x3d::Profile::kClassic, x3d::Style::kBallAndStick)
    ->Arg(100000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(run, classic_spacefill, x3d::Profile::kClassic, x3d::Style::kSpacefill)
    ->Arg(100000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(x3dz, instanced_ball_and_stick, x3d::Style::kBallAndStick)
    ->Arg(100000)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(x3dz, instanced_spacefill, x3d::Style::kSpacefill)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(scene_only, instanced, x3d::Profile::kInstanced)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(write_only, instanced, x3d::Profile::kInstanced)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
BENCHMARK_MAIN();
