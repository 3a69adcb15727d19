// What a style draws besides atoms and bonds (chem::StyleParams::mesh): the cartoon of the
// polymers (cartoon.h) or their molecular surface, one per chain (molecular_surface.h), and
// which atoms that mesh stands for. Those get AtomRecord::kInMesh: no impostor, no CPU pick,
// no occlusion; the rest (ligands, ions, waters) stay atoms. Built in the core so that the
// page, the CLI's export and the tests draw the same thing.
#pragma once

#include <span>
#include <vector>

#include "chem/molecule.h"
#include "chem/secondary.h"
#include "chem/style.h"
#include "render/molecule_geometry.h"
#include "render/triangle_mesh.h"

namespace sx3d::render {

struct Representation {
  chem::MeshKind kind = chem::MeshKind::kNone;
  TriangleMesh mesh;
  std::vector<uint32_t> mesh_atoms;  // ascending: the atoms the mesh stands for
};

// The mesh of `kind` for mol's first model. ss: per residue (chem::secondary_structure),
// used by the cartoon. The cartoon stands for every atom of each residue it draws (Mol*'s and
// NGL's cartoon shows no side chains); the surface wraps each chain's amino acids and
// nucleotides and stands for them.
Representation build_representation(const chem::Molecule& mol, chem::MeshKind kind,
                                    std::span<const chem::Secondary> ss);

// Sets kInMesh on exactly the representation's atoms (clears it on all others).
void mark_mesh_atoms(std::vector<AtomRecord>& atoms, const Representation& r);

// The default style of a file, as Mol* and NGL open one: a cartoon when its polymers hold
// more than kCartoonAtoms atoms (a small peptide such as crambin stays ball-and-stick).
inline constexpr size_t kCartoonAtoms = 500;
chem::Style default_style(const chem::Molecule& mol);

}  // namespace sx3d::render
