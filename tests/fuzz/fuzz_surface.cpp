// libFuzzer target: arbitrary bytes read as a PDB file (read_pdb), then build_surface
// (render/molecular_surface.h) over every atom, the SES or the Gaussian surface at a spacing
// picked from the size. ParseError and Error are the expected answers to bad input; the surface
// of whatever was read must be a closed, consistently wound mesh (every directed edge once,
// its reverse once), with indices in range, vertices inside the atoms' box grown by their
// reach, unit normals, atoms among those wrapped, and a grid within its cap. Anything else is
// a bug.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <numeric>
#include <string_view>
#include <vector>

#include "base/error.h"
#include "chem/elements.h"
#include "chem/molecule.h"
#include "render/molecular_surface.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view bytes(reinterpret_cast<const char*>(data), size);
  sx3d::chem::Molecule mol;
  try {
    sx3d::chem::ReadOptions options;
    options.all_altlocs = size % 2 == 1;  // coincident atoms, too
    mol = sx3d::chem::read_pdb(bytes, "fuzz.pdb", options);
  } catch (const sx3d::ParseError&) {
    return 0;
  } catch (const sx3d::Error&) {
    return 0;
  }
  sx3d::render::SurfaceOptions options;
  options.kind =
      size % 3 == 0 ? sx3d::render::SurfaceKind::Gaussian : sx3d::render::SurfaceKind::Ses;
  options.spacing = 0.4f + 0.2f * float(size % 9);
  options.probe_radius = size % 5 == 0 ? 0.0f : 1.4f;
  options.max_grid_points = size_t(1) << 19;  // keeps a run short; a cap to hold, too
  std::vector<uint32_t> atoms(mol.atoms.size());
  std::iota(atoms.begin(), atoms.end(), 0u);
  if (size % 4 == 0 && !atoms.empty()) atoms.push_back(atoms[0]);  // a repeat
  sx3d::render::SurfaceInfo info;
  sx3d::render::TriangleMesh mesh = sx3d::render::build_surface(mol, atoms, options, &info);

  if (info.grid_points > options.max_grid_points) std::abort();
  if (mesh.indices.size() % 3 != 0) std::abort();
  float lo[3] = {1e30f, 1e30f, 1e30f}, hi[3] = {-1e30f, -1e30f, -1e30f}, r_max = 0;
  for (const sx3d::chem::Atom& a : mol.atoms) {
    float p[3] = {a.x, a.y, a.z};
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
    r_max = std::max(r_max, sx3d::chem::element_info(a.element).vdw_radius);
  }
  // No surface point lies farther from the atoms than the largest reach (a Gaussian term's
  // cutoff is 2.37 van der Waals radii) plus a cell.
  const float reach = 2.4f * r_max + 2.0f * info.spacing;
  for (const sx3d::render::MeshVertex& v : mesh.vertices) {
    float p[3] = {v.x, v.y, v.z};
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(p[k]) || p[k] < lo[k] - reach || p[k] > hi[k] + reach) std::abort();
    if (v.atom >= mol.atoms.size()) std::abort();
    float n = glm::length(sx3d::render::unpack_normal(v.normal));
    if (!(std::abs(n - 1.0f) < 1e-3f)) std::abort();
  }
  std::vector<uint64_t> edges;
  for (size_t t = 0; t < mesh.indices.size(); t += 3) {
    for (int k = 0; k < 3; ++k) {
      uint64_t a = mesh.indices[t + k], b = mesh.indices[t + (k + 1) % 3];
      if (a >= mesh.vertices.size() || a == b) std::abort();
      edges.push_back(a << 32 | b);
    }
  }
  std::sort(edges.begin(), edges.end());
  for (size_t e = 0; e < edges.size(); ++e) {
    if (e > 0 && edges[e] == edges[e - 1]) std::abort();
    if (!std::binary_search(edges.begin(), edges.end(), edges[e] << 32 | edges[e] >> 32))
      std::abort();
  }
  return 0;
}
