// Undo and redo (chem/edit_history.h): after every undo the whole molecule equals, field by
// field and byte by byte, the molecule before that edit; after every redo, the molecule
// after it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "base/error.h"
#include "chem/edit_history.h"
#include "chem/selection.h"
#include "chem_test_util.h"

namespace sx3d::chem::test {
namespace {

template <class T>
::testing::AssertionResult same_bytes(const char* what, const std::vector<T>& a,
                                      const std::vector<T>& b) {
  if (a.size() != b.size())
    return ::testing::AssertionFailure() << what << ": " << a.size() << " vs " << b.size();
  if (!a.empty() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) != 0) {
    size_t i = 0;
    while (std::memcmp(&a[i], &b[i], sizeof(T)) == 0) ++i;
    return ::testing::AssertionFailure() << what << " differ first at " << i;
  }
  return ::testing::AssertionSuccess();
}

void expect_identical(const Molecule& got, const Molecule& want) {
  EXPECT_TRUE(same_bytes("atoms", got.atoms, want.atoms));
  EXPECT_TRUE(same_bytes("bonds", got.bonds, want.bonds));
  EXPECT_TRUE(same_bytes("residues", got.residues, want.residues));
  EXPECT_TRUE(same_bytes("chains", got.chains, want.chains));
  EXPECT_TRUE(same_bytes("models", got.models, want.models));
  EXPECT_TRUE(same_bytes("kept", got.kept, want.kept));
  EXPECT_TRUE(same_bytes("component bonds", got.component_bonds, want.component_bonds));
  EXPECT_TRUE(same_bytes("atom lines", got.atom_lines, want.atom_lines));
  EXPECT_TRUE(same_bytes("deleted lines", got.deleted_lines, want.deleted_lines));
  EXPECT_EQ(std::memcmp(&got.cell, &want.cell, sizeof(Cell)), 0);
  EXPECT_EQ(got.kept_text, want.kept_text);
  EXPECT_EQ(got.source, want.source);
  EXPECT_EQ(got.name, want.name);
  EXPECT_EQ(got.title, want.title);
  EXPECT_EQ(got.id_code, want.id_code);
  EXPECT_EQ(got.warnings, want.warnings);
  EXPECT_EQ(got.format, want.format);
  EXPECT_EQ(got.models_in_file, want.models_in_file);
}

uint32_t one(const Molecule& mol, const std::string& query) {
  std::vector<uint32_t> a = select_atoms(mol, query);
  EXPECT_EQ(a.size(), 1u) << query;
  return a.empty() ? 0 : a[0];
}

TEST(EditHistory, UndoRestoresEveryByteAndRedoRepeatsEveryEdit) {
  ReadOptions options;
  options.keep_source = true;
  Molecule mol = load_file(data_dir("pdb") + "/4HHB.pdb", options);
  EditHistory history;
  std::vector<Molecule> states{mol};
  auto step = [&](Edit e) {
    apply(mol, history, std::move(e));
    states.push_back(mol);
  };
  step(move_edit({0, 1, 0}, {{1, 2, 3}, {-4.5f, 5, 6}, {7, 8, 9}}));  // atom 0 twice
  step(add_atom_edit(kOxygen, {10, 11, 12}, 5u));
  step(fragment_edit("methyl", one(mol, "chain A and resi 2 and name CB")));
  step(record_edit("colour", "{\"chain A\": \"element\"}", "{\"chain A\": \"red\"}"));
  step(delete_edit(select_atoms(mol, "water")));
  step(fragment_edit("ALA", one(mol, "chain D and resi 146 and name C")));
  step(delete_edit(select_atoms(mol, "chain A and (resname HEM or resi 1-3)")));
  step(fragment_edit("water", one(mol, "chain B and resi 1 and name O")));
  step(move_edit({uint32_t(mol.atoms.size() - 1)}, {{0.5f, 0.25f, 0.125f}}));
  step(fragment_edit("phenyl", one(mol, "chain C and resi 5 and name CB")));
  step(fragment_edit("GLY", one(mol, "chain A and resi 50 and name C")));  // inserted: 50A
  ASSERT_EQ(history.done.size(), 11u);

  for (size_t i = states.size() - 1; i > 0; --i) {
    SCOPED_TRACE("undo to state " + std::to_string(i - 1));
    const Edit* e = undo(mol, history);
    ASSERT_NE(e, nullptr);
    expect_identical(mol, states[i - 1]);
    if (i == 4) {
      EXPECT_EQ(e->kind, EditKind::Record);
      EXPECT_EQ(e->tag, "colour");
      EXPECT_EQ(e->before, "{\"chain A\": \"element\"}");
    }
  }
  EXPECT_EQ(undo(mol, history), nullptr);
  for (size_t i = 1; i < states.size(); ++i) {
    SCOPED_TRACE("redo to state " + std::to_string(i));
    ASSERT_NE(redo(mol, history), nullptr);
    expect_identical(mol, states[i]);
  }
  EXPECT_EQ(redo(mol, history), nullptr);
}

TEST(EditHistory, ANewEditClearsRedoAndAFailedOneRecordsNothing) {
  Molecule mol = load_file(data_dir("pdb") + "/1CRN.pdb");
  const Molecule start = mol;
  EditHistory history;
  apply(mol, history, delete_edit({10, 11}));
  apply(mol, history, move_edit({3}, {{0, 0, 0}}));
  undo(mol, history);
  ASSERT_EQ(history.undone.size(), 1u);
  apply(mol, history, fragment_edit("hydroxyl", 4));
  EXPECT_TRUE(history.undone.empty());
  const Molecule now = mol;
  EXPECT_THROW(apply(mol, history, move_edit({400}, {{0, 0, 0}})), Error);
  EXPECT_THROW(apply(mol, history, move_edit({1, 2}, {{0, 0, 0}})), Error);
  EXPECT_THROW(apply(mol, history, move_edit({1}, {{0, NAN, 0}})), Error);
  EXPECT_THROW(apply(mol, history, fragment_edit("ethyl", 4)), Error);
  EXPECT_THROW(apply(mol, history, delete_edit({1, 999})), Error);
  EXPECT_THROW(apply(mol, history, add_atom_edit(kCarbon, {0, 0, 0}, 999u)), Error);
  EXPECT_EQ(history.done.size(), 2u);
  expect_identical(mol, now);
  undo(mol, history);
  undo(mol, history);
  expect_identical(mol, start);
}

}  // namespace
}  // namespace sx3d::chem::test
