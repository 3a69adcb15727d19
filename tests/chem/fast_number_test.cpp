// The PDB reader's fast fixed-column numbers (builder.h parse_fixed) give exactly
// float(strtod(field)) on every coordinate, occupancy and B-factor of every real file, and
// accept exactly the texts the general parser accepts, with the same value.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <random>

#include "chem/builder.h"
#include "chem_test_util.h"

namespace sx3d::chem::test {
namespace {

// float(strtod(text)), or false when strtod does not take the whole (trimmed) text.
bool reference(std::string_view field, float& out) {
  std::string s(detail::trim(field));
  if (s.empty()) return false;
  char* end = nullptr;
  double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size()) return false;
  out = static_cast<float>(v);
  return true;
}

bool same_bits(float a, float b) {
  return std::memcmp(&a, &b, sizeof a) == 0;  // tells -0 from 0
}

struct Column {
  size_t begin, end;
  const char* what;
};

TEST(FastNumbers, EqualStrtodOnEveryCoordinateOfEveryRealPdbFile) {
  const Column columns[] = {
      {30, 38, "x"}, {38, 46, "y"}, {46, 54, "z"}, {54, 60, "occupancy"}, {60, 66, "B"}};
  std::vector<std::string> files = data_files("pdb");
  ASSERT_FALSE(files.empty());
  size_t checked = 0;
  for (const std::string& f : files) {
    SCOPED_TRACE(f);
    std::string bytes = read_input(f);
    // Every atom of every model and altloc, in file order, to compare the reader's floats.
    ReadOptions everything;
    everything.model = kAllModels;
    everything.all_altlocs = true;
    Molecule mol = read_pdb(bytes, f, everything);
    size_t atom = 0, pos = 0;
    int line_no = 0;
    while (pos < bytes.size()) {
      size_t nl = bytes.find('\n', pos);
      if (nl == std::string::npos) nl = bytes.size();
      std::string_view line(bytes.data() + pos, nl - pos);
      pos = nl + 1;
      ++line_no;
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      if (line.substr(0, 6) != "ATOM  " && line.substr(0, 6) != "HETATM") continue;
      ASSERT_LT(atom, mol.atoms.size()) << "line " << line_no;
      const Atom& a = mol.atoms[atom++];
      const float read[] = {a.x, a.y, a.z, a.occupancy, a.b_iso};
      for (size_t c = 0; c < 5; ++c) {
        if (columns[c].begin >= line.size()) continue;
        std::string_view field = line.substr(columns[c].begin, columns[c].end - columns[c].begin);
        float want;
        if (!reference(field, want)) continue;  // blank optional field
        float fast = -1;
        bool ok =
            c < 3 ? detail::parse_fixed<8, 3>(field, fast) : detail::parse_fixed<6, 2>(field, fast);
        ASSERT_TRUE(ok) << "line " << line_no << " " << columns[c].what << " '" << field << "'";
        ASSERT_TRUE(same_bits(fast, want)) << "line " << line_no << " " << columns[c].what << " '"
                                           << field << "': " << fast << " vs strtod " << want;
        ASSERT_TRUE(same_bits(read[c], want))
            << "read_pdb, line " << line_no << " " << columns[c].what << " '" << field << "'";
        ++checked;
      }
    }
    EXPECT_EQ(atom, mol.atoms.size());
  }
  EXPECT_GT(checked, 100000u);  // 1AON and 1AQ5 alone hold more
}

// Whatever the text, the fast path takes exactly what parse_float takes, with the same bits.
TEST(FastNumbers, AgreeWithTheGeneralParserOnOddTexts) {
  const char* odd[] = {"  -0.000", "   0.000", "  -.5000", "+123.456",  " 1.5e+02", "12345678",
                       "  1.2345", "  12.34 ", " - 1.000", "   -    ",  "--12.345", " 1 2.345",
                       "1234.567", "-999.999", "  12.3a5", "\t  1.000", "     .  ", "9999.999"};
  for (const char* s : odd) {
    SCOPED_TRACE(s);
    float fast = -7, general = -7;
    bool a = detail::parse_fixed<8, 3>(s, fast);
    bool b = detail::parse_float(s, general);
    ASSERT_EQ(a, b);
    if (a) {
      ASSERT_TRUE(same_bits(fast, general)) << fast << " vs " << general;
    }
  }
  // Random fields over the characters that matter.
  std::mt19937 rng(12345);
  const char alphabet[] = " -+.0123456789e";
  for (int n = 0; n < 200000; ++n) {
    char buf[8];
    for (char& c : buf) c = alphabet[rng() % (sizeof alphabet - 1)];
    if (n % 2) buf[4] = '.';  // half of them in the %8.3f shape
    std::string_view s(buf, 8);
    float fast = -7, general = -7;
    bool a = detail::parse_fixed<8, 3>(s, fast);
    bool b = detail::parse_float(s, general);
    ASSERT_EQ(a, b) << "'" << s << "'";
    if (a) {
      ASSERT_TRUE(same_bits(fast, general)) << "'" << s << "'";
    }
  }
}

TEST(FastNumbers, FixedIntegersAgreeWithTheGeneralParser) {
  std::mt19937 rng(777);
  const char alphabet[] = " -+0123456789A";
  for (int n = 0; n < 100000; ++n) {
    char buf[5];
    for (char& c : buf) c = alphabet[rng() % (sizeof alphabet - 1)];
    std::string_view s(buf, 5);
    int fast = -7, general = -7;
    bool a = detail::parse_fixed_int(s, fast);
    bool b = detail::parse_int(s, general);
    // The fast one may decline ('+', hybrid-36) but never accepts what parse_int refuses.
    if (a) {
      ASSERT_TRUE(b) << "'" << s << "'";
      ASSERT_EQ(fast, general) << "'" << s << "'";
    } else if (b) {
      ASSERT_NE(detail::trim(s).find('+'), std::string_view::npos) << "'" << s << "'";
    }
  }
}

}  // namespace
}  // namespace sx3d::chem::test
