// libFuzzer target: arbitrary bytes read as a PDB file (read_pdb + perceive_bonds), their
// secondary structure, then build_cartoon (render/cartoon.h). ParseError and Error are the
// expected answers to bad input; the cartoon of whatever was read must be a bounded, valid
// mesh: whole triangles, indices in range, each triangle one atom's, finite positions, no
// more vertices than the bound, a bounded skipped list. Anything else is a bug.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>
#include <vector>

#include "base/error.h"
#include "chem/molecule.h"
#include "chem/secondary.h"
#include "render/cartoon.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view bytes(reinterpret_cast<const char*>(data), size);
  sx3d::chem::Molecule mol;
  try {
    sx3d::chem::ReadOptions options;
    options.all_altlocs = size % 2 == 1;  // two CAs in a residue, too
    options.model = size % 3 == 0 ? sx3d::chem::kAllModels : sx3d::chem::kFirstModel;
    mol = sx3d::chem::read_pdb(bytes, "fuzz.pdb", options);
    sx3d::chem::perceive_bonds(mol);
  } catch (const sx3d::ParseError&) {
    return 0;
  } catch (const sx3d::Error&) {
    return 0;
  }
  std::vector<sx3d::chem::Secondary> ss = sx3d::chem::secondary_structure(mol);
  if (size % 5 == 0) ss.resize(ss.size() / 2);  // fewer entries than residues
  sx3d::render::CartoonOptions options = sx3d::render::cartoon_detail(mol);
  options.segments_per_residue = int(size % 11) - 1;  // odd, zero and negative too
  options.sides = int(size % 7) + 1;
  options.max_vertices = size % 4 == 0 ? 2000 : 200'000;
  sx3d::render::TriangleMesh mesh = sx3d::render::build_cartoon(mol, ss, options);
  if (mesh.vertices.size() > options.max_vertices) std::abort();
  if (mesh.indices.size() % 3 != 0) std::abort();
  if (mesh.skipped.size() > sx3d::render::kMaxSkippedLines + 2) std::abort();
  for (uint32_t i : mesh.indices)
    if (i >= mesh.vertices.size()) std::abort();
  for (size_t t = 0; t < mesh.indices.size(); t += 3) {
    uint32_t atom = mesh.vertices[mesh.indices[t]].atom;
    if (mesh.vertices[mesh.indices[t + 1]].atom != atom ||
        mesh.vertices[mesh.indices[t + 2]].atom != atom)
      std::abort();
  }
  for (const sx3d::render::MeshVertex& v : mesh.vertices)
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z) ||
        v.atom >= mol.atoms.size())
      std::abort();
  return 0;
}
