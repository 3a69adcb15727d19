// The molecular surface of a set of atoms (one chain, a selection), as a triangle mesh
// (triangle_mesh.h) for the renderer and the X3D export.
//
// Two surfaces, one pipeline (clusters -> grid -> field -> marching cubes -> welded mesh):
//
// - SurfaceKind::Ses, the solvent-excluded surface (Richards 1977; what PyMOL, Chimera, MSMS
//   and Mol*'s "molecular surface" draw): where a probe of 1.4 A rolling over the van der Waals
//   spheres cannot reach. At a grid point inside the solvent-accessible spheres (radius
//   r + probe) the field is D - probe, D its distance to their outside; the surface is
//   D = probe. D is computed, not propagated over the grid: the nearest outside point is either
//   on a sphere's exposed patch (the point's radial projection, when no neighbour's sphere
//   covers it: a cap test per neighbour), or on an arc where two spheres meet and no third
//   covers them (found analytically per neighbour pair, sampled every h, each sample lowering D
//   over the points within its reach). So convex patches are exact spheres and re-entrant ones
//   exact up to the arc sampling (h^2 / (8 probe): 0.02 A at 0.5 A), where a distance
//   transform propagated over the grid (EDTSurf, NGL's "edt") is off by up to half a cell
//   wherever the surface is re-entrant. Checked against an independent ray-cast distance
//   (tests): 1CRN's vertices at 0.5 A are the probe radius from the accessible spheres' outside
//   to 0.006 A on average, 99% within 0.022 A; the worst, 0.076 A, are where two re-entrant
//   patches meet in a crease that marching cubes cuts.
// - SurfaceKind::Gaussian: the isosurface 1 of sum_i exp(B (1 - d_i^2 / r_i^2)) (Blinn's
//   blobby molecule, the kind of sum of per-atom Gaussians Mol* and NGL contour), in which a
//   single atom is its van der Waals sphere. No neighbour work: about a third of the SES's cost at
//   one spacing, so it is the surface of big assemblies.
//
// Marching cubes, because its vertices lie on the field's own crossings (the SES's error above)
// and its welded edges make closure a property of the table; the table is derived (below), not
// typed. Dual methods (surface nets) place vertices inside cells, off the surface by up to a
// cell on the SES's creases, and can join two sheets at one vertex.
//
// Measured (bench_surface; g++ -O3, one core of a 2.1 GHz EPYC VM that was shared with other
// builds: a loop of sqrt, compare and store takes 2.7 ns there; CPU time, memory reused):
//   1CRN, 327 atoms, SES at 0.5 A (default):       19.6 ms   13,760 vertices  27,512 triangles
//                                                            0.66 MB
//   1CRN, Gaussian at 0.5 A:                        7.2 ms   16,044 vertices  0.77 MB
//   1AON, 58,870 atoms, Gaussian at 1.08 A
//     (default), whole:                             260 ms   557,558 vertices 26.9 MB
//     (441 ms in fresh memory, see SurfaceScratch)
//     chain by chain (35 calls):                    253 ms   578,866 vertices 27.9 MB
//   1AON, SES at 1.0 A, whole:                     1789 ms   531,056 vertices 25.5 MB
//   1,000,790 atoms (17 x 1AON), 595 chains, Gaussian
//     at 2.79 A (default for the scene):            617 ms   1.25M vertices   60.6 MB
//     at 2.0 A:                                    1230 ms   2.65M vertices   128 MB
// Grid memory is 12 bytes a point; the largest build above, 1AON SES at 1 A, holds 4.8M points
// (58 MB). B = 1.5 (Mol*'s default smoothness) gives 1CRN at 0.4 A a Gaussian volume 5% over
// its SES and an area 16% over; B = 1.0 matches the area but is 23% fuller.
//
// The mesh: one vertex per crossed grid edge (welded, so the mesh is closed and every edge is
// in exactly two triangles, once each way), triangles counter-clockwise seen from outside,
// unit outward normals (the SES's from the distance's own source: away from the atom on a
// patch, towards the probe on a re-entrant patch; the Gaussian's from the field's gradient),
// and each vertex's atom the wrapped atom whose van der Waals sphere is nearest to it
// (smallest |p - c| - r, exact: a hint from the grid bounds the search, then every atom that
// could be nearer is looked at). u and v are 0: a shader textures a surface by position
// (triplanar); there is no parameterisation worth storing.
//
// Bounds: atoms are split into clusters that cannot touch (each gets its own grid, so two atoms
// 1e6 A apart cost two small grids), grid points summed over clusters are capped
// (SurfaceOptions::max_grid_points), and when the cap would be passed the spacing is coarsened
// until it holds, said in TriangleMesh::skipped. An atom with more than 512 neighbours (no
// molecule has 150) shapes the SES with its first 512 only, also said.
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
  // Gaussian: B in exp(B (1 - d^2/r^2)); smaller is smoother and fatter. 1.5, Mol*'s default
  // "smoothness", gives 1CRN 5% more volume than its SES and 16% more area (1.0: the same area,
  // 23% more volume).
  float blobbiness = 1.5f;
  // Cap on grid points summed over clusters (12 bytes each: 8M points is 100 MB); past it the
  // spacing is coarsened, and skipped says so.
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

// The memory a build works in: the grid (12 bytes a point), per-atom lists and the mesh as it
// grows. Builds that share one reuse its pages instead of asking the system for fresh ones,
// which it must fault in and zero: 1AON rebuilt whole takes 257 ms with one, 441 ms without
// (the grid's first touch). Chain after chain, malloc already hands back the last chain's
// memory (253 ms either way for 1AON's 35). It keeps what the largest build needed until it
// is destroyed.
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

// The spacing for wrapping atom_count atoms, chosen so that time and memory stay bounded as the
// count grows: the finest (SES 0.5 A, Gaussian 0.6 A) up to 2,000 / 10,000 atoms, then growing
// as the cube root of the count, at most 4 A (1AON 1.08 A, a million atoms 2.79 A, Gaussian).
// A caller that builds one surface per chain passes the total over all chains, so that the
// whole scene costs what one build of that many atoms would.
float surface_spacing(size_t atom_count, SurfaceKind kind = SurfaceKind::Ses);

// The options for a scene of total_atoms wrapped atoms: the SES up to 5,000 atoms (4HHB with
// its waters), the Gaussian surface past that, each at surface_spacing(total_atoms).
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
