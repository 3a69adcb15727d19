// The molecular surface builder: atoms -> clusters -> per cluster a grid, a field (SES or
// Gaussian), marching cubes with welded vertices. See molecular_surface.h for the method and
// its measurements.
#include "render/molecular_surface.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "base/huge_pages.h"
#include "chem/elements.h"

namespace sx3d::render {
namespace surface_internal {

constexpr float kPi = 3.14159265358979f;
constexpr float kBig = 1e30f;
constexpr uint32_t kNone = UINT32_MAX;

// ---------------------------------------------------------------------------------------------
// Marching cubes cases, derived rather than typed: corner c of a cube is (c & 1, c >> 1 & 1,
// c >> 2 & 1); edge e = 4 * axis + j runs along `axis` from the corner whose coordinate on that
// axis is 0 and whose other two (u = axis + 1, v = axis + 2, mod 3) are j & 1 and j >> 1.
// Each face of a cube gets its segments from its own four corner signs alone (a face whose
// inside corners are diagonal gets two segments, each cutting one inside corner off), oriented
// so that the triangles come out counter-clockwise seen from the outside; the segments of a
// cube close into loops, fanned into triangles. Two cubes sharing a face derive the same
// segments for it, in opposite directions, so the mesh is closed and every edge is in exactly
// two triangles, which a typed table (Bourke's) does not promise for its ambiguous cases.

struct CubeCase {
  uint8_t count = 0;  // edge ids in edges, three per triangle
  int8_t edges[30] = {};
};

int edge_between(int c1, int c2) {
  int d = c1 ^ c2;
  int a = d == 1 ? 0 : d == 2 ? 1 : 2;
  int u = (a + 1) % 3, v = (a + 2) % 3;
  return 4 * a + ((c1 >> u) & 1) + 2 * ((c1 >> v) & 1);
}

int edge_corner0(int e) {
  int a = e / 4, j = e % 4;
  return (j & 1) << ((a + 1) % 3) | (j >> 1) << ((a + 2) % 3);
}

glm::vec3 corner_position(int c) {
  return glm::vec3(float(c & 1), float((c >> 1) & 1), float((c >> 2) & 1));
}

glm::vec3 edge_midpoint(int e) {
  glm::vec3 p = corner_position(edge_corner0(e));
  p[e / 4] = 0.5f;
  return p;
}

// Face f = 2 * axis + side holds edge e when both its corners lie on it.
bool face_holds(int f, int e) {
  int a = f / 2, s = f % 2, c0 = edge_corner0(e), c1 = c0 | 1 << (e / 4);
  return ((c0 >> a) & 1) == s && ((c1 >> a) & 1) == s;
}

std::array<CubeCase, 256> derive_cube_cases() {
  std::array<CubeCase, 256> cases{};
  for (int mask = 0; mask < 256; ++mask) {
    int next[12];
    std::fill(next, next + 12, -1);
    int incoming[12] = {};
    bool two_segments[6] = {};  // faces whose inside corners are diagonal
    for (int a = 0; a < 3; ++a) {
      for (int s = 0; s < 2; ++s) {
        int u = (a + 1) % 3, v = (a + 2) % 3;
        int c[4] = {s << a, s << a | 1 << u, s << a | 1 << u | 1 << v, s << a | 1 << v};
        bool in[4];
        for (int k = 0; k < 4; ++k) in[k] = (mask >> c[k]) & 1;
        int edges[4];
        for (int k = 0; k < 4; ++k) edges[k] = edge_between(c[k], c[(k + 1) % 4]);
        glm::vec3 n(0.0f);
        n[a] = s ? 1.0f : -1.0f;  // the face's outward normal
        // A segment's direction t = N x n, N pointing from its inside side to its outside side
        // within the face: the loop then runs counter-clockwise around the outward normal.
        auto add = [&](int ea, int eb, glm::vec3 towards_out) {
          glm::vec3 t = glm::cross(towards_out, n);
          if (glm::dot(edge_midpoint(eb) - edge_midpoint(ea), t) < 0.0f) std::swap(ea, eb);
          if (next[ea] != -1) throw std::logic_error("marching cubes: edge leaves twice");
          next[ea] = eb;
          ++incoming[eb];
        };
        int crossing[4], crossings = 0;
        for (int k = 0; k < 4; ++k)
          if (in[k] != in[(k + 1) % 4]) crossing[crossings++] = k;
        if (crossings == 2) {
          glm::vec3 inside(0.0f), outside(0.0f);
          float n_in = 0, n_out = 0;
          for (int k = 0; k < 4; ++k) {
            if (in[k]) {
              inside += corner_position(c[k]);
              ++n_in;
            } else {
              outside += corner_position(c[k]);
              ++n_out;
            }
          }
          add(edges[crossing[0]], edges[crossing[1]], outside / n_out - inside / n_in);
        } else if (crossings == 4) {
          two_segments[2 * a + s] = true;
          for (int k = 0; k < 4; ++k) {
            if (!in[k]) continue;
            int ea = edges[(k + 3) % 4], eb = edges[k];
            add(ea, eb, 0.5f * (edge_midpoint(ea) + edge_midpoint(eb)) - corner_position(c[k]));
          }
        }
      }
    }
    CubeCase& cc = cases[mask];
    bool seen[12] = {};
    for (int e = 0; e < 12; ++e) {
      if (next[e] < 0) continue;
      if (incoming[e] != 1) throw std::logic_error("marching cubes: open loop");
      if (seen[e]) continue;
      int loop[12], len = 0;
      for (int x = e; !seen[x]; x = next[x]) {
        seen[x] = true;
        loop[len++] = x;
      }
      // Fan from an apex none of whose diagonals joins two vertices of a two-segment face: the
      // cube across that face may fan the same two vertices, and the edge would then be in
      // four triangles. Every loop of the 256 cases has such an apex (checked here).
      int apex = -1;
      for (int ap = 0; ap < len && apex < 0; ++ap) {
        bool safe = true;
        for (int q = 0; q < len && safe; ++q) {
          if (q == ap || q == (ap + 1) % len || q == (ap + len - 1) % len) continue;
          for (int f = 0; f < 6; ++f)
            if (two_segments[f] && face_holds(f, loop[ap]) && face_holds(f, loop[q])) safe = false;
        }
        if (safe) apex = ap;
      }
      if (apex < 0) throw std::logic_error("marching cubes: no safe fan");
      std::rotate(loop, loop + apex, loop + len);
      for (int i = 1; i + 1 < len; ++i) {
        if (cc.count + 3 > 30) throw std::logic_error("marching cubes: too many triangles");
        cc.edges[cc.count++] = int8_t(loop[0]);
        cc.edges[cc.count++] = int8_t(loop[i]);
        cc.edges[cc.count++] = int8_t(loop[i + 1]);
      }
    }
  }
  return cases;
}

const std::array<CubeCase, 256>& cube_cases() {
  static const std::array<CubeCase, 256> cases = derive_cube_cases();
  return cases;
}

// ---------------------------------------------------------------------------------------------
// Atoms, clusters, grids.

struct SurfaceAtom {
  float x, y, z;  // molecule frame; cluster-local after localise()
  float r;        // van der Waals radius
};

struct Params {
  SurfaceKind kind;
  float h;       // spacing
  float probe;   // Ses
  float clamp;   // Ses: |field| is kept exact up to this (a crossed edge's ends are within h)
  float band_a;  // Ses: how far past the accessible sphere the outside distance is kept
  float blob;    // Gaussian B
  float cut2;    // Gaussian: (cutoff / r)^2, past which a term is under kGaussEps
  float r_max;   // largest van der Waals radius of the atoms

  // Distance from an atom's centre over which it writes the field.
  float reach(float r) const {
    return kind == SurfaceKind::Ses ? r + probe + band_a : r * std::sqrt(cut2);
  }
  float reach_max() const { return reach(r_max); }
  // Margin around the atoms' box: the surface lies within it, and so do its stencils.
  float margin() const {
    return kind == SurfaceKind::Ses ? r_max + clamp + h : reach_max() + 2 * h;
  }
};

constexpr float kGaussEps = 1e-3f;  // a Gaussian term below this is left out

Params make_params(const SurfaceOptions& o, float h, float r_max) {
  Params p{};
  p.kind = o.kind;
  p.h = h;
  p.probe = std::max(0.0f, o.probe_radius);
  p.clamp = 1.01f * h + 1e-3f;
  p.band_a = std::max(0.0f, p.clamp - p.probe);
  p.blob = std::max(0.1f, o.blobbiness);
  p.cut2 = 1.0f + std::log(1.0f / kGaussEps) / p.blob;
  p.r_max = r_max;
  return p;
}

struct Box {
  float lo[3] = {kBig, kBig, kBig}, hi[3] = {-kBig, -kBig, -kBig};
  void add(const SurfaceAtom& a) {
    float p[3] = {a.x, a.y, a.z};
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  }
};

struct GridShape {
  float origin[3];
  int n[3];
  size_t points() const { return size_t(n[0]) * size_t(n[1]) * size_t(n[2]); }
};

GridShape grid_shape(const Box& box, const Params& p) {
  GridShape g{};
  float m = p.margin();
  for (int k = 0; k < 3; ++k) {
    g.origin[k] = box.lo[k] - m;
    double cells = std::ceil((double(box.hi[k]) - box.lo[k] + 2.0 * m) / p.h);
    g.n[k] = int(std::min(cells + 1.0, 1e9));
  }
  return g;
}

double grid_points(const Box& box, const Params& p) {
  double m = p.margin(), n = 1;
  for (int k = 0; k < 3; ++k) n *= std::ceil((double(box.hi[k]) - box.lo[k] + 2.0 * m) / p.h) + 1;
  return n;
}

struct Cluster {
  uint32_t begin, end;  // range in the ordered atoms
  Box box;
};

// Groups the atoms into clusters whose fields cannot meet: cells of the link distance, cells
// that touch joined. Reorders atoms (and index alongside) cluster by cluster.
std::vector<Cluster> cluster_atoms(std::vector<SurfaceAtom>& atoms, std::vector<uint32_t>& index,
                                   const Params& p, const Box& all) {
  size_t n = atoms.size();
  std::vector<Cluster> out;
  // One cluster when its grid is not much emptier than its atoms' own reach would fill: the
  // common case (a chain, a protein), no sorting.
  double reach = p.reach_max() + p.h;
  double own = double(n) * 4.19 * reach * reach * reach / (double(p.h) * p.h * p.h);
  if (grid_points(all, p) <= std::max(8.0 * own, 1e6)) {
    out.push_back({0, uint32_t(n), all});
    return out;
  }
  float link = 2.0f * p.reach_max() + p.h;
  using Cell = std::array<int32_t, 3>;  // |coordinate| <= 1e7 A and link >= 0.3 A: fits
  auto cell_of_atom = [&](const SurfaceAtom& a) {
    float v[3] = {a.x, a.y, a.z};
    Cell c;
    for (int k = 0; k < 3; ++k) c[k] = int32_t(std::floor((double(v[k]) - all.lo[k]) / link));
    return c;
  };
  std::vector<std::pair<Cell, uint32_t>> keyed(n);
  for (size_t i = 0; i < n; ++i) keyed[i] = {cell_of_atom(atoms[i]), uint32_t(i)};
  std::sort(keyed.begin(), keyed.end());
  std::vector<Cell> cells;  // distinct cells, sorted
  std::vector<uint32_t> cell_of(n);
  for (size_t i = 0; i < n; ++i) {
    if (cells.empty() || cells.back() != keyed[i].first) cells.push_back(keyed[i].first);
    cell_of[i] = uint32_t(cells.size() - 1);
  }
  std::vector<uint32_t> parent(cells.size());
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (size_t c = 0; c < cells.size(); ++c) {
    for (int dz = 0; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if (dz == 0 && (dy < 0 || (dy == 0 && dx <= 0))) continue;  // 13 forward neighbours
          Cell other = {cells[c][0] + dx, cells[c][1] + dy, cells[c][2] + dz};
          auto it = std::lower_bound(cells.begin(), cells.end(), other);
          if (it == cells.end() || *it != other) continue;
          uint32_t a = find(uint32_t(c)), b = find(uint32_t(it - cells.begin()));
          if (a != b) parent[std::max(a, b)] = std::min(a, b);
        }
  }
  // Number the roots, count atoms per cluster, place atoms.
  std::vector<uint32_t> cluster_of_root(cells.size(), kNone);
  std::vector<uint32_t> count;
  std::vector<uint32_t> cluster_of_atom(n);
  for (size_t i = 0; i < n; ++i) {
    uint32_t r = find(cell_of[i]);
    if (cluster_of_root[r] == kNone) {
      cluster_of_root[r] = uint32_t(count.size());
      count.push_back(0);
    }
    cluster_of_atom[keyed[i].second] = cluster_of_root[r];
    ++count[cluster_of_root[r]];
  }
  out.resize(count.size());
  uint32_t at = 0;
  for (size_t c = 0; c < count.size(); ++c) {
    out[c].begin = out[c].end = at;
    at += count[c];
  }
  std::vector<SurfaceAtom> sorted(n);
  std::vector<uint32_t> sorted_index(n);
  for (size_t i = 0; i < n; ++i) {
    Cluster& c = out[cluster_of_atom[i]];
    sorted[c.end] = atoms[i];
    sorted_index[c.end] = index[i];
    c.box.add(atoms[i]);
    ++c.end;
  }
  atoms.swap(sorted);
  index.swap(sorted_index);
  return out;
}

// Atoms of a cluster in bins of side `size`, for neighbour and nearest-atom queries.
struct Bins {
  float size = 1, inv = 1;
  int n[3] = {1, 1, 1};
  std::vector<uint32_t> start;      // per bin, into items; one more at the end
  std::vector<uint32_t> items;      // atom indices (cluster-local)
  std::vector<SurfaceAtom> binned;  // atoms[items[t]], in bin order: a row's run is contiguous

  int coord(float v, int k) const { return std::clamp(int(v * inv), 0, n[k] - 1); }
  size_t bin(int x, int y, int z) const { return (size_t(z) * n[1] + y) * n[0] + x; }

  void build(std::span<const SurfaceAtom> atoms, const GridShape& g, float h, float side) {
    size = side;
    inv = 1.0f / side;
    for (int k = 0; k < 3; ++k) n[k] = std::max(1, int(std::ceil(g.n[k] * h * inv)));
    start.assign(size_t(n[0]) * n[1] * n[2] + 1, 0);
    items.resize(atoms.size());
    auto bin_of = [&](const SurfaceAtom& a) {
      return bin(coord(a.x, 0), coord(a.y, 1), coord(a.z, 2));
    };
    for (const SurfaceAtom& a : atoms) ++start[bin_of(a) + 1];
    for (size_t b = 1; b < start.size(); ++b) start[b] += start[b - 1];
    std::vector<uint32_t>& fill = scratch;
    fill.assign(start.begin(), start.end() - 1);
    for (size_t i = 0; i < atoms.size(); ++i) items[fill[bin_of(atoms[i])]++] = uint32_t(i);
    binned.resize(atoms.size());
    for (size_t t = 0; t < items.size(); ++t) binned[t] = atoms[items[t]];
  }
  std::vector<uint32_t> scratch;

  // Calls f(t) for every slot t (atom items[t], binned[t]) in the bins that a ball of `radius`
  // around (x, y, z) touches: per row of bins only the run the ball reaches, one contiguous
  // range of slots.
  template <class F>
  void for_each_near(float x, float y, float z, float radius, F&& f) const {
    int lo[3], hi[3];
    float p[3] = {x, y, z};
    for (int k = 0; k < 3; ++k) {
      lo[k] = coord(p[k] - radius, k);
      hi[k] = coord(p[k] + radius, k);
    }
    const float r2 = radius * radius;
    auto gap = [&](int b, float v) {  // distance from v to bin b's slab along an axis
      float b0 = float(b) * size, b1 = b0 + size;
      return v < b0 ? b0 - v : v > b1 ? v - b1 : 0.0f;
    };
    for (int bz = lo[2]; bz <= hi[2]; ++bz) {
      float gz = gap(bz, z), gz2 = gz * gz;
      for (int by = lo[1]; by <= hi[1]; ++by) {
        float gy = gap(by, y), left = r2 - gz2 - gy * gy;
        if (left < 0.0f) continue;
        float reach = std::sqrt(left);
        int x0 = std::max(lo[0], coord(x - reach, 0)), x1 = std::min(hi[0], coord(x + reach, 0));
        size_t row = bin(0, by, bz);
        for (uint32_t t = start[row + x0], e = start[row + x1 + 1]; t < e; ++t) f(t);
      }
    }
  }
};

// A point on an arc where two accessible spheres meet: a probe centre touching atoms i and j.
struct ProbeSample {
  float x, y, z;
  uint32_t i, j;
};

// Per cluster working memory, grown once and reused across clusters. The three grid arrays
// are 12 bytes a point, and left uninitialised until a field function fills them.
template <class T>
struct Buffer {
  std::unique_ptr<T[]> data;
  size_t size = 0;
  void reserve(size_t n) {
    if (n > size) {
      data.reset();
      data.reset(new T[n]);  // uninitialised (the wasm libc++ has no make_unique_for_overwrite)
      size = n;
      // First touches of 4 KiB pages cost more than the field itself here (base/huge_pages.h).
      advise_huge_pages(data.get(), n * sizeof(T));
    }
  }
  T* get() { return data.get(); }
};

struct SurfaceWork {
  Buffer<float> field;   // Ses: accessible distance s, then the final field; Gaussian: f
  Buffer<float> aux;     // Ses: distance D to the accessibles' outside; Gaussian: min d^2/r^2
  Buffer<uint32_t> src;  // what a point's value comes from (see ses_field); Gaussian: the atom
                         // of smallest d/r; kNone for none
  Bins bins;
  std::vector<uint32_t> nb_start, nb;  // Ses: neighbours of each atom (accessible spheres meet)
  std::vector<uint8_t> exposed;        // Ses: atom's accessible sphere has a free point
  std::vector<ProbeSample> samples;    // Ses: probe centres on free arcs
  std::vector<float> table;            // Gaussian: per-axis factors of one atom
  struct Cap {
    float ux, uy, uz, cos_a, sin_a;  // a neighbour's direction; its half-width
  };
  struct Cell {
    float u0, v0, size;
    int face;
  };
  std::vector<Cell> cells;  // sphere_exposed's stack
  std::vector<Cap> caps;
  std::vector<std::pair<float, float>> arcs;
  std::vector<uint32_t> edge_vertices;  // the mesher's vertex of each crossed edge, 5 slices
  // The mesh as it is made; copied out at the end into vectors of the exact size, so the
  // caller's memory is touched once and growth never copies it.
  std::vector<MeshVertex> vertices;
  std::vector<uint32_t> indices;
  size_t dense_atoms = 0;  // atoms with more neighbours than kMaxNeighbours

  size_t bytes() const {
    return field.size * 4 + aux.size * 4 + src.size * 4 + bins.start.capacity() * 4 +
           bins.items.capacity() * 4 + bins.scratch.capacity() * 4 + nb.capacity() * 4 +
           nb_start.capacity() * 4 + exposed.capacity() + samples.capacity() * sizeof(ProbeSample) +
           table.capacity() * 4 + caps.capacity() * sizeof(Cap) + arcs.capacity() * 8 +
           edge_vertices.capacity() * 4 + vertices.capacity() * sizeof(MeshVertex) +
           indices.capacity() * 4;
  }
};

constexpr size_t kMaxNeighbours = 512;

// Calls f(index, d2, dx, dy, dz) for every grid point p with inner <= |p - (x, y, z)| <= outer
// (inner 0: the whole ball); d2 is the squared distance, dx.. the offset of the point from
// the centre. Rows that pass through the inner ball are walked as their two outer runs.
template <class F>
inline void for_each_point(const GridShape& g, float h, float x, float y, float z, float outer,
                           float inner, F&& f) {
  float inv = 1.0f / h;
  int lo[3], hi[3];
  float c[3] = {x, y, z};
  for (int k = 0; k < 3; ++k) {
    lo[k] = std::max(0, int(std::ceil((c[k] - outer) * inv)));
    hi[k] = std::min(g.n[k] - 1, int(std::floor((c[k] + outer) * inv)));
  }
  const float r2 = outer * outer, i2 = inner * inner;
  for (int iz = lo[2]; iz <= hi[2]; ++iz) {
    float dz = iz * h - z, dz2 = dz * dz;
    for (int iy = lo[1]; iy <= hi[1]; ++iy) {
      float dy = iy * h - y, dyz2 = dy * dy + dz2;
      if (dyz2 > r2) continue;
      float half = std::sqrt(r2 - dyz2);
      int x0 = std::max(lo[0], int(std::ceil((x - half) * inv)));
      int x1 = std::min(hi[0], int(std::floor((x + half) * inv)));
      // The run inside the inner ball, skipped (points strictly inside it only).
      int s0 = x1 + 1, s1 = x1;
      if (dyz2 < i2) {
        float in_half = std::sqrt(i2 - dyz2);
        s0 = std::max(x0, int(std::floor((x - in_half) * inv)) + 1);
        s1 = std::min(x1, int(std::ceil((x + in_half) * inv)) - 1);
        if (s0 > s1) s0 = x1 + 1, s1 = x1;
      }
      size_t row = (size_t(iz) * g.n[1] + iy) * g.n[0];
      for (int ix = x0; ix <= x1; ++ix) {
        if (ix == s0) {
          ix = s1;
          continue;
        }
        float dx = ix * h - x;
        f(row + ix, dx * dx + dyz2, dx, dy, dz);
      }
    }
  }
}

// Whether caps (sorted largest first) leave any of the unit sphere uncovered, exactly down to
// cells of 0.05 rad (a patch too small to settle counts as exposed, which costs arcs that turn
// out covered, never a missed one). The directions are walked as a quadtree on the faces of a
// cube: a cell whose centre lies in a cap deeper than the cell's angular radius is covered; a
// centre in no cap is a free direction; else the cell splits. Exposure decides which atoms
// get the two passes below: a grid test instead (is some grid point's projection free) misses
// patches smaller than a cell, leaving 0.09 A dents at 0.5 A on 1CRN (the ray-cast test), and
// deriving it from every pair's arcs cost 25% more on 1AON.
bool sphere_exposed(std::span<const SurfaceWork::Cap> caps, std::vector<SurfaceWork::Cell>& stack) {
  if (caps.empty()) return true;
  constexpr int kStart = 4;         // cells per cube edge to begin with
  constexpr float kFinest = 0.05f;  // rad
  stack.clear();
  for (int f = 0; f < 6; ++f)
    for (int v = 0; v < kStart; ++v)
      for (int u = 0; u < kStart; ++u)
        stack.push_back({-1.0f + 2.0f * u / kStart, -1.0f + 2.0f * v / kStart, 2.0f / kStart, f});
  size_t last = 0;
  while (!stack.empty()) {
    SurfaceWork::Cell c = stack.back();
    stack.pop_back();
    int a = c.face / 2;
    glm::vec3 d(0.0f);
    d[a] = c.face % 2 ? -1.0f : 1.0f;
    d[(a + 1) % 3] = c.u0 + 0.5f * c.size;
    d[(a + 2) % 3] = c.v0 + 0.5f * c.size;
    d = glm::normalize(d);
    // Every direction of the cell is within half its diagonal of the centre, seen from the
    // origin at distance >= 1 from the face.
    const float rho = 0.70711f * c.size, cos_r = std::cos(rho), sin_r = std::sin(rho);
    auto deep = [&](const SurfaceWork::Cap& k, float dot) {
      // Its half-width exceeds rho, and the centre is within half-width - rho of it.
      return k.cos_a < cos_r && dot >= k.cos_a * cos_r + k.sin_a * sin_r;
    };
    const SurfaceWork::Cap& lk = caps[last];
    if (deep(lk, d.x * lk.ux + d.y * lk.uy + d.z * lk.uz)) continue;
    bool inside = false, covered = false;
    for (size_t k = 0; k < caps.size(); ++k) {
      float dot = d.x * caps[k].ux + d.y * caps[k].uy + d.z * caps[k].uz;
      if (dot <= caps[k].cos_a) continue;
      inside = true;
      if (deep(caps[k], dot)) {
        covered = true;
        last = k;
        break;
      }
    }
    if (covered) continue;
    if (!inside || rho < kFinest) return true;
    float half = 0.5f * c.size;
    for (int q = 0; q < 4; ++q)
      stack.push_back({c.u0 + half * (q & 1), c.v0 + half * (q >> 1), half, c.face});
  }
  return false;
}

// Caps that neighbours' accessible spheres cut from atom i's, largest first; false when a
// neighbour's sphere holds all of i's (equal spheres: the first one stays).
bool neighbour_caps(std::span<const SurfaceAtom> atoms, size_t i, float rp, const SurfaceWork& w,
                    std::vector<SurfaceWork::Cap>& caps) {
  const SurfaceAtom& a = atoms[i];
  const float Ri = a.r + rp;
  caps.clear();
  for (uint32_t t = w.nb_start[i]; t < w.nb_start[i + 1]; ++t) {
    uint32_t j = w.nb[t];
    const SurfaceAtom& b = atoms[j];
    float Rj = b.r + rp;
    float ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z;
    float d = std::sqrt(ux * ux + uy * uy + uz * uz);
    bool i_in_j = d + Ri <= Rj, j_in_i = d + Rj <= Ri;
    if (i_in_j && (!j_in_i || j < i)) return false;
    if (j_in_i) continue;
    float inv = 1.0f / d, cos_a = (Ri * Ri + d * d - Rj * Rj) / (2 * Ri * d);
    caps.push_back(
        {ux * inv, uy * inv, uz * inv, cos_a, std::sqrt(std::max(0.0f, 1.0f - cos_a * cos_a))});
  }
  // Largest caps first: a covered direction is found covered sooner.
  std::sort(caps.begin(), caps.end(),
            [](const SurfaceWork::Cap& l, const SurfaceWork::Cap& r) { return l.cos_a < r.cos_a; });
  return true;
}

// atan2 with an error under 1.2e-5 rad (Abramowitz and Stegun 4.4.49 on [0, 1], folded): on
// an arc of 3 A that is 4e-5 A, and it is a third of libm's cost, which was 12% of 1AON.
inline float fast_atan2(float y, float x) {
  float ax = std::abs(x), ay = std::abs(y);
  float mx = std::max(ax, ay), mn = std::min(ax, ay);
  if (!(mx > 0.0f)) return 0.0f;
  float a = mn / mx, t = a * a;
  float r =
      a * (0.9998660f + t * (-0.3302995f + t * (0.1801410f + t * (-0.0851330f + t * 0.0208351f))));
  if (ay > ax) r = 1.57079633f - r;
  if (x < 0.0f) r = 3.14159265f - r;
  return y < 0.0f ? -r : r;
}

// Lowers D2 (squared distances to the accessible spheres' outside) to the squared distance from
// probe centre c over the points within `radius` that lie inside the accessible spheres
// (s < 0), and makes id their source. Written without branches so that the rows vectorise: it
// is the builder's hottest loop.
void splat_probe(const GridShape& g, float h, glm::vec3 c, float radius, const float* __restrict s,
                 float* __restrict D2, uint32_t* __restrict src, uint32_t id) {
  float inv = 1.0f / h;
  int lo[3], hi[3];
  for (int k = 0; k < 3; ++k) {
    lo[k] = std::max(0, int(std::ceil((c[k] - radius) * inv)));
    hi[k] = std::min(g.n[k] - 1, int(std::floor((c[k] + radius) * inv)));
  }
  float r2 = radius * radius;
  for (int iz = lo[2]; iz <= hi[2]; ++iz) {
    float dz = iz * h - c.z, dz2 = dz * dz;
    for (int iy = lo[1]; iy <= hi[1]; ++iy) {
      float dy = iy * h - c.y, dyz2 = dy * dy + dz2;
      if (dyz2 >= r2) continue;
      float half = std::sqrt(r2 - dyz2);
      int x0 = std::max(lo[0], int(std::ceil((c.x - half) * inv)));
      int x1 = std::min(hi[0], int(std::floor((c.x + half) * inv)));
      size_t row = (size_t(iz) * g.n[1] + iy) * g.n[0];
      const float* sr = s + row;
      float* dr = D2 + row;
      uint32_t* ir = src + row;
      for (int ix = x0; ix <= x1; ++ix) {
        float dx = ix * h - c.x;
        float d2 = dx * dx + dyz2;
        float old = dr[ix];
        uint32_t take = 0u - uint32_t((sr[ix] < 0.0f) & (d2 < old));
        dr[ix] = sr[ix] < 0.0f ? std::min(d2, old) : old;
        ir[ix] = (ir[ix] & ~take) | (id & take);
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// The solvent-excluded field: inside positive, the surface at 0, a signed distance (exact up to
// the arc sampling) for |value| <= clamp; past that only its sign is kept, which is all the
// mesher reads there (the field is 1-Lipschitz, so both ends of a crossed edge lie within h of
// the surface). src[q] says where a point's value comes from, for its normal and as a hint
// for its nearest atom: atom k < n (inside: its exposed patch; outside: the accessible sphere
// nearest to it), or n + k for probe sample k.
void ses_field(std::span<const SurfaceAtom> atoms, const GridShape& g, const Params& p,
               SurfaceWork& w) {
  const float h = p.h, rp = p.probe, C = p.clamp;
  const size_t n = atoms.size(), np = g.points();
  float* s = w.field.get();
  float* D2 = w.aux.get();  // D squared
  uint32_t* src = w.src.get();
  std::fill(s, s + np, kBig);
  std::fill(D2, D2 + np, kBig);
  std::fill(src, src + np, kNone);

  // Neighbours: accessible spheres that meet.
  w.nb_start.assign(n + 1, 0);
  w.nb.clear();
  for (size_t i = 0; i < n; ++i) {
    const SurfaceAtom& a = atoms[i];
    float Ri = a.r + rp;
    size_t before = w.nb.size();
    w.bins.for_each_near(a.x, a.y, a.z, Ri + p.r_max + rp, [&](uint32_t t) {
      const uint32_t j = w.bins.items[t];
      if (j == i) return;
      const SurfaceAtom& b = w.bins.binned[t];
      float dx = b.x - a.x, dy = b.y - a.y, dz = b.z - a.z, R = Ri + b.r + rp;
      if (dx * dx + dy * dy + dz * dz < R * R && w.nb.size() - before < kMaxNeighbours)
        w.nb.push_back(j);
    });
    if (w.nb.size() - before == kMaxNeighbours) ++w.dense_atoms;
    w.nb_start[i + 1] = uint32_t(w.nb.size());
  }

  // The accessible distance s everywhere.
  for (size_t i : w.bins.items) {  // in bin order: neighbouring atoms write nearby rows
    const SurfaceAtom& a = atoms[i];
    const float Ri = a.r + rp;
    const uint32_t self = uint32_t(i);
    for_each_point(g, h, a.x, a.y, a.z, Ri + p.band_a, 0.0f,
                   [&](size_t q, float d2, float, float, float) {
                     float sv = std::sqrt(d2) - Ri;
                     if (sv < s[q]) {
                       s[q] = sv;
                       if (sv >= 0.0f) src[q] = self;
                     }
                   });
  }

  // D from the arcs where two accessible spheres meet outside every other: the probe touches
  // both atoms there and sweeps the re-entrant patch. Each free arc is sampled every h (a
  // sample is at most h^2 / (8 probe) farther than the arc: 0.02 A at 0.5 A spacing), and each
  // sample lowers D over the points inside the accessible spheres within its reach.
  const float step = h;
  const float reach = rp + C + step * step / (8 * std::max(rp, 0.1f));
  w.samples.clear();
  w.exposed.assign(n, 0);
  for (size_t i = 0; i < n; ++i)
    w.exposed[i] = neighbour_caps(atoms, i, rp, w, w.caps) && sphere_exposed(w.caps, w.cells);
  for (size_t i : w.bins.items) {  // in bin order: neighbouring atoms write nearby rows
    if (!w.exposed[i]) continue;
    const SurfaceAtom& a = atoms[i];
    const float Ri = a.r + rp;
    for (uint32_t t = w.nb_start[i]; t < w.nb_start[i + 1]; ++t) {
      uint32_t j = w.nb[t];
      if (j < i || !w.exposed[j]) continue;
      const SurfaceAtom& b = atoms[j];
      const float Rj = b.r + rp;
      glm::vec3 ci(a.x, a.y, a.z), cj(b.x, b.y, b.z);
      glm::vec3 axis = cj - ci;
      float d = glm::length(axis);
      if (!(d > std::abs(Ri - Rj)) || d >= Ri + Rj) continue;
      axis /= d;
      float along = (d * d + Ri * Ri - Rj * Rj) / (2 * d);
      float rho2 = Ri * Ri - along * along;
      if (!(rho2 > 0.0f)) continue;
      float rho = std::sqrt(rho2);
      glm::vec3 m = ci + along * axis;
      glm::vec3 e1 = std::abs(axis.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
      e1 = glm::normalize(e1 - glm::dot(e1, axis) * axis);
      glm::vec3 e2 = glm::cross(axis, e1);
      // The angles of the circle m + rho (cos e1 + sin e2) inside each other neighbour k:
      // |x - c_k|^2 < R_k^2 is A cos + B sin < Cc, an interval.
      w.arcs.clear();
      bool covered = false;
      // (Only a common neighbour can reach the circle; the distance test below finds them
      // faster than merging the two sorted lists, whose branches do not predict.)
      for (uint32_t u = w.nb_start[i]; u < w.nb_start[i + 1] && !covered; ++u) {
        uint32_t k = w.nb[u];
        if (k == j) continue;
        const SurfaceAtom& c = atoms[k];
        float Rk = c.r + rp;
        glm::vec3 wv = m - glm::vec3(c.x, c.y, c.z);
        float ww = glm::dot(wv, wv);
        if (ww >= (Rk + rho) * (Rk + rho)) continue;
        float A = 2 * rho * glm::dot(e1, wv), B = 2 * rho * glm::dot(e2, wv);
        float Cc = Rk * Rk - ww - rho2;
        float M2 = A * A + B * B;
        if (Cc * Cc >= M2) {
          if (Cc > 0) covered = true;
          continue;
        }
        float M = std::sqrt(M2), cosine = Cc / M;
        float phi = fast_atan2(B, A);
        float half = fast_atan2(std::sqrt(std::max(0.0f, 1.0f - cosine * cosine)), cosine);
        float start = phi + half, len = 2 * kPi - 2 * half;  // start in [-pi, 2 pi]
        if (start < 0) start += 2 * kPi;
        if (start >= 2 * kPi) start -= 2 * kPi;
        if (start + len > 2 * kPi) {
          w.arcs.push_back({start, 2 * kPi});
          w.arcs.push_back({0.0f, start + len - 2 * kPi});
        } else {
          w.arcs.push_back({start, start + len});
        }
      }
      if (covered) continue;
      for (size_t x = 1; x < w.arcs.size(); ++x)  // insertion sort: a handful of intervals
        for (size_t y = x; y > 0 && w.arcs[y] < w.arcs[y - 1]; --y)
          std::swap(w.arcs[y], w.arcs[y - 1]);
      auto sample = [&](float t0, float t1) {
        int steps = std::max(1, int(std::ceil((t1 - t0) * rho / step)));
        for (int k = 0; k <= steps; ++k) {
          float th = t0 + (t1 - t0) * float(k) / float(steps);
          glm::vec3 q = m + rho * (std::cos(th) * e1 + std::sin(th) * e2);
          const uint32_t id = uint32_t(n + w.samples.size());
          w.samples.push_back({q.x, q.y, q.z, uint32_t(i), j});
          splat_probe(g, h, q, reach, s, D2, src, id);
        }
      };
      float free_from = 0.0f;
      for (const auto& [b0, b1] : w.arcs) {
        if (b0 > free_from) sample(free_from, b0);
        free_from = std::max(free_from, b1);
      }
      if (free_from < 2 * kPi) sample(free_from, 2 * kPi);
    }
  }

  // D from each atom's exposed patch: a point inside accessible sphere i at depth R_i - d is
  // that far from its radial projection onto the sphere, which is on the outside's boundary
  // unless a neighbour's sphere covers it (a spherical cap around the neighbour's direction).
  const float depth_max = rp + C;
  for (size_t i : w.bins.items) {
    if (!w.exposed[i]) continue;
    const SurfaceAtom& a = atoms[i];
    const float Ri = a.r + rp;
    neighbour_caps(atoms, i, rp, w, w.caps);
    const SurfaceWork::Cap* caps = w.caps.data();
    const size_t ncaps = w.caps.size();
    size_t last = 0;
    const uint32_t self = uint32_t(i);
    for_each_point(g, h, a.x, a.y, a.z, Ri, std::max(0.0f, Ri - depth_max),
                   [&](size_t q, float d2, float dx, float dy, float dz) {
                     float d = std::sqrt(d2), depth = Ri - d;
                     if (!(depth * depth < D2[q]) || !(depth > 0.0f) || d < 1e-6f) return;
                     if (ncaps) {
                       const SurfaceWork::Cap& lc = caps[last];
                       if (dx * lc.ux + dy * lc.uy + dz * lc.uz > lc.cos_a * d) return;
                       for (size_t k = 0; k < ncaps; ++k) {
                         const SurfaceWork::Cap& c = caps[k];
                         if (dx * c.ux + dy * c.uy + dz * c.uz > c.cos_a * d) {
                           last = k;
                           return;
                         }
                       }
                     }
                     D2[q] = depth * depth;
                     src[q] = self;
                   });
  }

  // The field: outside the accessible spheres, minus (probe + s); inside, D - probe.
  for (size_t q = 0; q < np; ++q) {
    float v = s[q] >= 0.0f ? -(rp + s[q]) : std::sqrt(D2[q]) - rp;
    s[q] = std::clamp(v, -C, C);
  }
}

// One row of one atom's Gaussian: the term added, and the atom of smallest d^2 / r^2 kept.
// Without branches, so that it vectorises.
void gaussian_row(float* __restrict f, float* __restrict key, uint32_t* __restrict near,
                  const float* __restrict fx, int x_lo, int x0, int x1, float wyz, float ax,
                  float h, float dyz2, float inv_r2, uint32_t atom) {
  for (int ix = x0; ix <= x1; ++ix) {
    float dx = ix * h - ax;
    f[ix] += wyz * fx[ix - x_lo];
    float kk = (dx * dx + dyz2) * inv_r2, old = key[ix];
    uint32_t take = 0u - uint32_t(kk < old);  // all ones where this atom is nearer
    key[ix] = std::min(kk, old);
    near[ix] = (near[ix] & ~take) | (atom & take);
  }
}

// The Gaussian field: sum over atoms of exp(B (1 - d^2/r^2)), the surface at 1. Each term is a
// product of three per-axis factors, so a point costs a multiply-add.
void gaussian_field(std::span<const SurfaceAtom> atoms, const GridShape& g, const Params& p,
                    SurfaceWork& w) {
  const float h = p.h;
  size_t np = g.points();
  float* f = w.field.get();
  float* key = w.aux.get();
  uint32_t* near = w.src.get();
  std::fill(f, f + np, 0.0f);
  std::fill(key, key + np, kBig);
  std::fill(near, near + np, kNone);
  for (size_t i : w.bins.items) {  // in bin order: neighbouring atoms write nearby rows
    const SurfaceAtom& a = atoms[i];
    float k = p.blob / (a.r * a.r), inv_r2 = 1.0f / (a.r * a.r);
    float radius = a.r * std::sqrt(p.cut2);
    int lo[3], hi[3];
    float c[3] = {a.x, a.y, a.z};
    for (int t = 0; t < 3; ++t) {
      lo[t] = std::max(0, int(std::ceil((c[t] - radius) / h)));
      hi[t] = std::min(g.n[t] - 1, int(std::floor((c[t] + radius) / h)));
    }
    if (lo[0] > hi[0] || lo[1] > hi[1] || lo[2] > hi[2]) continue;
    size_t len[3], total = 0;
    for (int t = 0; t < 3; ++t) total += len[t] = size_t(hi[t] - lo[t] + 1);
    if (w.table.size() < total) w.table.resize(total);
    float* fx = w.table.data();
    float* fy = fx + len[0];
    float* fz = fy + len[1];
    float* axis[3] = {fx, fy, fz};
    for (int t = 0; t < 3; ++t)
      for (int q = lo[t]; q <= hi[t]; ++q) {
        float dd = q * h - c[t];
        axis[t][q - lo[t]] = std::exp(-k * dd * dd);
      }
    const float scale = std::exp(p.blob);
    const float r2 = radius * radius;
    for (int iz = lo[2]; iz <= hi[2]; ++iz) {
      float dz = iz * h - a.z;
      float wz = scale * fz[iz - lo[2]];
      for (int iy = lo[1]; iy <= hi[1]; ++iy) {
        float dy = iy * h - a.y, dyz2 = dy * dy + dz * dz;
        if (dyz2 >= r2) continue;
        float half = std::sqrt(r2 - dyz2);
        int x0 = std::max(lo[0], int(std::ceil((a.x - half) / h)));
        int x1 = std::min(hi[0], int(std::floor((a.x + half) / h)));
        float wyz = wz * fy[iy - lo[1]];
        size_t row = (size_t(iz) * g.n[1] + iy) * g.n[0];
        gaussian_row(f + row, key + row, near + row, fx, lo[0], x0, x1, wyz, a.x, h, dyz2, inv_r2,
                     uint32_t(i));
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Marching cubes over a cluster's grid, appending to mesh. inside: value >= iso.

struct Mesher {
  const GridShape& g;
  const Params& p;
  const float* v;
  const uint32_t* src;
  std::span<const ProbeSample> samples;
  std::span<const SurfaceAtom> atoms;
  std::span<const uint32_t> index;
  const Bins& bins;
  std::vector<uint32_t>& edge_vertices;
  std::vector<MeshVertex>& vertices;
  std::vector<uint32_t>& indices;

  float iso() const { return p.kind == SurfaceKind::Ses ? 0.0f : 1.0f; }

  float at(int x, int y, int z) const { return v[(size_t(z) * g.n[1] + y) * g.n[0] + x]; }

  // Gaussian: the field's gradient by central differences.
  glm::vec3 gradient(int x, int y, int z) const {
    int x0 = std::max(x - 1, 0), x1 = std::min(x + 1, g.n[0] - 1);
    int y0 = std::max(y - 1, 0), y1 = std::min(y + 1, g.n[1] - 1);
    int z0 = std::max(z - 1, 0), z1 = std::min(z + 1, g.n[2] - 1);
    return glm::vec3((at(x1, y, z) - at(x0, y, z)) / float(std::max(1, x1 - x0)),
                     (at(x, y1, z) - at(x, y0, z)) / float(std::max(1, y1 - y0)),
                     (at(x, y, z1) - at(x, y, z0)) / float(std::max(1, z1 - z0)));
  }

  // Ses: the outward normal at grid point `point` (local position q), minus the gradient of
  // the distance its value comes from: away from the atom for an atom's patch or accessible
  // sphere, towards the probe for a probe sample.
  glm::vec3 ses_normal(size_t point, glm::vec3 q) const {
    uint32_t k = src[point];
    if (k == kNone) return glm::vec3(0.0f);
    if (k < atoms.size()) {
      const SurfaceAtom& a = atoms[k];
      return q - glm::vec3(a.x, a.y, a.z);
    }
    const ProbeSample& ps = samples[k - atoms.size()];
    return glm::vec3(ps.x, ps.y, ps.z) - q;
  }

  // The wrapped atom nearest to local point q: smallest |q - c| - r. The hints give a bound,
  // then every atom that could beat it is looked at.
  uint32_t nearest(glm::vec3 q, const uint32_t* hints, int nhints) const {
    uint32_t best = kNone;
    float bd = kBig;
    auto consider = [&](const SurfaceAtom& a, uint32_t j) {
      float dx = q.x - a.x, dy = q.y - a.y, dz = q.z - a.z;
      float lim = bd + a.r;
      float d2 = dx * dx + dy * dy + dz * dz;
      if (d2 > lim * lim) return;
      float d = std::sqrt(d2) - a.r;
      if (d < bd || (d == bd && j < best)) {
        bd = d;
        best = j;
      }
    };
    for (int k = 0; k < nhints; ++k)
      if (hints[k] < atoms.size()) consider(atoms[hints[k]], hints[k]);
    if (best == kNone) {  // no hint (not met inside the field's reach): every atom
      for (uint32_t j = 0; j < atoms.size(); ++j) consider(atoms[j], j);
      return best;
    }
    bins.for_each_near(q.x, q.y, q.z, bd + p.r_max,
                       [&](uint32_t t) { consider(bins.binned[t], bins.items[t]); });
    return best;
  }

  // Adds the hints point's src gives: its atom, or the two atoms of its probe sample.
  int add_hints(size_t point, uint32_t* out) const {
    uint32_t k = src[point];
    if (k == kNone) return 0;
    if (k < atoms.size()) {
      out[0] = k;
      return 1;
    }
    const ProbeSample& ps = samples[k - atoms.size()];
    out[0] = ps.i;
    out[1] = ps.j;
    return 2;
  }

  uint32_t make_vertex(int x, int y, int z, int axis) {
    int x1 = x + (axis == 0), y1 = y + (axis == 1), z1 = z + (axis == 2);
    size_t i0 = (size_t(z) * g.n[1] + y) * g.n[0] + x;
    size_t i1 = (size_t(z1) * g.n[1] + y1) * g.n[0] + x1;
    float v0 = v[i0], v1 = v[i1];
    float t;
    if (p.kind == SurfaceKind::Gaussian) {
      // f is far from linear along an edge (a single atom's vertices land up to 0.065 A
      // outside its sphere at 0.8 A spacing, measured), ln f is quadratic in the distance
      // (0.048 A inside); sqrt(1 - ln f / B) is d / r for a single atom, a distance, with
      // the SES's error (under h^2 / (8 r) inside). It is 1 on the surface.
      auto dist = [&](float f) {
        return std::sqrt(std::max(0.0f, 1.0f - std::log(std::max(f, 1e-6f)) / p.blob));
      };
      float d0 = dist(v0), d1 = dist(v1);
      t = (1.0f - d0) / (d1 - d0);
    } else {
      t = v0 / (v0 - v1);
    }
    if (!(t >= 0.0f)) t = 0.0f;
    if (t > 1.0f) t = 1.0f;
    glm::vec3 q0(x * p.h, y * p.h, z * p.h), q1(x1 * p.h, y1 * p.h, z1 * p.h);
    glm::vec3 q = glm::mix(q0, q1, t);
    glm::vec3 normal;
    if (p.kind == SurfaceKind::Ses) {
      glm::vec3 n0 = ses_normal(i0, q0), n1 = ses_normal(i1, q1);
      float l0 = glm::length(n0), l1 = glm::length(n1);
      n0 = l0 > 1e-12f ? n0 / l0 : n1;
      n1 = l1 > 1e-12f ? n1 / l1 : n0;
      normal = glm::mix(n0, n1, t);
    } else {
      normal = -glm::mix(gradient(x, y, z), gradient(x1, y1, z1), t);
    }
    float len = glm::length(normal);
    if (len > 1e-12f) {
      normal /= len;
    } else {  // no direction: along the edge, from the inside end to the outside end
      normal = glm::vec3(0.0f);
      normal[axis] = v0 >= iso() ? 1.0f : -1.0f;
    }
    uint32_t hints[4];
    int nh = add_hints(i0, hints);
    nh += add_hints(i1, hints + nh);
    uint32_t atom = nearest(q, hints, nh);
    glm::vec3 world(q.x + g.origin[0], q.y + g.origin[1], q.z + g.origin[2]);
    vertices.push_back(mesh_vertex(world, normal, index[atom]));
    return uint32_t(vertices.size() - 1);
  }

  void run() {
    const int nx = g.n[0], ny = g.n[1], nz = g.n[2];
    if (nx < 2 || ny < 2 || nz < 2) return;
    const float level = iso();
    const size_t slice = size_t(nx) * ny;
    // Vertex of each crossed edge: x and y edges of two slices, z edges between them (every
    // entry is written before it is read).
    if (edge_vertices.size() < 5 * slice) edge_vertices.resize(5 * slice);
    uint32_t* ex[2] = {edge_vertices.data(), edge_vertices.data() + slice};
    uint32_t* ey[2] = {edge_vertices.data() + 2 * slice, edge_vertices.data() + 3 * slice};
    uint32_t* ez = edge_vertices.data() + 4 * slice;
    auto in = [&](size_t i) { return int(v[i] >= level); };
    auto slice_edges = [&](int z, uint32_t* vx, uint32_t* vy) {
      const size_t base = size_t(z) * slice;
      for (int y = 0; y < ny; ++y) {
        const size_t row = size_t(y) * nx;
        for (int x = 0; x < nx; ++x) {
          size_t i = base + row + x;
          int a = in(i);
          vx[row + x] = x + 1 < nx && a != in(i + 1) ? make_vertex(x, y, z, 0) : kNone;
          vy[row + x] = y + 1 < ny && a != in(i + nx) ? make_vertex(x, y, z, 1) : kNone;
        }
      }
    };
    // Where each cube edge's vertex is: which list, offsets of its first corner.
    struct EdgeRef {
      uint8_t axis, ox, oy, oz;
    };
    EdgeRef refs[12];
    for (int e = 0; e < 12; ++e) {
      int c = edge_corner0(e);
      refs[e] = {uint8_t(e / 4), uint8_t(c & 1), uint8_t((c >> 1) & 1), uint8_t((c >> 2) & 1)};
    }
    const auto& cases = cube_cases();
    slice_edges(0, ex[0], ey[0]);
    for (int z = 0; z + 1 < nz; ++z) {
      slice_edges(z + 1, ex[1], ey[1]);
      const size_t base = size_t(z) * slice;
      for (int y = 0; y < ny; ++y) {
        const size_t row = size_t(y) * nx;
        for (int x = 0; x < nx; ++x) {
          size_t i = base + row + x;
          ez[row + x] = in(i) != in(i + slice) ? make_vertex(x, y, z, 2) : kNone;
        }
      }
      for (int y = 0; y + 1 < ny; ++y) {
        size_t i = base + size_t(y) * nx;
        // The corner bits of a cube's x = 0 face (corners 0, 2, 4, 6); the x = 1 face's are the
        // next cube's x = 0 face, shifted.
        auto face = [&](size_t j) {
          return in(j) | in(j + nx) << 2 | in(j + slice) << 4 | in(j + slice + nx) << 6;
        };
        int left = face(i);
        for (int x = 0; x + 1 < nx; ++x) {
          int right = face(i + x + 1);
          int mask = left | right << 1;
          left = right;
          if (mask == 0 || mask == 255) continue;
          const CubeCase& cc = cases[mask];
          for (int t = 0; t < cc.count; ++t) {
            const EdgeRef& r = refs[cc.edges[t]];
            size_t at2 = size_t(y + r.oy) * nx + x + r.ox;
            uint32_t id = r.axis == 0 ? ex[r.oz][at2] : r.axis == 1 ? ey[r.oz][at2] : ez[at2];
            indices.push_back(id);
          }
        }
      }
      std::swap(ex[0], ex[1]);
      std::swap(ey[0], ey[1]);
    }
  }
};

std::string format_float(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

}  // namespace surface_internal

using namespace surface_internal;

float surface_spacing(size_t atom_count, SurfaceKind kind) {
  // A build's work is about atoms x (reach / spacing)^3, so past n0 atoms the spacing grows as
  // the cube root of the count and a build costs about what n0 atoms cost at the finest
  // spacing. Measured (bench_surface): SES 1CRN at 0.5 A, Gaussian 1AON at 1.08 A and the
  // million atoms chain by chain at 2.79 A (figures in molecular_surface.h).
  const bool ses = kind == SurfaceKind::Ses;
  const double fine = ses ? 0.5 : 0.6, n0 = ses ? 2000.0 : 10000.0;
  double n = double(std::max<size_t>(atom_count, 1));
  double h = fine * std::cbrt(std::max(1.0, n / n0));
  return float(std::min(h, 4.0));
}

SurfaceOptions default_surface_options(size_t total_atoms) {
  // The SES costs about five times the Gaussian surface at one spacing (the neighbour pairs'
  // arcs), so past a small protein the Gaussian surface takes over, as Mol* does.
  SurfaceOptions o;
  o.kind = total_atoms <= 5000 ? SurfaceKind::Ses : SurfaceKind::Gaussian;
  o.spacing = surface_spacing(total_atoms, o.kind);
  return o;
}

SurfaceScratch::SurfaceScratch() : work_(std::make_unique<SurfaceWork>()) {}
SurfaceScratch::~SurfaceScratch() = default;
SurfaceScratch::SurfaceScratch(SurfaceScratch&&) noexcept = default;
SurfaceScratch& SurfaceScratch::operator=(SurfaceScratch&&) noexcept = default;
size_t SurfaceScratch::bytes() const {
  return work_->bytes();
}

TriangleMesh build_surface(const chem::Molecule& mol, std::span<const uint32_t> atoms_in,
                           const SurfaceOptions& options, SurfaceInfo* info,
                           SurfaceScratch* scratch) {
  TriangleMesh mesh;
  SurfaceInfo local_info;
  SurfaceInfo& out = info ? *info : local_info;
  out = {};

  // The atoms: valid indices, finite coordinates, each once.
  std::vector<uint32_t> index;
  index.reserve(atoms_in.size());
  size_t past_end = 0, not_finite = 0;
  for (uint32_t i : atoms_in) {
    if (i >= mol.atoms.size()) {
      ++past_end;
      continue;
    }
    const chem::Atom& a = mol.atoms[i];
    if (!(std::abs(a.x) <= 1e7f && std::abs(a.y) <= 1e7f && std::abs(a.z) <= 1e7f)) {
      ++not_finite;
      continue;
    }
    index.push_back(i);
  }
  if (!std::is_sorted(index.begin(), index.end())) std::sort(index.begin(), index.end());
  size_t before = index.size();
  index.erase(std::unique(index.begin(), index.end()), index.end());
  size_t repeats = before - index.size();
  if (past_end)
    mesh.skipped.push_back("surface: " + std::to_string(past_end) +
                           " atom indices past the molecule's " + std::to_string(mol.atoms.size()) +
                           " atoms left out");
  if (not_finite)
    mesh.skipped.push_back("surface: " + std::to_string(not_finite) +
                           " atoms with coordinates beyond 1e7 A or not numbers left out");
  if (repeats)
    mesh.skipped.push_back("surface: " + std::to_string(repeats) + " repeated atoms counted once");
  out.atoms = index.size();
  if (index.empty()) return mesh;

  std::vector<SurfaceAtom> atoms(index.size());
  Box all;
  float r_max = 0;
  for (size_t k = 0; k < index.size(); ++k) {
    const chem::Atom& a = mol.atoms[index[k]];
    float r = chem::element_info(a.element).vdw_radius;
    if (!(r > 0.1f)) r = 0.1f;
    atoms[k] = {a.x, a.y, a.z, r};
    all.add(atoms[k]);
    r_max = std::max(r_max, r);
  }

  // Spacing, clusters and the cap.
  float requested = options.spacing > 0.0f && std::isfinite(options.spacing)
                        ? std::max(options.spacing, 0.05f)
                        : surface_spacing(index.size(), options.kind);
  const size_t cap = std::max<size_t>(options.max_grid_points, 4096);
  float h = requested;
  std::vector<Cluster> clusters;
  size_t total = 0;
  for (int attempt = 0;; ++attempt) {
    Params p = make_params(options, h, r_max);
    clusters = cluster_atoms(atoms, index, p, all);
    double sum = 0;
    for (const Cluster& c : clusters) sum += grid_points(c.box, p);
    if (sum <= double(cap)) {
      total = size_t(sum);
      break;
    }
    if (attempt == 200 || !(h < 1e7f)) {  // cannot happen: coarser clusters merge and shrink
      mesh.skipped.push_back("surface: no grid of at most " + std::to_string(cap) +
                             " points holds these atoms; nothing drawn");
      return mesh;
    }
    h *= float(std::max(1.05, std::cbrt(sum / double(cap)) * 1.01));
  }
  if (h > requested)
    mesh.skipped.push_back("surface: grid spacing coarsened from " + format_float(requested) +
                           " to " + format_float(h) + " A to stay within " + std::to_string(cap) +
                           " grid points");
  out.spacing = h;
  out.grid_points = total;
  out.clusters = clusters.size();

  const Params p = make_params(options, h, r_max);
  SurfaceScratch own;
  SurfaceWork& w = scratch ? scratch->work() : own.work();
  w.dense_atoms = 0;
  w.vertices.clear();
  w.indices.clear();
  size_t largest = 0;
  for (const Cluster& c : clusters) largest = std::max(largest, grid_shape(c.box, p).points());
  w.field.reserve(largest);
  w.aux.reserve(largest);
  w.src.reserve(largest);
  for (const Cluster& c : clusters) {
    GridShape g = grid_shape(c.box, p);
    std::span<SurfaceAtom> local(atoms.data() + c.begin, c.end - c.begin);
    for (SurfaceAtom& a : local) {
      a.x -= g.origin[0];
      a.y -= g.origin[1];
      a.z -= g.origin[2];
    }
    // Bins of about the largest query radius (a vertex is within the probe of its nearest
    // atom's sphere), so that a query reads at most two bins along each axis.
    w.bins.build(local, g, h, std::max(h, p.r_max + (p.kind == SurfaceKind::Ses ? p.probe : 1.5f)));
    w.samples.clear();
    if (p.kind == SurfaceKind::Ses) {
      ses_field(local, g, p, w);
    } else {
      gaussian_field(local, g, p, w);
    }
    Mesher m{g,
             p,
             w.field.get(),
             w.src.get(),
             w.samples,
             local,
             std::span<const uint32_t>(index.data() + c.begin, c.end - c.begin),
             w.bins,
             w.edge_vertices,
             w.vertices,
             w.indices};
    m.run();
  }
  mesh.vertices.reserve(w.vertices.size());
  advise_huge_pages(mesh.vertices.data(), w.vertices.size() * sizeof(MeshVertex));
  mesh.vertices.assign(w.vertices.begin(), w.vertices.end());
  mesh.indices.reserve(w.indices.size());
  advise_huge_pages(mesh.indices.data(), w.indices.size() * sizeof(uint32_t));
  mesh.indices.assign(w.indices.begin(), w.indices.end());
  if (w.dense_atoms)
    mesh.skipped.push_back("surface: " + std::to_string(w.dense_atoms) + " atoms have more than " +
                           std::to_string(kMaxNeighbours) +
                           " neighbours, denser than any molecule: only the first " +
                           std::to_string(kMaxNeighbours) + " shape their surface");
  return mesh;
}

MeshMeasures measure_mesh(const TriangleMesh& mesh) {
  MeshMeasures m;
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const MeshVertex& a = mesh.vertices[mesh.indices[t]];
    const MeshVertex& b = mesh.vertices[mesh.indices[t + 1]];
    const MeshVertex& c = mesh.vertices[mesh.indices[t + 2]];
    glm::dvec3 pa(a.x, a.y, a.z), pb(b.x, b.y, b.z), pc(c.x, c.y, c.z);
    glm::dvec3 cr = glm::cross(pb - pa, pc - pa);
    m.area += 0.5 * glm::length(cr);
    m.volume += glm::dot(pa, glm::cross(pb, pc)) / 6.0;
  }
  return m;
}

}  // namespace sx3d::render
