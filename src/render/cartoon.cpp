#include "render/cartoon.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace sx3d::render {
namespace {

using glm::vec3;

// ---------------------------------------------------------------------------------------
// Atom names as 8-byte keys: a name is a char[8] ending at its first NUL, so a residue's
// atoms are matched by one integer compare each, not a strcmp per name wanted.
constexpr uint64_t key(const char* s) {
  uint64_t k = 0;
  for (int i = 0; i < 8 && s[i]; ++i) k |= uint64_t(uint8_t(s[i])) << (8 * i);
  return k;
}
uint64_t key_of(const char (&name)[8]) {
  uint64_t k = 0;
  for (int i = 0; i < 8 && name[i]; ++i) k |= uint64_t(uint8_t(name[i])) << (8 * i);
  return k;
}

// The atoms of a residue the cartoon reads; old PDB files write primes as '*'.
enum Slot { kCA, kC, kO, kP, kC4, kC3, kC1, kN1, kN3, kN9, kC2, kC4r, kC5, kSlots };
struct NameKey {
  uint64_t k;
  Slot slot;
};
constexpr NameKey kNames[] = {
    {key("CA"), kCA},  {key("C"), kC},    {key("O"), kO},    {key("P"), kP},
    {key("C4'"), kC4}, {key("C4*"), kC4}, {key("C3'"), kC3}, {key("C3*"), kC3},
    {key("C1'"), kC1}, {key("C1*"), kC1}, {key("N1"), kN1},  {key("N3"), kN3},
    {key("N9"), kN9},  {key("C2"), kC2},  {key("C4"), kC4r}, {key("C5"), kC5},
};
constexpr uint32_t kNone = UINT32_MAX;
constexpr chem::ElementId kCarbon = 6;

// The first atom of each name wanted (the first alternate location, in file order).
struct ResidueAtoms {
  uint32_t at[kSlots];
  bool has(Slot s) const { return at[s] != kNone; }
};
ResidueAtoms find_atoms(const chem::Molecule& mol, const chem::Residue& res) {
  ResidueAtoms r;
  std::fill(std::begin(r.at), std::end(r.at), kNone);
  for (uint32_t i = res.atom_begin; i < res.atom_end; ++i) {
    uint64_t k = key_of(mol.atoms[i].name);
    for (const NameKey& n : kNames)
      if (n.k == k) {
        if (r.at[n.slot] == kNone) r.at[n.slot] = i;
        break;
      }
  }
  return r;
}

vec3 pos(const chem::Atom& a) {
  return vec3(a.x, a.y, a.z);
}

// Any unit vector perpendicular to unit t.
vec3 perpendicular(vec3 t) {
  vec3 o = std::abs(t.x) < 0.9f ? vec3(1, 0, 0) : vec3(0, 1, 0);
  return glm::normalize(glm::cross(t, o));
}

// ---------------------------------------------------------------------------------------
// The cross-section: a superellipse of half-axes a (along the ribbon's width, the frame's X)
// and b (its thickness, Y), blended from an ellipse (f = 0: helices, coil, tubes) to a
// nearly flat box (f = 1: strands). One topology for every shape, so a helix turns into a
// coil by changing three numbers along the spline and the tube stays one surface.
struct Profile {
  float a, b, f;
};
constexpr Profile kCoilProfile{kCoilRadius, kCoilRadius, 0};
constexpr Profile kHelixProfile{kHelixHalfWidth, kHelixHalfThickness, 0};
constexpr Profile kStrandProfile{kStrandHalfWidth, kStrandHalfThickness, 1};
constexpr Profile kArrowProfile{kArrowHalfWidth, kStrandHalfThickness, 1};
constexpr Profile kNucleicProfile{kNucleicRadius, kNucleicRadius, 0};
// |cos|^p, |sin|^p with p = 0.3: flat faces with rounded edges at any number of sides.
constexpr float kBoxExponent = 0.3f;

Profile lerp(Profile x, Profile y, float t) {
  return {x.a + (y.a - x.a) * t, x.b + (y.b - x.b) * t, x.f + (y.f - x.f) * t};
}
float smooth(float t) {
  return t * t * (3 - 2 * t);
}

// Per side j (0..sides, the last repeating the first with v = 1): the ellipse's point and the
// box's point and the gradients of both, computed once, so that a vertex costs no pow.
struct SideTable {
  int sides = 0;
  float c[65], s[65];    // ellipse: point (c, s), normal (c, s) before the 1/a, 1/b scale
  float bx[65], by[65];  // box point
  float gx[65], gy[65];  // box gradient: sgn(c)|c|^(2-p), sgn(s)|s|^(2-p)
  uint16_t v[65];        // the texture coordinate j / sides
  void init(int n) {
    sides = n;
    for (int j = 0; j <= n; ++j) {
      v[j] = pack_unorm16(float(j) / float(n));
      double t = 2 * std::numbers::pi * double(j % n) / n;
      double cj = std::cos(t), sj = std::sin(t);
      if (std::abs(cj) < 1e-12) cj = 0;
      if (std::abs(sj) < 1e-12) sj = 0;
      c[j] = float(cj);
      s[j] = float(sj);
      bx[j] = float(std::copysign(std::pow(std::abs(cj), double(kBoxExponent)), cj));
      by[j] = float(std::copysign(std::pow(std::abs(sj), double(kBoxExponent)), sj));
      gx[j] = float(std::copysign(std::pow(std::abs(cj), 2.0 - kBoxExponent), cj));
      gy[j] = float(std::copysign(std::pow(std::abs(sj), 2.0 - kBoxExponent), sj));
    }
  }
};

// One sample of a segment's spline: centre, unit tangent T, unit side X (the ribbon's width
// direction), Y = T x X (so X, Y, T is right-handed and rings run counter-clockwise seen
// from ahead, which makes the strips below face outward).
// k is the curvature vector (toward the centre of the bend, length 1 / radius): a ribbon
// wider than the bend's radius in the bend's plane would fold through itself at the inner
// edge (a helix's end running into a tight turn), so the ring is narrowed there.
struct Frame {
  vec3 p, t, x, y, k;
};
// The half-axes a ring may have at a frame: at most kFold of the bend's radius along the
// bend's plane.
constexpr float kFold = 0.6f;
constexpr float kHelixTangentScale = 1.5f;
inline Profile unfolded(Profile pr, const Frame& f) {
  float kx = std::abs(glm::dot(f.x, f.k)), ky = std::abs(glm::dot(f.y, f.k));
  if (pr.a * kx > kFold) pr.a = kFold / kx;
  if (pr.b * ky > kFold) pr.b = kFold / ky;
  return pr;
}

inline uint32_t pack(vec3 n) {
  return pack_normal(n);
}

// Grows a vector by n elements and returns where they start: the writers below fill them
// through a pointer, so the vector's end is not stored after every element.
template <class T>
T* grow(std::vector<T>& v, size_t n) {
  size_t at = v.size();
  v.resize(at + n);
  return v.data() + at;
}

// Writes the ring of one sample: sides + 1 vertices, normals outward (the superellipse's
// gradient; pack normalises, so it is not normalised here).
void ring(std::vector<MeshVertex>& out, const Frame& f, Profile pr, uint32_t atom, float u,
          const SideTable& tab) {
  pr = unfolded(pr, f);
  const float ia = 1.0f / pr.a, ib = 1.0f / pr.b, g = 1.0f - pr.f;
  const int n = tab.sides;
  const uint16_t uu = pack_unorm16(u);
  MeshVertex* o = grow(out, size_t(n) + 1);
  for (int j = 0; j <= n; ++j) {
    float px = pr.a * (tab.c[j] * g + tab.bx[j] * pr.f);
    float py = pr.b * (tab.s[j] * g + tab.by[j] * pr.f);
    float nx = (tab.c[j] * g + tab.gx[j] * pr.f) * ia;
    float ny = (tab.s[j] * g + tab.gy[j] * pr.f) * ib;
    vec3 p = f.p + f.x * px + f.y * py;
    o[j] = MeshVertex{p.x, p.y, p.z, pack(f.x * nx + f.y * ny), atom, uu, tab.v[j]};
  }
}

// The same ring with one normal for all of it (caps and the arrowhead's back face).
void flat_ring(std::vector<MeshVertex>& out, const Frame& f, Profile pr, uint32_t atom, float u,
               vec3 normal, const SideTable& tab) {
  pr = unfolded(pr, f);
  const float g = 1.0f - pr.f;
  const int n = tab.sides;
  const uint32_t packed = pack(normal);
  const uint16_t uu = pack_unorm16(u);
  MeshVertex* o = grow(out, size_t(n) + 1);
  for (int j = 0; j <= n; ++j) {
    float px = pr.a * (tab.c[j] * g + tab.bx[j] * pr.f);
    float py = pr.b * (tab.s[j] * g + tab.by[j] * pr.f);
    vec3 p = f.p + f.x * px + f.y * py;
    o[j] = MeshVertex{p.x, p.y, p.z, packed, atom, uu, tab.v[j]};
  }
}

// Two triangles per side between ring r0 and the ring r1 after it: counter-clockwise seen
// from outside when r1 lies ahead along T (and facing -T when r1 is a wider ring at the same
// place, the arrowhead's back).
void strip(std::vector<uint32_t>& idx, uint32_t r0, uint32_t r1, int sides) {
  uint32_t* o = grow(idx, size_t(sides) * 6);
  for (uint32_t j = 0; j < uint32_t(sides); ++j, o += 6) {
    uint32_t a = r0 + j, b = r0 + j + 1, c = r1 + j + 1, d = r1 + j;
    o[0] = a, o[1] = b, o[2] = c, o[3] = a, o[4] = c, o[5] = d;
  }
}

// A flat cap over a ring: a centre vertex and a fan. `ahead`: the cap faces +T (a segment's
// end), else -T (its start).
void cap(std::vector<MeshVertex>& verts, std::vector<uint32_t>& idx, const Frame& f, Profile pr,
         uint32_t atom, float u, bool ahead, const SideTable& tab) {
  vec3 n = ahead ? f.t : -f.t;
  uint32_t r = uint32_t(verts.size());
  flat_ring(verts, f, pr, atom, u, n, tab);
  uint32_t c = uint32_t(verts.size());
  verts.push_back(MeshVertex{f.p.x, f.p.y, f.p.z, pack(n), atom, pack_unorm16(u), 32768});
  for (uint32_t j = 0; j < uint32_t(tab.sides); ++j) {
    if (ahead)
      idx.insert(idx.end(), {c, r + j, r + j + 1});
    else
      idx.insert(idx.end(), {c, r + j + 1, r + j});
  }
}

// A base slab: a box from `from` (the backbone) to `to` (the base's Watson-Crick edge),
// kBaseHalfWidth wide in the base's plane (normal `plane`) and 2 * kBaseHalfThickness
// across it. Six faces of four vertices each, flat normals: 24 vertices, 36 indices.
void slab(std::vector<MeshVertex>& verts, std::vector<uint32_t>& idx, vec3 from, vec3 to,
          vec3 plane, vec3 fallback, uint32_t atom) {
  vec3 l = to - from;
  float len = glm::length(l);
  if (!(len > 1e-3f)) return;
  l /= len;
  vec3 w = glm::cross(plane, l);
  if (!(glm::length(w) > 1e-3f)) w = glm::cross(fallback, l);
  w = glm::length(w) > 1e-3f ? glm::normalize(w) : perpendicular(l);
  vec3 h = glm::cross(l, w);  // l, w, h right-handed
  w *= kBaseHalfWidth;
  h *= kBaseHalfThickness;
  // Corner (i, j, k): from or to, -w or +w, -h or +h.
  auto corner = [&](int i, int j, int k) { return (i ? to : from) + (j ? w : -w) + (k ? h : -h); };
  // Each face by its outward axis and four corners counter-clockwise seen from outside.
  struct Face {
    int c[4][3];
  };
  static constexpr Face kFaces[6] = {
      {{{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}},  // +h
      {{{0, 1, 0}, {1, 1, 0}, {1, 0, 0}, {0, 0, 0}}},  // -h
      {{{0, 1, 1}, {1, 1, 1}, {1, 1, 0}, {0, 1, 0}}},  // +w
      {{{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}}},  // -w
      {{{1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {1, 0, 1}}},  // +l (the base's end)
      {{{0, 0, 1}, {0, 1, 1}, {0, 1, 0}, {0, 0, 0}}},  // -l (inside the tube)
  };
  const vec3 normals[6] = {h, -h, w, -w, l, -l};
  for (int fi = 0; fi < 6; ++fi) {
    uint32_t base = uint32_t(verts.size());
    for (int q = 0; q < 4; ++q) {
      const int* c = kFaces[fi].c[q];
      verts.push_back(mesh_vertex(corner(c[0], c[1], c[2]), normals[fi], atom, float(c[0]),
                                  float(q == 1 || q == 2)));
    }
    idx.insert(idx.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
}

// ---------------------------------------------------------------------------------------
// The trace: one entry per residue drawn, in chain order.
enum class Shape : uint8_t { Coil, Helix, Strand, Arrow, Nucleic };

struct Trace {
  vec3 p;     // the guide atom
  vec3 hint;  // C=O (proteins) or guide-to-base (nucleic acids); zero when missing
  uint32_t residue, guide;
  Shape shape;
  bool nucleic;
  // Nucleic acids: the base's Watson-Crick end (N1 of a purine, N3 of a pyrimidine) and its
  // plane's normal; has_base false without them.
  bool has_base;
  vec3 base_to, base_plane;
};

struct Segment {
  uint32_t begin, end;  // in the trace
  bool drawn;
};

// Why a run of residues was not drawn.
enum class Reason : uint8_t { NoCA, NoP, Single, Budget };
const char* reason_text(Reason r) {
  switch (r) {
    case Reason::NoCA:
      return "no CA";
    case Reason::NoP:
      return "no P, C4' or C3'";
    case Reason::Single:
      return "a single residue, no neighbour to draw a tube to";
    case Reason::Budget:
      return "past the cartoon's vertex bound";
  }
  return "";
}

// Runs of residues not drawn, merged while they follow each other in a chain with one reason;
// only the first kMaxSkippedLines are kept, the others counted.
struct SkipList {
  struct Run {
    uint32_t chain, first, last;
    Reason reason;
  };
  std::vector<Run> runs;
  size_t more = 0;
  bool open = false;  // the last run can still grow
  Run last{};

  void add(uint32_t chain, uint32_t residue, Reason reason) {
    if (open && last.chain == chain && last.reason == reason && last.last + 1 == residue) {
      last.last = residue;
      return;
    }
    flush();
    last = {chain, residue, residue, reason};
    open = true;
  }
  void flush() {
    if (!open) return;
    if (runs.size() < kMaxSkippedLines)
      runs.push_back(last);
    else
      ++more;
    open = false;
  }
};

std::string residue_label(const chem::Residue& r) {
  std::string s = std::to_string(r.seqnum);
  if (r.icode) s += r.icode;
  return s;
}

struct Builder {
  const chem::Molecule& mol;
  int S;  // rings per residue, even
  SideTable tab;
  std::vector<Trace> trace;
  std::vector<Segment> segments;
  std::vector<Frame> frames;  // one segment's samples, reused
  std::vector<vec3> sides;    // one segment's side directions at its residues, reused
  std::vector<float> angles;  // and the ribbon's turn there
  TriangleMesh mesh;

  Builder(const chem::Molecule& m, int s) : mol(m), S(s) {}

  // Side directions per residue of a segment: the hint (C=O, or toward the base), or where
  // there is none (CA-only models, a missing O) the binormal of the CA trace's bend, which in
  // a helix lies along the axis as C=O does and in a strand in the sheet's plane. Unit
  // length, or zero where neither says anything (a straight stretch).
  void side_vectors(const Segment& seg) {
    const uint32_t n = seg.end - seg.begin;
    const Trace* tr = &trace[seg.begin];
    sides.assign(n, vec3(0));
    for (uint32_t i = 0; i < n; ++i) {
      vec3 d = tr[i].hint;
      if (!(glm::dot(d, d) > 1e-8f) && i > 0 && i + 1 < n)
        d = glm::cross(tr[i + 1].p - tr[i - 1].p, tr[i - 1].p + tr[i + 1].p - 2.0f * tr[i].p);
      float l = glm::length(d);
      sides[i] = l > 1e-4f ? d / l : vec3(0);
    }
  }

  // The spline's tangent at residue i, Catmull-Rom's (P(i+1) - P(i-1)) / 2, longer in helices:
  // there Catmull-Rom's tangents are about half a circle's, which bunches the bend at each
  // CA (measured on 1CRN: curvature 1.7 / A at the CA, 0.15 between) and pinches the ribbon;
  // at 1.5 times it is 0.3 to 0.8, and the spline still rises monotonically along the axis.
  vec3 knot_tangent(const Trace* tr, uint32_t n, uint32_t i) const {
    vec3 a = i > 0 ? tr[i - 1].p : 2.0f * tr[0].p - tr[1].p;
    vec3 b = i + 1 < n ? tr[i + 1].p : 2.0f * tr[n - 1].p - tr[n - 2].p;
    float scale = tr[i].shape == Shape::Helix ? kHelixTangentScale : 1.0f;
    return 0.5f * scale * (b - a);
  }

  // The samples of a segment: (n - 1) * S + 1 frames, sample i * S at residue i. Positions on
  // a cubic Hermite spline through the guide atoms. The side X is carried along the spline
  // by parallel transport (it turns only as much as the tangent does), then turned about the
  // tangent by an angle that runs smoothly from residue to residue to meet each residue's
  // side direction; each angle is taken within 90 degrees of the one before, since a ribbon
  // turned by 180 degrees is the same ribbon, so the ribbon never flips over between two
  // residues (a strand's C=O alternate) and never twists faster than the structure does.
  void sample(const Segment& seg) {
    const uint32_t n = seg.end - seg.begin;
    const Trace* tr = &trace[seg.begin];
    const uint32_t count = (n - 1) * uint32_t(S) + 1;
    frames.resize(count);
    angles.assign(n, 0.0f);
    for (uint32_t k = 0; k < count; ++k) {
      uint32_t i = std::min(k / uint32_t(S), n - 2);
      float t = float(k - i * uint32_t(S)) / float(S);
      vec3 p0 = tr[i].p, p1 = tr[i + 1].p;
      vec3 m0 = knot_tangent(tr, n, i), m1 = knot_tangent(tr, n, i + 1);
      float t2 = t * t, t3 = t2 * t;
      vec3 p = (2 * t3 - 3 * t2 + 1) * p0 + (t3 - 2 * t2 + t) * m0 + (-2 * t3 + 3 * t2) * p1 +
               (t3 - t2) * m1;
      vec3 d = (6 * t2 - 6 * t) * p0 + (3 * t2 - 4 * t + 1) * m0 + (-6 * t2 + 6 * t) * p1 +
               (3 * t2 - 2 * t) * m1;
      vec3 dd = (12 * t - 6) * p0 + (6 * t - 4) * m0 + (6 - 12 * t) * p1 + (6 * t - 2) * m1;
      float l = glm::length(d);
      vec3 curve(0);
      if (l > 1e-5f) {
        d /= l;
        curve = (dd - d * glm::dot(d, dd)) / (l * l);
      } else {
        vec3 chord = p1 - p0;
        float cl = glm::length(chord);
        d = cl > 1e-5f ? chord / cl : k > 0 ? frames[k - 1].t : vec3(0, 0, 1);
      }
      vec3 x = k > 0 ? frames[k - 1].x : sides[0];
      x -= d * glm::dot(x, d);
      float xl = glm::length(x);
      x = xl > 1e-3f ? x / xl : perpendicular(d);
      frames[k] = Frame{p, d, x, glm::cross(d, x), curve};
    }
    // The turn at each residue, within 90 degrees of the previous one; residues without a
    // side direction keep the previous turn (the first one's the next).
    bool any = false;
    float last = 0;
    for (uint32_t i = 0; i < n; ++i) {
      const Frame& f = frames[i * uint32_t(S)];
      vec3 side = sides[i] - f.t * glm::dot(sides[i], f.t);
      if (glm::length(side) > 0.2f) {
        float a = std::atan2(glm::dot(side, f.y), glm::dot(side, f.x));
        float ref = any ? last : 0.0f;
        a -= std::numbers::pi_v<float> * std::round((a - ref) / std::numbers::pi_v<float>);
        if (!any)
          for (uint32_t j = 0; j < i; ++j) angles[j] = a;
        last = a;
        any = true;
      }
      angles[i] = last;
    }
    // The turn between residues: Catmull-Rom on the angles (smooth, through each).
    for (uint32_t k = 0; k < count; ++k) {
      uint32_t i = std::min(k / uint32_t(S), n - 2);
      float t = float(k - i * uint32_t(S)) / float(S);
      float a0 = angles[i > 0 ? i - 1 : 0], a1 = angles[i], a2 = angles[i + 1],
            a3 = angles[i + 2 < n ? i + 2 : n - 1];
      float a = a1 + 0.5f * t *
                         ((a2 - a0) +
                          t * ((2 * a0 - 5 * a1 + 4 * a2 - a3) + t * (-a0 + 3 * a1 - 3 * a2 + a3)));
      Frame& f = frames[k];
      vec3 x = std::cos(a) * f.x + std::sin(a) * f.y;
      f.x = x;
      f.y = glm::cross(f.t, x);
    }
  }

  // The profile where residue i's piece meets residue i + 1's.
  Profile boundary(const Trace* tr, uint32_t i) const {
    Shape a = tr[i].shape, b = tr[i + 1].shape;
    if (a == Shape::Arrow) return kCoilProfile;  // the arrow's tip
    Profile pa = profile_of(a), pb = profile_of(b == Shape::Arrow ? Shape::Strand : b);
    return lerp(pa, pb, 0.5f);
  }
  static Profile profile_of(Shape s) {
    switch (s) {
      case Shape::Helix:
        return kHelixProfile;
      case Shape::Strand:
        return kStrandProfile;
      case Shape::Arrow:
        return kArrowProfile;
      case Shape::Nucleic:
        return kNucleicProfile;
      case Shape::Coil:
        break;
    }
    return kCoilProfile;
  }

  // Vertices and indices a segment takes (for the bound and one reserve): n residues give
  // n * (S + 1) - S rings (every piece's rings, the shared ends twice), two caps, an
  // arrowhead's back (two rings) per arrow not at the start, and a slab per base.
  void count(const Segment& seg, size_t& v, size_t& ix) const {
    const size_t n = seg.end - seg.begin, m = size_t(tab.sides);
    size_t rings = n * (S + 1) - S, arrows = 0, bases = 0;
    for (uint32_t i = seg.begin; i < seg.end; ++i) {
      if (trace[i].shape == Shape::Arrow && i > seg.begin) ++arrows;
      if (trace[i].has_base) ++bases;
    }
    v = (rings + 2 * arrows) * (m + 1) + 2 * (m + 2) + 24 * bases;
    ix = (n - 1) * size_t(S) * m * 6 + 2 * m * 3 + arrows * m * 6 + 36 * bases;
  }

  void emit(const Segment& seg) {
    side_vectors(seg);
    sample(seg);
    const uint32_t n = seg.end - seg.begin, half = uint32_t(S) / 2;
    const Trace* tr = &trace[seg.begin];
    auto& verts = mesh.vertices;
    auto& idx = mesh.indices;
    for (uint32_t i = 0; i < n; ++i) {
      const uint32_t atom = tr[i].guide;
      const uint32_t centre = i * uint32_t(S);
      const uint32_t k0 = i == 0 ? centre : centre - half;
      const uint32_t k1 = i + 1 == n ? centre : centre + half;
      const Shape shape = tr[i].shape;
      const Profile own = profile_of(shape);
      const Profile left = i > 0 ? boundary(tr, i - 1) : own;
      const Profile right = i + 1 < n ? boundary(tr, i) : own;
      auto profile_at = [&](uint32_t k) -> Profile {
        if (shape == Shape::Arrow) {
          // From the arrowhead's base straight to a coil's width at the piece's end.
          float t = k1 > k0 ? float(k - k0) / float(k1 - k0) : 0.0f;
          return lerp(kArrowProfile, kCoilProfile, t);
        }
        if (k < centre) return lerp(left, own, smooth(float(k - k0) / float(half)));
        if (k > centre) return lerp(own, right, smooth(float(k - centre) / float(half)));
        return own;
      };
      auto u_at = [&](uint32_t k) { return 0.5f + (float(k) - float(centre)) / float(S); };
      if (shape == Shape::Arrow && i > 0) {
        // The arrowhead's back: from the stem's end to the wide base, facing back.
        const Frame& f = frames[k0];
        uint32_t inner = uint32_t(verts.size());
        flat_ring(verts, f, left, atom, u_at(k0), -f.t, tab);
        uint32_t outer = uint32_t(verts.size());
        flat_ring(verts, f, kArrowProfile, atom, u_at(k0), -f.t, tab);
        strip(idx, inner, outer, tab.sides);
      }
      if (i == 0) cap(verts, idx, frames[k0], profile_at(k0), atom, u_at(k0), false, tab);
      const uint32_t first_ring = uint32_t(verts.size());
      const uint32_t stride = uint32_t(tab.sides) + 1;
      for (uint32_t k = k0; k <= k1; ++k) {
        ring(verts, frames[k], profile_at(k), atom, u_at(k), tab);
        if (k > k0) {
          uint32_t r1 = first_ring + (k - k0) * stride;
          strip(idx, r1 - stride, r1, tab.sides);
        }
      }
      if (i + 1 == n) cap(verts, idx, frames[k1], profile_at(k1), atom, u_at(k1), true, tab);
      if (tr[i].has_base) {
        const Frame& f = frames[centre];
        slab(verts, idx, f.p, tr[i].base_to, tr[i].base_plane, f.t, atom);
      }
    }
  }
};

}  // namespace

size_t cartoon_vertices_per_residue(const CartoonOptions& options) {
  int s = std::max(2, options.segments_per_residue + (options.segments_per_residue & 1));
  int m = std::clamp(options.sides, 3, 64);
  return size_t(s + 1) * size_t(m + 1);
}

CartoonOptions cartoon_detail(size_t residues) {
  static constexpr int kTiers[][2] = {{8, 16}, {8, 12}, {6, 10}, {4, 8}, {4, 6}, {2, 6}, {2, 4}};
  CartoonOptions o;
  for (const auto& tier : kTiers) {
    o.segments_per_residue = tier[0];
    o.sides = tier[1];
    if (cartoon_vertices_per_residue(o) * residues <= kDetailVertexBudget) break;
  }
  return o;
}

CartoonOptions cartoon_detail(const chem::Molecule& mol) {
  size_t polymer = 0;
  if (!mol.models.empty()) {
    const chem::Model& m = mol.models[0];
    for (uint32_t c = m.chain_begin; c < m.chain_end && c < mol.chains.size(); ++c)
      for (uint32_t r = mol.chains[c].residue_begin; r < mol.chains[c].residue_end; ++r)
        polymer += chem::is_polymer(mol.residues[r]);
  }
  return cartoon_detail(polymer);
}

TriangleMesh build_cartoon(const chem::Molecule& mol, std::span<const chem::Secondary> ss,
                           const CartoonOptions& options) {
  const int S =
      std::clamp(options.segments_per_residue + (options.segments_per_residue & 1), 2, 64);
  Builder b(mol, S);
  b.tab.init(std::clamp(options.sides, 3, 64));
  SkipList skip;
  if (mol.models.empty()) return std::move(b.mesh);
  if (mol.models.size() > 1)
    b.mesh.skipped.push_back("models " + std::to_string(mol.models[1].number) + "-" +
                             std::to_string(mol.models.back().number) +
                             ": not drawn, the cartoon shows the first model");

  // 1. The trace and its segments, chain by chain.
  b.trace.reserve(mol.residues.size());
  const chem::Model& model = mol.models[0];
  auto close = [&](uint32_t begin) {
    uint32_t end = uint32_t(b.trace.size());
    if (end - begin >= 2) {
      b.segments.push_back({begin, end, true});
    } else if (end - begin == 1) {
      const chem::Residue& r = mol.residues[b.trace[begin].residue];
      skip.add(r.chain, b.trace[begin].residue, Reason::Single);
      b.trace.pop_back();
    }
    return uint32_t(b.trace.size());
  };
  for (uint32_t c = model.chain_begin; c < model.chain_end && c < mol.chains.size(); ++c) {
    const chem::Chain& chain = mol.chains[c];
    bool has_amino = false, has_nucleic = false;
    for (uint32_t r = chain.residue_begin; r < chain.residue_end; ++r) {
      has_amino |= mol.residues[r].kind == uint8_t(chem::ResidueKind::AminoAcid);
      has_nucleic |= mol.residues[r].kind == uint8_t(chem::ResidueKind::Nucleotide);
    }
    uint32_t begin = uint32_t(b.trace.size());
    const chem::Residue* last_drawn = nullptr;
    for (uint32_t r = chain.residue_begin; r < chain.residue_end; ++r) {
      const chem::Residue& res = mol.residues[r];
      auto kind = chem::ResidueKind(res.kind);
      bool amino = kind == chem::ResidueKind::AminoAcid;
      bool nucleic = kind == chem::ResidueKind::Nucleotide;
      bool other = kind == chem::ResidueKind::Other || kind == chem::ResidueKind::Unknown;
      if (!amino && !nucleic && !other) {
        begin = close(begin);  // a water or an ion between residues: a break
        last_drawn = nullptr;
        continue;
      }
      // Microheterogeneity: two residues of one number and insertion code, one at a time.
      if (last_drawn && last_drawn->seqnum == res.seqnum && last_drawn->icode == res.icode)
        continue;
      ResidueAtoms at = find_atoms(mol, res);
      if (other) {
        // A modified residue in a polymer chain: an amino acid (as coil) when its CA is a
        // carbon, a nucleotide when it has a sugar and P or C4'; any other ligand is the
        // atoms' to draw.
        amino = has_amino && at.has(kCA) && mol.atoms[at.at[kCA]].element == kCarbon;
        nucleic = !amino && has_nucleic && at.has(kC1) && (at.has(kP) || at.has(kC4));
        if (!amino && !nucleic) {
          begin = close(begin);
          last_drawn = nullptr;
          continue;
        }
      }
      uint32_t guide = kNone;
      if (amino) {
        guide = at.at[kCA];
      } else {
        guide = at.has(kP) ? at.at[kP] : at.has(kC4) ? at.at[kC4] : at.at[kC3];
      }
      if (guide == kNone) {
        begin = close(begin);
        last_drawn = nullptr;
        skip.add(c, r, amino ? Reason::NoCA : Reason::NoP);
        continue;
      }
      Trace t{};
      t.p = pos(mol.atoms[guide]);
      t.residue = r;
      t.guide = guide;
      t.nucleic = !amino;
      if (amino) {
        if (at.has(kC) && at.has(kO))
          t.hint = pos(mol.atoms[at.at[kO]]) - pos(mol.atoms[at.at[kC]]);
        chem::Secondary s = r < ss.size() ? ss[r] : chem::Secondary::Coil;
        t.shape = kind != chem::ResidueKind::AminoAcid ? Shape::Coil
                  : chem::is_helix(s)                  ? Shape::Helix
                  : chem::is_strand(s)                 ? Shape::Strand
                                                       : Shape::Coil;
      } else {
        t.shape = Shape::Nucleic;
        // Purines have N9 (bonded to C1'), and their Watson-Crick edge is N1; pyrimidines
        // are bonded by N1 and pair at N3.
        uint32_t end = at.has(kN9) ? at.at[kN1] : at.at[kN3];
        if (end != kNone) {
          t.has_base = true;
          t.base_to = pos(mol.atoms[end]);
          t.hint = t.base_to - t.p;
          // The six-ring's normal from its two diagonals N1-C4 and C2-C5.
          if (at.has(kN1) && at.has(kC4r) && at.has(kC2) && at.has(kC5))
            t.base_plane = glm::cross(pos(mol.atoms[at.at[kC4r]]) - pos(mol.atoms[at.at[kN1]]),
                                      pos(mol.atoms[at.at[kC5]]) - pos(mol.atoms[at.at[kC2]]));
        }
      }
      // A break: too far from the previous residue, or a change between protein and
      // nucleic acid.
      if (b.trace.size() > begin) {
        const Trace& prev = b.trace.back();
        float step = prev.nucleic ? kMaxNucleicStep : kMaxProteinStep;
        vec3 d = t.p - prev.p;
        if (prev.nucleic != t.nucleic || !(glm::dot(d, d) <= step * step)) begin = close(begin);
      }
      b.trace.push_back(t);
      last_drawn = &res;
    }
    close(begin);
    skip.flush();
  }

  // 2. Arrowheads: a strand's last residue in its segment. A strand of one residue (an
  // isolated bridge) is drawn as coil: an arrowhead alone says nothing.
  for (const Segment& seg : b.segments)
    for (uint32_t i = seg.begin; i < seg.end; ++i) {
      if (b.trace[i].shape != Shape::Strand) continue;
      uint32_t j = i;
      while (j + 1 < seg.end && b.trace[j + 1].shape == Shape::Strand) ++j;
      if (j == i)
        b.trace[i].shape = Shape::Coil;
      else
        b.trace[j].shape = Shape::Arrow;
      i = j;
    }

  // 3. The bound (indices are 32-bit), and one reservation for everything that fits.
  const size_t max_vertices = std::min<size_t>(options.max_vertices, UINT32_MAX);
  size_t total_v = 0, total_i = 0;
  bool full = false;
  for (Segment& seg : b.segments) {
    size_t v, ix;
    b.count(seg, v, ix);
    if (full || total_v + v > max_vertices) {
      full = true;
      seg.drawn = false;
      continue;
    }
    total_v += v;
    total_i += ix;
  }
  b.mesh.vertices.reserve(total_v);
  b.mesh.indices.reserve(total_i);
  size_t longest = 0;
  for (const Segment& seg : b.segments)
    if (seg.drawn) longest = std::max<size_t>(longest, seg.end - seg.begin);
  b.frames.reserve((longest > 0 ? longest - 1 : 0) * size_t(S) + 1);
  b.sides.reserve(longest);
  b.angles.reserve(longest);

  // 4. The mesh.
  for (const Segment& seg : b.segments) {
    if (seg.drawn) {
      b.emit(seg);
    } else {
      for (uint32_t i = seg.begin; i < seg.end; ++i) {
        const chem::Residue& r = mol.residues[b.trace[i].residue];
        skip.add(r.chain, b.trace[i].residue, Reason::Budget);
      }
    }
  }
  skip.flush();

  // 5. What was not drawn, in words.
  for (const SkipList::Run& run : skip.runs) {
    const chem::Chain& ch = mol.chains[run.chain];
    std::string line = "chain ";
    line += ch.name[0] ? ch.name : "(blank)";
    line += ' ';
    line += residue_label(mol.residues[run.first]);
    if (run.last != run.first) {
      line += '-';
      line += residue_label(mol.residues[run.last]);
    }
    line += ": ";
    line += reason_text(run.reason);
    b.mesh.skipped.push_back(std::move(line));
  }
  if (skip.more)
    b.mesh.skipped.push_back("and " + std::to_string(skip.more) +
                             " more runs of residues not drawn");
  return std::move(b.mesh);
}

}  // namespace sx3d::render
