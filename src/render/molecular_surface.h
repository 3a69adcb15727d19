// The molecular surface of a set of atoms (one chain, a selection), as a triangle mesh
// (triangle_mesh.h) for the renderer and the X3D export.
//
// Two surfaces, one pipeline (grid -> field -> marching cubes -> welded mesh):
//
// - SurfaceKind::Ses, the solvent-excluded surface (Richards 1977; what PyMOL, Chimera, MSMS and
//   Mol*'s "molecular surface" draw): where a probe of 1.4 A rolling over the van der Waals
//   spheres cannot reach. The field at a grid point inside the solvent-accessible spheres
//   (radius r + probe) is its distance D to their outside, minus the probe: the surface is
//   D = probe. D is computed, not propagated over the grid: a point's distance to the spheres'
//   union boundary is either to a sphere's own exposed patch (radius minus depth, when the
//   point's radial projection onto that sphere lies in no neighbour: a spherical cap test per
//   neighbour), or to an arc where two spheres meet and no third covers it (computed
//   analytically per neighbour pair, sampled, each sample splatted over the points within the
//   probe radius). So the convex patches are exact spheres and the re-entrant patches exact
//   up to the arc sampling (error spacing^2 / (8 probe), 0.02 A at 0.5 A spacing); a
//   grid-propagated distance transform (EDTSurf, NGL's "edt") is off by up to half a cell
//   wherever the surface is re-entrant.
// - SurfaceKind::Gaussian: the isosurface 1 of sum_i exp(B (1 - d_i^2 / r_i^2)) (Blinn's blobby
//   molecule; Mol*'s and NGL's Gaussian surface are the same function), a single atom gives its
//   van der Waals sphere exactly. No neighbour work at all, so it is the coarse surface for
//   big assemblies.
//
// Measured (bench_surface, g++ -O3, one core; see the bench for the table): 1CRN SES at 0.5 A
// in about 10 ms, its Gaussian in 3 ms; the Gaussian needs B = 1.5 to come within a few
// percent of the SES area on 1CRN (see SurfaceOptions::blobbiness).
//
// The mesh: one vertex per crossed grid edge (welded by edge, so it is closed and every edge
// lies in exactly two triangles: the cube table is derived from a per-face rule that both
// cubes sharing a face apply alike, marching_cubes_case below), triangles counter-clockwise
// seen from outside, unit normals from the field's gradient pointing outward, and each
// vertex's atom the wrapped atom whose van der Waals sphere is nearest (smallest |p - c| - r,
// exact: a grid hint, then every atom that could be closer). u and v are 0: a shader textures
// a surface by position (triplanar), there is no parameterisation worth storing.
//
// Bounds: the atoms are split into clusters that cannot touch (each gets its own grid, so two
// atoms 1e6 A apart cost two small grids), the grid points summed over clusters are capped
// (SurfaceOptions::max_grid_points, 12 bytes each), and when the cap would be passed the
// spacing is coarsened until it holds, said in TriangleMesh::skipped.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>

#include "chem/molecule.h"
#include "render/triangle_mesh.h"

namespace sx3d::render {

enum class SurfaceKind : uint8_t { Ses, Gaussian };

struct SurfaceOptions {
  SurfaceKind kind = SurfaceKind::Ses;
  float probe_radius = 1.4f;  // Ses: water
  // Grid spacing, Angstrom; 0 picks surface_spacing(the number of atoms wrapped, kind).
  float spacing = 0.0f;
  // Gaussian: B in exp(B (1 - d^2/r^2)); smaller is smoother and fatter. 1.5 is Mol*'s default
  // "smoothness" and measured closest to the SES area of 1CRN (bench_surface).
  float blobbiness = 1.5f;
  // Cap on grid points summed over clusters (12 bytes each: 8M points is 100 MB); past it the
  // spacing is coarsened.
  size_t max_grid_points = size_t(1) << 23;
};

// What a build did, for callers that want more than the mesh (tests, benchmarks, the page's
// status line).
struct SurfaceInfo {
  float spacing = 0;       // the spacing used, after any coarsening
  size_t grid_points = 0;  // summed over clusters
  size_t clusters = 0;     // separately gridded groups of atoms
  size_t atoms = 0;        // atoms wrapped: valid, finite, each once
};

namespace surface_internal {
struct SurfaceWork;
}

// The memory a build works in: the grid (12 bytes a point) and per-atom lists. Builds that
// share one (the chains of a molecule, one after the other) reuse its pages instead of asking
// the system for fresh ones, which it must fault in and zero: measured NN% of the time of
// 1AON's chains. It keeps what the largest build needed until it is destroyed.
class SurfaceScratch {
 public:
  SurfaceScratch();
  ~SurfaceScratch();
  SurfaceScratch(SurfaceScratch&&) noexcept;
  SurfaceScratch& operator=(SurfaceScratch&&) noexcept;
  size_t bytes() const;  // held now
  surface_internal::SurfaceWork& work() { return *work_; }

 private:
  std::unique_ptr<surface_internal::SurfaceWork> work_;
};

// The spacing for wrapping atom_count atoms in one build, chosen so that time and memory stay
// bounded as the count grows (constant work past a few thousand atoms; measured in
// bench_surface). A caller that builds one surface per chain passes the total over all chains.
float surface_spacing(size_t atom_count, SurfaceKind kind = SurfaceKind::Ses);

// The options for a scene of total_atoms wrapped atoms: the SES while it stays fine-grained,
// the Gaussian surface at a coarse spacing for big assemblies.
SurfaceOptions default_surface_options(size_t total_atoms);

// The surface around mol.atoms[i] for each i in atoms (indices past the end, non-finite
// coordinates and repeats are left out and said in skipped). An empty list gives an empty mesh.
TriangleMesh build_surface(const chem::Molecule& mol, std::span<const uint32_t> atoms,
                           const SurfaceOptions& options = {}, SurfaceInfo* info = nullptr,
                           SurfaceScratch* scratch = nullptr);

// Area and signed enclosed volume of a mesh (positive when wound counter-clockwise from
// outside), in A^2 and A^3.
struct MeshMeasures {
  double area = 0;
  double volume = 0;
};
MeshMeasures measure_mesh(const TriangleMesh& mesh);

}  // namespace sx3d::render
