// Memory the readers take, counted in heap bytes (tests/base/heap.h), as a multiple of the
// input: garbage takes next to nothing before it is refused, real files a stated multiple.
#include <gtest/gtest.h>

#include "base/error.h"
#include "base/heap.h"
#include "chem_test_util.h"

namespace sx3d::chem::test {
namespace {

std::string random_text(size_t n, bool binary) {
  std::string out(n, '\0');
  uint32_t x = 987654321u;
  for (size_t i = 0; i < n; ++i) {
    x = x * 1664525u + 1013904223u;
    out[i] = binary ? static_cast<char>(x >> 24) : static_cast<char>('A' + (x >> 24) % 26);
    if (!binary && i % 80 == 79) out[i] = '\n';
  }
  return out;
}

// Peak heap bytes while f runs, beyond what was in use before.
template <typename F>
size_t peak_of(F&& f) {
  sx3d::test::reset_heap_peak();
  size_t before = sx3d::test::heap_in_use();
  f();
  return sx3d::test::heap_peak() - before;
}

TEST(Bounds, BinaryGarbageNamedPdbIsRefusedEarlyHoldingLittle) {
  std::string bytes = random_text(size_t{32} << 20, true);
  std::string err;
  size_t peak = peak_of([&] {
    try {
      read_pdb(bytes, "g.pdb");
    } catch (const ParseError& e) {
      err = e.what();
    }
  });
  EXPECT_EQ(err.rfind("g.pdb:1:1: expected ATOM or HETATM records, found none in the first ", 0),
            0u)
      << err;
  EXPECT_LT(peak, size_t{2} << 20) << peak;  // of 32 MiB
}

TEST(Bounds, TextWithoutAtomsTakesNoMemoryForAtoms) {
  // 32 MiB of letters in 80-byte lines: every line a record kept, then no atoms.
  std::string bytes = random_text(size_t{32} << 20, false);
  std::string err;
  size_t peak = peak_of([&] {
    try {
      read_pdb(bytes, "t.pdb");
    } catch (const ParseError& e) {
      err = e.what();
    }
  });
  EXPECT_EQ(err, "t.pdb:1:1: expected ATOM or HETATM records, found none");
  // The kept records: the text once more in a buffer grown by doubling (so up to twice
  // that) and 12 bytes a line; no atom storage.
  EXPECT_LT(peak, 2 * bytes.size() + bytes.size() / 80 * 24 + (size_t{1} << 20)) << peak;
  std::printf("text without atoms: peak %.2f x input\n",
              static_cast<double>(peak) / static_cast<double>(bytes.size()));
}

TEST(Bounds, RealFilesTakeAStatedMultipleOfTheirSize) {
  for (const char* f : {"pdb/1AON.pdb.gz", "mmcif/1AON.cif.gz"}) {
    std::string bytes = read_input(data_root() + "/" + f);
    std::string name = std::string(f).substr(0, std::string(f).size() - 3);
    size_t atoms = 0;
    size_t peak = peak_of([&] {
      Molecule mol = load_molecule(bytes, name);
      atoms = mol.atoms.size();
    });
    double multiple = static_cast<double>(peak) / static_cast<double>(bytes.size());
    std::printf("%s: %zu bytes, %zu atoms, peak heap %.2f x input (%.0f bytes per atom)\n", f,
                bytes.size(), atoms, multiple, static_cast<double>(peak) / atoms);
    EXPECT_LT(multiple, 1.5) << f;  // measured 1.18 (PDB) and 1.08 (mmCIF)
  }
  // CML: tinyxml2's document of the whole file, about 7.5 times the text (every element
  // and attribute a node of its own); a streaming reader would need far less.
  Molecule one = load_file(data_dir("pdb") + "/1AON.pdb.gz");
  std::string cml = write_cml(one);
  size_t peak = peak_of([&] { read_cml(cml, "1aon.cml"); });
  double multiple = static_cast<double>(peak) / static_cast<double>(cml.size());
  std::printf("1AON as CML: %zu bytes, peak heap %.2f x input\n", cml.size(), multiple);
  EXPECT_LT(multiple, 8.0);
}

}  // namespace
}  // namespace sx3d::chem::test
