// Read + perceive in WebAssembly in a browser: the module the Chromium runner
// (run_chromium.py) loads into chem_web.html. Built with the project's Emscripten settings
// unchanged (a MODULARIZE ES6 module, as the page's own). The page copies the file's bytes
// once into input(n), then run(name) times read_molecule and perceive_bonds inside wasm.
#include <emscripten.h>
#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <string>

#include "base/error.h"
#include "chem/molecule.h"

namespace {

std::string g_input;

emscripten::val input(size_t n) {
  g_input.resize(n);
  return emscripten::val(
      emscripten::typed_memory_view(n, reinterpret_cast<unsigned char*>(g_input.data())));
}

emscripten::val run(std::string name) {
  emscripten::val out = emscripten::val::object();
  try {
    double t0 = emscripten_get_now();
    sx3d::chem::Molecule mol = sx3d::chem::read_molecule(g_input, name);
    double t1 = emscripten_get_now();
    sx3d::chem::perceive_bonds(mol);
    double t2 = emscripten_get_now();
    out.set("readMs", t1 - t0);
    out.set("perceiveMs", t2 - t1);
    out.set("totalMs", t2 - t0);
    out.set("atoms", static_cast<double>(mol.atoms.size()));
    out.set("bonds", static_cast<double>(mol.bonds.size()));
  } catch (const sx3d::Error& e) {
    out.set("error", std::string(e.what()));
  }
  out.set("wasmMemoryMB", static_cast<double>(__builtin_wasm_memory_size(0)) * 65536.0 / 1e6);
  return out;
}

}  // namespace

EMSCRIPTEN_BINDINGS(chem_web) {
  emscripten::function("input", &input);
  emscripten::function("run", &run);
}
