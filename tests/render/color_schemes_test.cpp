// Colour schemes (render/color_schemes.h) on real files: what each scheme gives an atom,
// checked against the file's own fields (chain names, B-factors, HELIX records).
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>

#include "base/io.h"
#include "chem/molecule.h"
#include "chem/secondary.h"
#include "render/color_schemes.h"

namespace sx3d::render {
namespace {

chem::Molecule load(const std::string& name) {
  std::string bytes = read_input(std::string(SHADERX3D_DATA_DIR) + "/pdb/" + name);
  return chem::load_molecule(bytes, name);
}

TEST(ColorSchemes, EveryNameFindsItsScheme) {
  for (const ColorSchemeInfo& s : kColorSchemes) {
    EXPECT_EQ(find_color_scheme(s.name), s.scheme);
    EXPECT_STREQ(color_scheme_name(s.scheme), s.name);
  }
  EXPECT_FALSE(find_color_scheme("plaid"));
}

TEST(ColorSchemes, ElementLeavesTheClassColour) {
  chem::Molecule mol = load("1CRN.pdb");
  for (uint32_t c : scheme_colors(mol, ColorScheme::kElement)) EXPECT_EQ(c, 0u);
}

TEST(ColorSchemes, ChainGivesOneColourPerChainName) {
  chem::Molecule mol = load("4HHB.pdb");  // chains A B C D, waters and hemes in them
  std::vector<uint32_t> colors = scheme_colors(mol, ColorScheme::kChain);
  ASSERT_EQ(colors.size(), mol.atoms.size());
  std::map<std::string, std::set<uint32_t>> by_chain;
  for (size_t i = 0; i < mol.atoms.size(); ++i)
    by_chain[mol.chain_of(mol.atoms[i]).name].insert(colors[i]);
  ASSERT_EQ(by_chain.size(), 4u);
  std::set<uint32_t> distinct;
  for (const auto& [name, set] : by_chain) {
    EXPECT_EQ(set.size(), 1u) << name;
    distinct.insert(*set.begin());
    EXPECT_EQ(*set.begin() >> 24, 255u);
  }
  EXPECT_EQ(distinct.size(), 4u);
}

TEST(ColorSchemes, BFactorRunsFromBlueToRed) {
  chem::Molecule mol = load("1CRN.pdb");
  std::vector<uint32_t> colors = scheme_colors(mol, ColorScheme::kBFactor);
  size_t lo = 0, hi = 0;
  for (size_t i = 0; i < mol.atoms.size(); ++i) {
    if (mol.atoms[i].b_iso < mol.atoms[lo].b_iso) lo = i;
    if (mol.atoms[i].b_iso > mol.atoms[hi].b_iso) hi = i;
  }
  auto red = [](uint32_t c) { return int(c & 0xff); };
  auto blue = [](uint32_t c) { return int(c >> 16 & 0xff); };
  EXPECT_GT(blue(colors[lo]), 200);
  EXPECT_LT(red(colors[lo]), 80);
  EXPECT_GT(red(colors[hi]), 200);
  EXPECT_LT(blue(colors[hi]), 80);
  // Monotonic: a higher B-factor is never bluer (blue minus red, which runs from about 0.7
  // through 0 at white to -0.7).
  auto blueness = [&](uint32_t c) { return blue(c) - red(c); };
  for (size_t i = 0; i < mol.atoms.size(); ++i)
    for (size_t j = 0; j < mol.atoms.size(); j += 37)
      if (mol.atoms[i].b_iso < mol.atoms[j].b_iso) {
        EXPECT_GE(blueness(colors[i]) + 1, blueness(colors[j]));  // bytes round
      }
}

TEST(ColorSchemes, SecondaryFollowsTheHelixRecords) {
  chem::Molecule mol = load("1CRN.pdb");
  std::vector<chem::Secondary> ss = chem::secondary_structure(mol);
  std::vector<uint32_t> colors = scheme_colors(mol, ColorScheme::kSecondary, ss);
  std::set<uint32_t> helix, strand, other;
  for (size_t r = 0; r < mol.residues.size(); ++r) {
    auto& set = chem::is_helix(ss[r]) ? helix : chem::is_strand(ss[r]) ? strand : other;
    for (uint32_t a = mol.residues[r].atom_begin; a < mol.residues[r].atom_end; ++a)
      set.insert(colors[a]);
  }
  ASSERT_EQ(helix.size(), 1u);
  ASSERT_EQ(strand.size(), 1u);
  EXPECT_NE(*helix.begin(), *strand.begin());
  EXPECT_EQ(other.count(*helix.begin()), 0u);
}

TEST(ColorSchemes, RainbowGoesFromBlueAtTheFirstResidueToRedAtTheLast) {
  chem::Molecule mol = load("1CRN.pdb");
  std::vector<uint32_t> colors = scheme_colors(mol, ColorScheme::kRainbow);
  uint32_t first = colors[mol.residues.front().atom_begin];
  uint32_t last = colors[mol.residues.back().atom_begin];
  EXPECT_EQ(first, pack_rgba(0, 0, 1));
  EXPECT_EQ(last, pack_rgba(1, 0, 0));
}

TEST(ColorSchemes, ColoursAsPeopleTypeThem) {
  EXPECT_EQ(parse_color("#ff0000"), pack_rgba(1, 0, 0));
  EXPECT_EQ(parse_color("#0f0"), pack_rgba(0, 1, 0));
  EXPECT_EQ(parse_color("#00F"), pack_rgba(0, 0, 1));
  EXPECT_TRUE(parse_color("orange"));
  EXPECT_FALSE(parse_color("#ff00"));
  EXPECT_FALSE(parse_color("#gg0000"));
  EXPECT_FALSE(parse_color("chartreuse"));
  EXPECT_FALSE(parse_color(""));
}

}  // namespace
}  // namespace sx3d::render
