// The cartoon of a molecule's polymers as one triangle mesh (triangle_mesh.h): a smooth
// spline through the CA atoms of each protein chain and the P atoms of each nucleic-acid
// chain, swept with a cross-section that follows the secondary structure (helices as
// elliptical ribbons, strands as flat arrows, coil as round tubes), and for nucleic acids a
// slab from the backbone to each base.
//
// What each vertex stands for. The mesh is cut into one piece per residue: a residue owns
// the stretch of the spline from halfway to its previous residue to halfway to its next one
// (the nearest residue along the spline), and every vertex and triangle of that stretch, and
// of its base slab, names the residue's guide atom: its CA (proteins), its P, or C4' / C3'
// where P is missing (the 5' end). So picking a vertex picks the residue, and hiding or
// colouring that one atom hides or colours its whole part of the cartoon, with a sharp edge
// between residues; no triangle joins two residues. Texture coordinates: u runs along the
// chain from 0 to 1 per residue, 0.5 at the guide atom (the first residue of a segment starts
// at 0.5, the last ends there); v runs once around the cross-section, from one edge of the
// ribbon's width (the C=O's line; 0 and 1 there, 0.5 at the other edge). Base slabs run u
// from 0 at the backbone to 1 at the base, v across each face.
//
// What is drawn: the first model only, amino acids and nucleotides (residue kinds, so
// perceive_bonds must have run, as load_molecule does), and residues of another kind with a
// carbon named CA in a chain that has amino acids (modified residues), as coil; the first
// atom of a name counts when a residue has alternate locations, and a second residue of the
// same number and insertion code (microheterogeneity) is left out. A strand of one residue
// (an isolated bridge) is drawn as coil. A chain is cut into
// segments where a residue has no guide atom or the guide atoms of consecutive residues are
// farther apart than kMaxProteinStep / kMaxNucleicStep; a triangle never crosses a cut, and
// each segment's ends are closed with a flat cap. What was not drawn is listed in
// TriangleMesh::skipped, one line per run of residues ("chain B 45-47: no CA"), at most
// kMaxSkippedLines of them, then one that counts the rest, and one for the models not drawn;
// ligands, ions and waters are the atoms' to draw and are not listed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "chem/molecule.h"
#include "chem/secondary.h"
#include "render/triangle_mesh.h"

namespace sx3d::render {

// The cross-sections, in Angstrom, in one place. Half-widths are along the ribbon's width
// (the C=O direction), half-thicknesses across it.
inline constexpr float kHelixHalfWidth = 1.2f;       // 2.4 A wide ribbon
inline constexpr float kHelixHalfThickness = 0.35f;  // elliptical
inline constexpr float kStrandHalfWidth = 1.0f;      // 2 A wide, flat
inline constexpr float kStrandHalfThickness = 0.3f;
inline constexpr float kArrowHalfWidth = 1.6f;     // the arrowhead's base, over the last residue
inline constexpr float kCoilRadius = 0.3f;         // coil and turns, round
inline constexpr float kNucleicRadius = 0.5f;      // the nucleic-acid backbone tube
inline constexpr float kBaseHalfWidth = 0.6f;      // base slab, in the base's plane
inline constexpr float kBaseHalfThickness = 0.2f;  // base slab, across the base's plane
// Farther than this between consecutive guide atoms is a break in the chain. CA-CA is 3.8 A
// (2.9 for a cis peptide), and poorly refined files stretch it (4HHB B78-B80: 4.23 A), while
// one residue missing leaves at least about 4.9 A; P-P is 5.5 to 7.5 A, C4'-P shorter.
inline constexpr float kMaxProteinStep = 4.5f;
inline constexpr float kMaxNucleicStep = 8.0f;
// TriangleMesh::skipped holds at most this many lines, then one that counts the rest.
inline constexpr size_t kMaxSkippedLines = 20;

struct CartoonOptions {
  // Rings per residue along the spline; rounded up to an even number of at least 2 (a
  // residue's piece ends halfway to the next, on a ring).
  int segments_per_residue = 8;
  // Vertices around the cross-section (3 to 64); one more closes the seam with v = 1.
  int sides = 16;
  // Hard bound on the mesh: when a segment would take the mesh past this many vertices it is
  // left out with the rest, and skipped says so. The default, 8M vertices, is 192 MB of
  // vertices and at most 160 MB of indices (3.4 to 5 per vertex).
  size_t max_vertices = 8u << 20;
};

// Vertices a residue costs at a detail, for a budget (its tube's rings; a nucleotide's slab
// adds 24, an arrowhead's back two rings, a segment's caps two): (segments_per_residue + 1)
// * (sides + 1).
size_t cartoon_vertices_per_residue(const CartoonOptions& options);

// The finest detail, from 8 rings x 16 sides down to 2 x 4, whose tubes for `residues`
// residues fit in kDetailVertexBudget vertices (the coarsest when none does). The budget is
// what the GPU draws every frame, and the one a machine without a GPU (SwiftShader) can turn:
// at 3M vertices, 1AON x 2 (16k residues, 8 x 16) drew 0.51 fps and its first frame took
// 4.5 s, where Mol*'s cartoon drew 1.26 fps (tests/browser/bench, Dec 2026). At 600k: 4HHB
// (574 residues) keeps 8 x 16, 1AON (8k) gets 4 x 8 (45 a residue, 360k vertices), 1AON x 2
// gets 4 x 6, and a million atoms (1AON x 17, 136k residues) 2 x 4, 15 a residue: 2.0M
// vertices, the coarsest.
inline constexpr size_t kDetailVertexBudget = 600'000;
CartoonOptions cartoon_detail(size_t residues);
// The same for mol's amino acids and nucleotides of the first model (what is drawn; waters
// and ligands do not count).
CartoonOptions cartoon_detail(const chem::Molecule& mol);

// The cartoon of mol's first model; ss holds one entry per residue of mol (as
// chem::secondary_structure returns it); residues past its end are drawn as coil.
TriangleMesh build_cartoon(const chem::Molecule& mol, std::span<const chem::Secondary> ss,
                           const CartoonOptions& options);

}  // namespace sx3d::render
