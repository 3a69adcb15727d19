// libFuzzer target: read_sdf + perceive_bonds + write_cml on arbitrary bytes. ParseError and
// Error are the expected answers to bad input; anything else (a crash, a sanitizer report,
// another exception) is a bug.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "base/error.h"
#include "chem/molecule.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
    sx3d::chem::ReadOptions options;
    options.model = size % 3 == 0 ? sx3d::chem::kAllModels : sx3d::chem::kFirstModel;
    sx3d::chem::Molecule mol = sx3d::chem::read_sdf(bytes, "fuzz.sdf", options);
    sx3d::chem::perceive_bonds(mol);
    (void)sx3d::chem::write_cml(mol);
  } catch (const sx3d::ParseError&) {
  } catch (const sx3d::Error&) {
  }
  return 0;
}
