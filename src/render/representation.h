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
#include "render/element_shading.h"
#include "render/molecule_geometry.h"
#include "render/triangle_mesh.h"
#include "x3d/molecule_scene.h"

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

// The export's mesh (x3d::MeshShape) of a representation: each vertex takes its atom's colour
// as the page draws it, colors[atom] (color_schemes.h) when given and not 0, else its element
// class's baseColor in `shading`; opacity as drawn.
x3d::MeshShape export_mesh(const chem::Molecule& mol, const Representation& r,
                           std::span<const uint32_t> colors, const ShadingTable& shading,
                           float opacity = 1.0f);
// mol without the atoms the representation stands for (and their bonds): what the export
// writes as atoms beside the mesh.
chem::Molecule atoms_beside_mesh(const chem::Molecule& mol, const Representation& r);

// The X3D scene of mol in options.style (x3d::molecule_scene), for a mesh style with the mesh
// and without the atoms it stands for: what the page's download and `shaderx3d convert
// --style cartoon` write. built: the representation already made (the page's), or null to
// build it. colors: per atom as drawn; empty gives a cartoon its default, by chain.
x3d::Scene representation_scene(const chem::Molecule& mol, x3d::MoleculeSceneOptions options,
                                std::span<const uint32_t> colors, const ShadingTable& shading,
                                float opacity = 1.0f, const Representation* built = nullptr);

// Sets kInMesh on exactly the representation's atoms (clears it on all others).
void mark_mesh_atoms(std::vector<AtomRecord>& atoms, const Representation& r);

// The default style of a file, as Mol* and NGL open one: a cartoon when its polymers hold
// more than kCartoonAtoms atoms (a small peptide such as crambin stays ball-and-stick).
inline constexpr size_t kCartoonAtoms = 500;
chem::Style default_style(const chem::Molecule& mol);

}  // namespace sx3d::render
