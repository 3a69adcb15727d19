#include "x3d/molecule_scene.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "base/error.h"
#include "base/huge_pages.h"
#include "base/run_together.h"
#include "slc/slc.h"
#include "x3d/atom_shader_sources.h"
#include "x3d/field_text.h"
#include "x3d/source_code.h"

namespace sx3d::x3d {
namespace {

using chem::ElementClass;

constexpr float kPi = 3.14159265f;
constexpr float kHalfTurn = 3.1416f;  // rotation angle of half bonds, as written
// The instanced profile's: three decimals like every other number there (the writer's fast
// path, one byte less); pi - 3.142 moves a bond end by 0.0003 A.
constexpr float kInstancedHalfTurn = 3.142f;

struct ShaderDefaults {
  float ka = 0.2f, kd = 0.7f, ks = 0.5f, phong_n = 32, transparency = 0;
  float light[3] = {5, 5, 10};
};
constexpr ShaderDefaults kShader;

float round3(float v) {
  return std::round(v * 1000.0f) / 1000.0f;
}

// round3 for the instanced profile's millions of numbers: no libm call (the product is exact
// in double, halves go away from zero as std::round's do), never -0 (one byte less).
[[gnu::always_inline]] inline float fast_round3(float v) {
  double t = static_cast<double>(v) * 1000.0;
  if (!(std::fabs(t) < 1e15)) return round3(v);
  auto n = static_cast<int64_t>(t + (t < 0 ? -0.5 : 0.5));
  return static_cast<float>(n) / 1000.0f;
}

struct Vec {
  float x, y, z;
};
Vec operator-(Vec a, Vec b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
Vec operator+(Vec a, Vec b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
Vec operator*(Vec a, float s) {
  return {a.x * s, a.y * s, a.z * s};
}
float length(Vec a) {
  return std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z);
}
Vec cross(Vec a, Vec b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

Vec position(const chem::Atom& a) {
  return {a.x, a.y, a.z};
}

// A half bond: a cylinder of the given length around center, rotated from +y onto dir.
struct Half {
  Vec center;
  Vec axis;  // rotation axis; the angle is always a half turn
  float length;
};

// Rotating +y onto a direction d is a half turn about the bisector of +y and d: no trig,
// which keeps the XSLT (no sin/cos/acos in XSLT 1.0) computing the same numbers.
Vec half_turn_axis(Vec d) {
  Vec h = {d.x, d.y + 1.0f, d.z};
  float n = length(h);
  if (n < 1e-6f) return {1, 0, 0};
  return h * (1.0f / n);
}

Half make_half(Vec from, Vec to) {
  Vec d = to - from;
  float len = length(d);
  Vec dir = len > 0 ? d * (1.0f / len) : Vec{0, 1, 0};
  return {(from + to) * 0.5f, half_turn_axis(dir), len};
}

// Where the instanced profile writes the next bond cylinder of each pair of element classes.
struct Cursor {
  float* t = nullptr;  // translations
  float* r = nullptr;  // rotations
  float* s = nullptr;  // scales
};
constexpr size_t kClasses = chem::kElementClassCount;
using PairCursors = std::array<std::array<Cursor, kClasses>, kClasses>;
using PairCounts = std::array<std::array<size_t, kClasses>, kClasses>;
// Bonds under 1e-4 A have no direction: left out of the instanced profile. (Squared, so that
// counting them costs no square root; d and -d give the same answer.)
bool too_short(Vec d) {
  return d.x * d.x + d.y * d.y + d.z * d.z < 1e-8f;
}
// From this many bonds the instanced profile fills them in two halves at once.
constexpr size_t kParallelBondsFrom = 32768;

// How many parallel cylinders draw a bond of that order.
int strands(chem::BondOrder order) {
  switch (order) {
    case chem::BondOrder::Double:
    case chem::BondOrder::Aromatic:
      return 2;
    case chem::BondOrder::Triple:
      return 3;
    default:
      return 1;
  }
}

Vec perpendicular(Vec dir) {
  Vec p = cross(dir, {0, 0, 1});
  if (length(p) < 1e-3f) p = cross(dir, {0, 1, 0});
  return p * (1.0f / length(p));
}

void push3(std::vector<float>& v, Vec p) {
  v.push_back(round3(p.x));
  v.push_back(round3(p.y));
  v.push_back(round3(p.z));
}

Value color_value(chem::Rgb c) {
  return make_floats(FieldType::SFColor, {c.r, c.g, c.b});
}

struct Builder {
  const chem::Molecule& mol;
  const MoleculeSceneOptions& opt;
  Scene s;
  bool instanced = false;
  float bond_radius = chem::style_params(Style::kBallAndStick).bond_radius;
  float lod_near = 0, lod_far = 0;
  std::array<int, chem::kElementClassCount> atom_proto{};
  int bond_proto = -1;

  Builder(const chem::Molecule& m, const MoleculeSceneOptions& o) : mol(m), opt(o) {
    atom_proto.fill(-1);
  }

  static ElementClass class_of(const chem::Atom& a) { return chem::element_class(a.element); }

  // The atom shader's fields with their manifest defaults, baseColor the class colour.
  static std::vector<std::pair<std::string, Value>> atom_fields(chem::Rgb colour) {
    return {
        {"baseColor", color_value(colour)},
        {"Ka", make_float(kShader.ka)},
        {"Kd", make_float(kShader.kd)},
        {"Ks", make_float(kShader.ks)},
        {"phongN", make_float(kShader.phong_n)},
        {"transparency", make_float(kShader.transparency)},
        {"lightPosition",
         make_floats(FieldType::SFVec3f, {kShader.light[0], kShader.light[1], kShader.light[2]})},
    };
  }
  static std::vector<std::pair<std::string, Value>> fields_of(const ClassLook* look,
                                                              chem::Rgb colour) {
    return look ? look->fields : atom_fields(colour);
  }
  static bool has_field(const ClassLook* look, std::string_view name) {
    if (!look) return true;  // the atom shader has them all
    for (const auto& [n, v] : look->fields)
      if (n == name) return true;
    return false;
  }

  // Field declarations and IS connections that hand the shader uniforms in.
  void add_shader_fields(NodeId shader, bool connect, chem::Rgb colour,
                         const ClassLook* look = nullptr) {
    for (auto& [name, value] : fields_of(look, colour)) {
      FieldDecl d;
      d.name = name;
      d.type = value.type;
      d.access = AccessType::kInputOutput;
      if (connect) {
        d.value = Value(d.type);
        s.node(shader).is.push_back({d.name, d.name});
      } else {
        d.value = std::move(value);
        d.has_value = true;
      }
      s.node(shader).decls.push_back(std::move(d));
    }
  }

  void add_interface_shader_fields(ProtoDeclare& p, chem::Rgb colour,
                                   const ClassLook* look = nullptr) {
    for (auto& [name, value] : fields_of(look, colour)) {
      FieldDecl d;
      d.name = name;
      d.type = value.type;
      d.access = AccessType::kInputOutput;
      d.value = std::move(value);
      d.has_value = true;
      p.interface.push_back(std::move(d));
    }
  }

  // Appearance { Material; ComposedShader { fields; parts } }: the atom shader, or the
  // class's own style (look).
  NodeId shader_appearance(bool in_proto, chem::Rgb colour, std::string_view vertex,
                           const ClassLook* look = nullptr) {
    NodeId app = s.add_node("Appearance");
    NodeId mat = s.add_node("Material");
    if (in_proto && has_field(look, "baseColor")) {
      s.node(mat).is.push_back({"diffuseColor", "baseColor"});
    } else {
      s.set(mat, "diffuseColor", color_value(colour));
    }
    if (in_proto && has_field(look, "transparency"))
      s.node(mat).is.push_back({"transparency", "transparency"});
    s.add_child(app, "material", mat);
    NodeId shader = s.add_node("ComposedShader");
    s.set(shader, "language", make_string("GLSL"));
    add_shader_fields(shader, in_proto, colour, look);
    bool own = look && !look->fragment.empty();
    for (int stage = 0; stage < 2; ++stage) {
      std::string_view text =
          stage == 0 ? (own ? std::string_view(look->vertex) : vertex)
                     : (own ? std::string_view(look->fragment) : atom_fragment_shader());
      NodeId part = s.add_node("ShaderPart");
      s.set(part, "type", make_string(stage == 0 ? "VERTEX" : "FRAGMENT"));
      s.set(part, "sourceCode", make_string(shader_data_url(stage == 0, text)));
      s.add_child(shader, "parts", part);
    }
    s.add_child(app, "shaders", shader);
    return app;
  }

  NodeId material_appearance(bool in_proto, chem::Rgb colour, bool emissive,
                             const ClassLook* look = nullptr) {
    NodeId app = s.add_node("Appearance");
    NodeId mat = s.add_node("Material");
    const char* field = emissive ? "emissiveColor" : "diffuseColor";
    if (in_proto && has_field(look, "baseColor")) {
      s.node(mat).is.push_back({field, "baseColor"});
    } else {
      s.set(mat, field, color_value(colour));
    }
    if (in_proto && has_field(look, "transparency"))
      s.node(mat).is.push_back({"transparency", "transparency"});
    s.add_child(app, "material", mat);
    return app;
  }

  // The geometry in three levels of quality, or the shader level alone.
  NodeId quality_levels(NodeId (Builder::*geometry)(), chem::Rgb colour, bool far_points,
                        const ClassLook* look = nullptr) {
    auto shape = [&](NodeId app) {
      NodeId sh = s.add_node("Shape");
      s.add_child(sh, "appearance", app);
      s.add_child(sh, "geometry", (this->*geometry)());
      return sh;
    };
    NodeId near = shape(shader_appearance(true, colour, atom_vertex_shader(), look));
    if (!opt.loq) return near;
    NodeId lod = s.add_node("LOD");
    s.set(lod, "range", make_floats(FieldType::MFFloat, {round3(lod_near), round3(lod_far)}));
    s.add_child(lod, "children", near);
    s.add_child(lod, "children", shape(material_appearance(true, colour, false, look)));
    if (far_points) {
      NodeId far = s.add_node("Shape");
      s.add_child(far, "appearance", material_appearance(true, colour, true, look));
      NodeId points = s.add_node("PointSet");
      NodeId coord = s.add_node("Coordinate");
      s.set(coord, "point", make_floats(FieldType::MFVec3f, {0, 0, 0}));
      s.add_child(points, "coord", coord);
      s.add_child(far, "geometry", points);
      s.add_child(lod, "children", far);
    } else {
      s.add_child(lod, "children", s.add_node("Group"));  // far away: nothing
    }
    return lod;
  }

  NodeId sphere_geometry() {
    NodeId sp = s.add_node("Sphere");
    s.node(sp).is.push_back({"radius", "radius"});
    return sp;
  }
  NodeId cylinder_geometry() {
    NodeId c = s.add_node("Cylinder");
    s.set(c, "bottom", make_bool(false));
    s.set(c, "top", make_bool(false));
    s.node(c).is.push_back({"height", "length"});
    s.node(c).is.push_back({"radius", "radius"});
    return c;
  }

  static FieldDecl decl(const char* name, AccessType access, Value v) {
    FieldDecl d;
    d.name = name;
    d.type = v.type;
    d.access = access;
    d.has_value = true;
    d.value = std::move(v);
    return d;
  }

  int atom_prototype(ElementClass c, float default_radius) {
    const chem::ElementClassInfo& info = chem::element_class_info(c);
    ProtoDeclare p;
    p.name = info.name;
    p.interface.push_back(
        decl("position", AccessType::kInputOutput, make_floats(FieldType::SFVec3f, {0, 0, 0})));
    p.interface.push_back(
        decl("radius", AccessType::kInitializeOnly, make_float(round3(default_radius))));
    p.interface.push_back(decl("info", AccessType::kInputOutput, make_strings({})));
    if (opt.labels)
      p.interface.push_back(decl("label", AccessType::kInitializeOnly, make_strings({})));
    const ClassLook* look = opt.class_looks[size_t(c)] ? &*opt.class_looks[size_t(c)] : nullptr;
    add_interface_shader_fields(p, info.colour, look);
    NodeId t = s.add_node("Transform");
    s.node(t).is.push_back({"translation", "position"});
    NodeId meta = s.add_node("MetadataString");
    s.set(meta, "name", make_string("atom"));
    s.node(meta).is.push_back({"value", "info"});
    s.add_child(t, "metadata", meta);
    s.add_child(t, "children", quality_levels(&Builder::sphere_geometry, info.colour, true, look));
    if (opt.labels) {
      NodeId bb = s.add_node("Billboard");
      s.set(bb, "axisOfRotation", make_floats(FieldType::SFVec3f, {0, 0, 0}));
      NodeId lt = s.add_node("Transform");
      s.set(lt, "translation",
            make_floats(FieldType::SFVec3f, {0, 0, round3(default_radius + 0.05f)}));
      NodeId sh = s.add_node("Shape");
      NodeId app = s.add_node("Appearance");
      NodeId mat = s.add_node("Material");
      s.set(mat, "diffuseColor", make_floats(FieldType::SFColor, {1, 1, 1}));
      s.add_child(app, "material", mat);
      s.add_child(sh, "appearance", app);
      NodeId text = s.add_node("Text");
      s.node(text).is.push_back({"string", "label"});
      NodeId font = s.add_node("FontStyle");
      s.set(font, "justify", make_strings({"MIDDLE", "MIDDLE"}));
      s.set(font, "size", make_float(0.5f));
      s.add_child(text, "fontStyle", font);
      s.add_child(sh, "geometry", text);
      s.add_child(lt, "children", sh);
      s.add_child(bb, "children", lt);
      s.add_child(t, "children", bb);
    }
    p.body.push_back({Statement::kNode, t});
    return s.add_proto(std::move(p));
  }

  int bond_prototype() {
    ProtoDeclare p;
    p.name = "Bond";
    p.interface.push_back(
        decl("position", AccessType::kInputOutput, make_floats(FieldType::SFVec3f, {0, 0, 0})));
    p.interface.push_back(decl("rotation", AccessType::kInputOutput,
                               make_floats(FieldType::SFRotation, {0, 0, 1, 0})));
    p.interface.push_back(decl("length", AccessType::kInitializeOnly, make_float(1)));
    p.interface.push_back(
        decl("radius", AccessType::kInitializeOnly, make_float(round3(bond_radius))));
    add_interface_shader_fields(p, chem::element_class_info(ElementClass::Other).colour);
    NodeId t = s.add_node("Transform");
    s.node(t).is.push_back({"translation", "position"});
    s.node(t).is.push_back({"rotation", "rotation"});
    s.add_child(t, "children",
                quality_levels(&Builder::cylinder_geometry,
                               chem::element_class_info(ElementClass::Other).colour, false));
    p.body.push_back({Statement::kNode, t});
    return s.add_proto(std::move(p));
  }

  std::string info_residue(const chem::Atom& a) const {
    const chem::Residue& r = mol.residue_of(a);
    std::string out = r.name;
    if (!out.empty() || r.seqnum) {
      out += ' ';
      out += std::to_string(r.seqnum);
      if (r.icode) out += r.icode;
    }
    return out;
  }

  void header(const std::string& title) {
    s.version = "4.0";
    s.profile = "Immersive";
    s.components.push_back({"Shaders", 1});
    // X_ITE defines InstancedShape in its own component and refuses the node without it.
    if (instanced) s.components.push_back({"X_ITE", 1});
    s.meta.push_back({"title", title, {}});
    s.meta.push_back({"generator", "shaderx3d cml2x3d", {}});
    s.meta.push_back({"description",
                      std::string("style ") + std::string(style_name(opt.style)) + ", profile " +
                          (instanced ? "instanced" : "classic") + ", " +
                          std::to_string(mol.atoms.size()) + " atoms",
                      {}});
    NodeId wi = s.add_root_node("WorldInfo");
    s.set(wi, "title", make_string(title));
    NodeId nav = s.add_root_node("NavigationInfo");
    s.set(nav, "type", make_strings({"EXAMINE", "ANY"}));
  }

  void viewpoint(Vec lo, Vec hi, float max_radius) {
    Vec c = (lo + hi) * 0.5f;
    float r = length(hi - lo) * 0.5f + max_radius;
    if (r < 1) r = 1;
    float dist = r / std::sin(kPi / 8);  // fieldOfView pi/4 sees r at that distance
    lod_near = 1.5f * dist;
    lod_far = 4.0f * dist;
    NodeId vp = s.add_root_node("Viewpoint");
    s.set(vp, "description", make_string("Molecule"));
    s.set(vp, "position",
          make_floats(FieldType::SFVec3f, {round3(c.x), round3(c.y), round3(c.z + dist)}));
    s.set(vp, "centerOfRotation",
          make_floats(FieldType::SFVec3f, {round3(c.x), round3(c.y), round3(c.z)}));
  }

  void wireframe(NodeId group) {
    // One IndexedLineSet: atoms and bond midpoints as points, each half bond a polyline
    // coloured by its atom's class.
    NodeId shape = s.add_node("Shape");
    NodeId lines = s.add_node("IndexedLineSet");
    s.set(lines, "colorPerVertex", make_bool(false));
    std::vector<float> points;
    points.reserve((mol.atoms.size() + mol.bonds.size()) * 3);
    for (const chem::Atom& a : mol.atoms) push3(points, position(a));
    std::vector<int32_t> index, colors;
    index.reserve(mol.bonds.size() * 6);
    auto n_atoms = static_cast<int32_t>(mol.atoms.size());
    for (size_t i = 0; i < mol.bonds.size(); ++i) {
      const chem::Bond& b = mol.bonds[i];
      Vec m = (position(mol.atoms[b.a]) + position(mol.atoms[b.b])) * 0.5f;
      push3(points, m);
      int32_t mid = n_atoms + static_cast<int32_t>(i);
      index.insert(index.end(),
                   {static_cast<int32_t>(b.a), mid, -1, mid, static_cast<int32_t>(b.b), -1});
      colors.push_back(static_cast<int32_t>(class_of(mol.atoms[b.a])));
      colors.push_back(static_cast<int32_t>(class_of(mol.atoms[b.b])));
    }
    s.set(lines, "colorIndex", make_ints(std::move(colors)));
    s.set(lines, "coordIndex", make_ints(std::move(index)));
    NodeId color = s.add_node("Color");
    std::vector<float> palette;
    for (int c = 0; c < chem::kElementClassCount; ++c) {
      chem::Rgb k = chem::element_class_info(static_cast<ElementClass>(c)).colour;
      palette.insert(palette.end(), {k.r, k.g, k.b});
    }
    s.set(color, "color", make_floats(FieldType::MFColor, std::move(palette)));
    s.add_child(lines, "color", color);
    NodeId coord = s.add_node("Coordinate");
    s.set(coord, "point", make_floats(FieldType::MFVec3f, std::move(points)));
    s.add_child(lines, "coord", coord);
    s.add_child(shape, "geometry", lines);
    s.add_child(group, "children", shape);
  }

  void classic(NodeId group) {
    for (const chem::Atom& a : mol.atoms) {
      ElementClass c = class_of(a);
      int& proto = atom_proto[static_cast<size_t>(c)];
      float r = atom_radius(mol, a, opt.style);
      if (proto < 0) proto = atom_prototype(c, r);
      NodeId inst = s.add_node("");
      Node& n = s.node(inst);
      n.type = chem::element_class_info(c).name;
      n.kind = NodeKind::kProtoInstance;
      n.spec = -1;
      n.proto = proto;
      std::vector<float> p;
      push3(p, position(a));
      n.fields.push_back({"position", make_floats(FieldType::SFVec3f, std::move(p))});
      n.fields.push_back({"radius", make_float(round3(r))});
      const chem::Chain& chain = mol.chain_of(a);
      n.fields.push_back(
          {"info", make_strings({std::to_string(a.serial), a.name, info_residue(a), chain.name})});
      if (opt.labels)
        n.fields.push_back({"label", make_strings({chem::element_info(a.element).symbol})});
      s.add_child(group, "children", inst);
    }
    if (opt.style == Style::kSpacefill) return;
    for (const chem::Bond& b : mol.bonds) {
      const chem::Atom& a1 = mol.atoms[b.a];
      const chem::Atom& a2 = mol.atoms[b.b];
      Vec p1 = position(a1), p2 = position(a2);
      Vec d = p2 - p1;
      float len = length(d);
      if (len < 1e-4f) continue;
      int k = opt.style == Style::kSticks ? 1 : strands(b.order);
      Vec perp = k > 1 ? perpendicular(d * (1.0f / len)) : Vec{0, 0, 0};
      float radius = k > 1 ? bond_radius * 0.6f : bond_radius;
      float spacing = bond_radius * 1.5f;
      Vec mid = (p1 + p2) * 0.5f;
      for (int j = 0; j < k; ++j) {
        float off = (static_cast<float>(j) - static_cast<float>(k - 1) * 0.5f) * spacing;
        Vec o = perp * off;
        for (int side = 0; side < 2; ++side) {
          const chem::Atom& atom = side == 0 ? a1 : a2;
          Half h = make_half((side == 0 ? p1 : p2) + o, mid + o);
          if (bond_proto < 0) bond_proto = bond_prototype();
          NodeId inst = s.add_node("");
          Node& n = s.node(inst);
          n.type = "Bond";
          n.kind = NodeKind::kProtoInstance;
          n.spec = -1;
          n.proto = bond_proto;
          std::vector<float> p;
          push3(p, h.center);
          n.fields.push_back({"position", make_floats(FieldType::SFVec3f, std::move(p))});
          n.fields.push_back(
              {"rotation", make_floats(FieldType::SFRotation, {round3(h.axis.x), round3(h.axis.y),
                                                               round3(h.axis.z), kHalfTurn})});
          n.fields.push_back({"length", make_float(round3(h.length))});
          if (k > 1) n.fields.push_back({"radius", make_float(round3(radius))});
          n.fields.push_back(
              {"baseColor", color_value(chem::element_class_info(class_of(atom)).colour)});
          s.add_child(group, "children", inst);
        }
      }
    }
  }

  // Shader parts shared by every InstancedShape (DEF once, USE after): a scene of many
  // shapes carries each source once.
  NodeId shared_part(NodeId& slot, const char* def, bool vertex, std::string_view code) {
    if (slot != kNoNode) return slot;
    slot = s.add_node("ShaderPart", def);
    s.set(slot, "type", make_string(vertex ? "VERTEX" : "FRAGMENT"));
    s.set(slot, "sourceCode", make_string(shader_data_url(vertex, code)));
    return slot;
  }
  NodeId atom_vertex_part = kNoNode, atom_fragment_part = kNoNode;
  NodeId bond_vertex_part = kNoNode, bond_fragment_part = kNoNode;

  // Appearance { Material; ComposedShader } of an instanced shape: the atom shader with
  // baseColor, or (bond) the bond shader with baseColorA for the half at y < 0 and
  // baseColorB for the other (the Material, for browsers without shaders, has colour a).
  NodeId instanced_appearance(chem::Rgb a, chem::Rgb b, bool bond) {
    NodeId app = s.add_node("Appearance");
    NodeId mat = s.add_node("Material");
    s.set(mat, "diffuseColor", color_value(a));
    s.add_child(app, "material", mat);
    NodeId shader = s.add_node("ComposedShader");
    s.set(shader, "language", make_string("GLSL"));
    add_shader_fields(shader, false, a);
    if (bond) {
      std::vector<FieldDecl>& decls = s.node(shader).decls;
      decls[0].name = "baseColorA";
      FieldDecl second = decls[0];
      second.name = "baseColorB";
      second.value = color_value(b);
      decls.insert(decls.begin() + 1, std::move(second));
    }
    const AtomShaderSources& src = atom_shader_sources();
    s.add_child(shader, "parts",
                bond ? shared_part(bond_vertex_part, "BondVertex", true, src.bond_vertex)
                     : shared_part(atom_vertex_part, "AtomVertex", true, src.instanced_vertex));
    s.add_child(shader, "parts",
                bond ? shared_part(bond_fragment_part, "BondFragment", false, src.bond_fragment)
                     : shared_part(atom_fragment_part, "AtomFragment", false, src.fragment));
    s.add_child(app, "shaders", shader);
    return app;
  }

  // The instanced cylinders of bonds [begin, end), each pair's at its cursor.
  void fill_bonds(const chem::Bond* begin, const chem::Bond* end, const std::vector<uint8_t>& cls,
                  bool sticks, PairCursors& at) const {
    const float spacing = bond_radius * 1.5f;
    for (const chem::Bond* b = begin; b < end; ++b) {
      uint32_t ia = b->a, ib = b->b;
      if (cls[ia] > cls[ib]) std::swap(ia, ib);
      Vec p1 = position(mol.atoms[ia]), p2 = position(mol.atoms[ib]);
      Vec d = p2 - p1;
      if (too_short(d)) continue;
      float len = length(d);
      Vec dir = d * (1.0f / len);
      Vec axis = half_turn_axis(dir);
      Cursor& c = at[cls[ia]][cls[ib]];
      int k = sticks ? 1 : strands(b->order);
      float thin = k > 1 ? 0.6f : 1.0f;
      float l3 = fast_round3(len);
      float ax = fast_round3(axis.x), ay = fast_round3(axis.y), az = fast_round3(axis.z);
      Vec mid = (p1 + p2) * 0.5f;
      Vec perp = k > 1 ? perpendicular(dir) : Vec{0, 0, 0};
      for (int j = 0; j < k; ++j) {
        Vec m = k > 1 ? mid + perp * ((static_cast<float>(j) - static_cast<float>(k - 1) * 0.5f) *
                                      spacing)
                      : mid;
        c.t[0] = fast_round3(m.x);
        c.t[1] = fast_round3(m.y);
        c.t[2] = fast_round3(m.z);
        c.t += 3;
        c.r[0] = ax;
        c.r[1] = ay;
        c.r[2] = az;
        c.r[3] = kInstancedHalfTurn;
        c.r += 4;
        c.s[0] = thin;
        c.s[1] = l3;
        c.s[2] = thin;
        c.s += 3;
      }
    }
  }

  void instanced_shapes(NodeId group) {
    // The per-instance arrays are sized first and written through cursors: a million atoms
    // grown by push_back (or insert, a memmove call per value) spend more time copying and
    // faulting in pages than building.
    struct PerClass {
      std::vector<float> translations, scales;
      std::vector<int32_t> serials;
      float* t = nullptr;
      float* s = nullptr;
      int32_t* serial = nullptr;
      float radius = -1;
      bool uniform = true;
    };
    // Bonds by pair of classes (a <= b): one cylinder per strand, from the atom of class a
    // (cylinder y = -0.5) to the atom of class b (y = +0.5).
    struct PerPair {
      std::vector<float> translations, rotations, scales;
    };
    std::array<PerClass, kClasses> per;
    std::array<std::array<PerPair, kClasses>, kClasses> pairs;
    std::vector<uint8_t> cls(mol.atoms.size());
    std::array<size_t, kClasses> atoms_of{};
    for (size_t i = 0; i < mol.atoms.size(); ++i) {
      const chem::Atom& a = mol.atoms[i];
      auto c = static_cast<uint8_t>(class_of(a));
      cls[i] = c;
      ++atoms_of[c];
      PerClass& pc = per[c];
      float r = fast_round3(atom_radius(mol, a, opt.style));
      if (pc.radius < 0) pc.radius = r;
      if (r != pc.radius) pc.uniform = false;
    }
    const bool sticks = opt.style == Style::kSticks;
    const bool bonds = opt.style != Style::kSpacefill;
    // The bonds are filled in two halves at once (natively): each half's cylinders go to
    // their own stretch of each pair's arrays, so the text is the same as one pass writes.
    const bool together = kRunsTogether && bonds && mol.bonds.size() >= kParallelBondsFrom;
    const size_t half = together ? mol.bonds.size() / 2 : mol.bonds.size();
    auto in_two = [&](auto&& a, auto&& b) {
      if (together) return run_together(a, b);
      a();
      b();
    };
    std::array<PairCounts, 2> counts{};
    if (bonds)
      for (size_t i = 0; i < mol.bonds.size(); ++i) {
        const chem::Bond& b = mol.bonds[i];
        // The same test as fill_bonds's, so each stretch is exactly filled.
        if (too_short(position(mol.atoms[b.b]) - position(mol.atoms[b.a]))) continue;
        auto [lo, hi] = std::minmax(cls[b.a], cls[b.b]);
        counts[i >= half][lo][hi] += sticks ? 1 : static_cast<size_t>(strands(b.order));
      }
    auto size = [](auto& v, size_t n) {
      v.reserve(n);
      advise_huge_pages(v.data(), n * sizeof(v[0]));
      v.resize(n);
      return v.data();
    };
    auto cylinders = [&](size_t c, size_t d) { return counts[0][c][d] + counts[1][c][d]; };
    // Sizing zeroes the arrays, their first touch: at a million atoms as long as filling
    // them, so the two threads share it as well, about half the bytes each.
    auto size_atoms_and_translations = [&] {
      for (size_t c = 0; c < kClasses; ++c) {
        PerClass& pc = per[c];
        pc.t = size(pc.translations, atoms_of[c] * 3);
        pc.serial = size(pc.serials, atoms_of[c]);
        if (!pc.uniform) pc.s = size(pc.scales, atoms_of[c] * 3);
        for (size_t d = c; d < kClasses; ++d) size(pairs[c][d].translations, cylinders(c, d) * 3);
      }
    };
    auto size_rotations_and_scales = [&] {
      for (size_t c = 0; c < kClasses; ++c)
        for (size_t d = c; d < kClasses; ++d) {
          size(pairs[c][d].rotations, cylinders(c, d) * 4);
          size(pairs[c][d].scales, cylinders(c, d) * 3);
        }
    };
    in_two(size_atoms_and_translations, size_rotations_and_scales);
    std::array<PairCursors, 2> cursors{};
    for (size_t c = 0; c < kClasses; ++c)
      for (size_t d = c; d < kClasses; ++d) {
        PerPair& pp = pairs[c][d];
        size_t first = counts[0][c][d];
        Cursor at{pp.translations.data(), pp.rotations.data(), pp.scales.data()};
        cursors[0][c][d] = at;
        cursors[1][c][d] = {at.t + first * 3, at.r + first * 4, at.s + first * 3};
      }
    auto fill_atoms = [&] {
      for (size_t i = 0; i < mol.atoms.size(); ++i) {
        const chem::Atom& a = mol.atoms[i];
        PerClass& pc = per[cls[i]];
        pc.t[0] = fast_round3(a.x);
        pc.t[1] = fast_round3(a.y);
        pc.t[2] = fast_round3(a.z);
        pc.t += 3;
        *pc.serial++ = a.serial;
        if (pc.s) {
          pc.s[0] = pc.s[1] = pc.s[2] = fast_round3(atom_radius(mol, a, opt.style));
          pc.s += 3;
        }
      }
    };
    const chem::Bond* all = mol.bonds.data();
    auto first_half = [&] {
      if (bonds) fill_bonds(all, all + half, cls, sticks, cursors[0]);
    };
    auto second_half = [&] {
      if (bonds) fill_bonds(all + half, all + mol.bonds.size(), cls, sticks, cursors[1]);
      fill_atoms();
    };
    in_two(first_half, second_half);
    for (size_t c = 0; c < kClasses; ++c) {
      PerClass& pc = per[c];
      if (pc.translations.empty()) continue;
      const chem::ElementClassInfo& info = chem::element_class_info(static_cast<ElementClass>(c));
      NodeId shape = s.add_node("InstancedShape", std::string(info.name) + "Atoms");
      NodeId meta = s.add_node("MetadataInteger");
      s.set(meta, "name", make_string("serial"));
      s.set(meta, "value", make_ints(std::move(pc.serials)));
      s.add_child(shape, "metadata", meta);
      s.set(shape, "translations", make_floats(FieldType::MFVec3f, std::move(pc.translations)));
      if (!pc.uniform)
        s.set(shape, "scales", make_floats(FieldType::MFVec3f, std::move(pc.scales)));
      s.add_child(shape, "appearance", instanced_appearance(info.colour, info.colour, false));
      NodeId sphere = s.add_node("Sphere");
      s.set(sphere, "radius", make_float(pc.uniform ? pc.radius : 1.0f));
      s.add_child(shape, "geometry", sphere);
      s.add_child(group, "children", shape);
    }
    for (size_t a = 0; a < kClasses; ++a)
      for (size_t b = a; b < kClasses; ++b) {
        PerPair& pp = pairs[a][b];
        if (pp.translations.empty()) continue;
        const chem::ElementClassInfo& ia = chem::element_class_info(static_cast<ElementClass>(a));
        const chem::ElementClassInfo& ib = chem::element_class_info(static_cast<ElementClass>(b));
        NodeId shape =
            s.add_node("InstancedShape", std::string(ia.name) + std::string(ib.name) + "Bonds");
        s.set(shape, "translations", make_floats(FieldType::MFVec3f, std::move(pp.translations)));
        s.set(shape, "rotations", make_floats(FieldType::MFRotation, std::move(pp.rotations)));
        s.set(shape, "scales", make_floats(FieldType::MFVec3f, std::move(pp.scales)));
        s.add_child(shape, "appearance", instanced_appearance(ia.colour, ib.colour, true));
        NodeId cyl = s.add_node("Cylinder");
        s.set(cyl, "bottom", make_bool(false));
        s.set(cyl, "height", make_float(1));
        s.set(cyl, "radius", make_float(round3(bond_radius)));
        s.set(cyl, "top", make_bool(false));
        s.add_child(shape, "geometry", cyl);
        s.add_child(group, "children", shape);
      }
  }

  void mesh_shape(NodeId group, const MeshShape& m) {
    NodeId shape = s.add_node("Shape", m.name);
    NodeId appearance = s.add_node("Appearance");
    NodeId mat = s.add_node("Material");
    // The atom shader's defaults (Ka 0.2, Ks 0.5, phongN 32 of the manifest) as X3D's terms.
    s.set(mat, "ambientIntensity", make_float(0.2f));
    s.set(mat, "specularColor", make_floats(FieldType::SFColor, {0.5f, 0.5f, 0.5f}));
    s.set(mat, "shininess", make_float(0.25f));
    if (m.transparency > 0) s.set(mat, "transparency", make_float(round3(m.transparency)));
    s.add_child(appearance, "material", mat);
    s.add_child(shape, "appearance", appearance);
    // IndexedFaceSet rather than IndexedTriangleSet: VRML97 has only the first, and every X3D
    // browser reads it.
    NodeId set = s.add_node("IndexedFaceSet");
    s.set(set, "solid", make_bool(false));  // a cartoon's ribbons are seen from both sides
    std::vector<int32_t> faces;
    faces.reserve(m.indices.size() / 3 * 4);
    for (size_t i = 0; i + 2 < m.indices.size(); i += 3)
      faces.insert(faces.end(), {m.indices[i], m.indices[i + 1], m.indices[i + 2], -1});
    s.set(set, "coordIndex", make_ints(std::move(faces)));
    NodeId coord = s.add_node("Coordinate");
    std::vector<float> p(m.positions);
    for (float& v : p) v = round3(v);
    s.set(coord, "point", make_floats(FieldType::MFVec3f, std::move(p)));
    s.add_child(set, "coord", coord);
    NodeId normal = s.add_node("Normal");
    std::vector<float> n(m.normals);
    for (float& v : n) v = round3(v);
    s.set(normal, "vector", make_floats(FieldType::MFVec3f, std::move(n)));
    s.add_child(set, "normal", normal);
    NodeId color = s.add_node("Color");
    std::vector<float> c(m.colors);
    for (float& v : c) v = round3(v);
    s.set(color, "color", make_floats(FieldType::MFColor, std::move(c)));
    s.add_child(set, "color", color);
    s.add_child(shape, "geometry", set);
    s.add_child(group, "children", shape);
  }

  Scene build() {
    bool classic_only = opt.labels || opt.loq;
    if (opt.profile == Profile::kInstanced && classic_only)
      throw Error(std::string(opt.labels ? "labels" : "levels of quality") +
                  " need the classic profile (they are per-atom nodes): the instanced profile "
                  "has none");
    instanced =
        opt.profile == Profile::kInstanced || (opt.profile == Profile::kAuto && !classic_only &&
                                               mol.atoms.size() > opt.instanced_threshold);
    // Spacefill draws no bonds and wireframe draws lines: a bond prototype of theirs keeps
    // ball-and-stick's cylinder radius.
    bond_radius =
        chem::style_params(opt.style == Style::kSticks ? Style::kSticks : Style::kBallAndStick)
            .bond_radius;
    std::string title = !opt.title.empty() ? opt.title : !mol.title.empty() ? mol.title : mol.name;
    header(title);
    Vec lo{0, 0, 0}, hi{0, 0, 0};
    float max_r = 0;
    if (!mol.atoms.empty()) {
      lo = hi = position(mol.atoms[0]);
      for (const chem::Atom& a : mol.atoms) {
        lo = {std::min(lo.x, a.x), std::min(lo.y, a.y), std::min(lo.z, a.z)};
        hi = {std::max(hi.x, a.x), std::max(hi.y, a.y), std::max(hi.z, a.z)};
        max_r = std::max(max_r, atom_radius(mol, a, opt.style));
      }
    }
    if (opt.mesh && !opt.mesh->positions.empty()) {
      const std::vector<float>& p = opt.mesh->positions;
      if (mol.atoms.empty()) lo = hi = {p[0], p[1], p[2]};
      for (size_t i = 0; i + 2 < p.size(); i += 3) {
        lo = {std::min(lo.x, p[i]), std::min(lo.y, p[i + 1]), std::min(lo.z, p[i + 2])};
        hi = {std::max(hi.x, p[i]), std::max(hi.y, p[i + 1]), std::max(hi.z, p[i + 2])};
      }
    }
    viewpoint(lo, hi, max_r);
    NodeId group = s.add_node("Group", "Molecule");
    if (opt.mesh && !opt.mesh->indices.empty()) mesh_shape(group, *opt.mesh);
    if (opt.style == Style::kWireframe)
      wireframe(group);
    else if (instanced)
      instanced_shapes(group);
    else
      classic(group);
    s.root.push_back({Statement::kNode, group});
    return std::move(s);
  }
};

}  // namespace

std::optional<Profile> parse_profile(std::string_view n) {
  if (n == "auto") return Profile::kAuto;
  if (n == "classic") return Profile::kClassic;
  if (n == "instanced") return Profile::kInstanced;
  return std::nullopt;
}

float atom_radius(const chem::Molecule&, const chem::Atom& atom, Style style) {
  chem::StyleParams p = chem::style_params(style);
  return p.lines ? 0.0f : chem::atom_radius(p, chem::element_info(atom.element).vdw_radius);
}

Scene molecule_scene(const chem::Molecule& mol, const MoleculeSceneOptions& options) {
  Builder b(mol, options);
  return b.build();
}

const AtomShaderSources& atom_shader_sources() {
  // Converted once: the SLC takes a few hundred microseconds, a scene may be built often.
  static const AtomShaderSources sources = [] {
    AtomShaderSources s;
    slc::ProgramResult r = slc::convert_program(embedded::kAtomVertexCg, embedded::kAtomFragmentCg,
                                                slc::Language::kCg, slc::Language::kGlslEs300);
    // The library's own shader: tests/slc converts it in every direction, so a refusal here
    // is a bug of the SLC, said as such rather than hidden behind a hand-written copy.
    if (!r.ok)
      throw Error("the SLC refused the library's atom shader (shaders/atom, Cg): " +
                  (!r.vertex.ok ? "vertex: " + r.vertex.first_error()
                                : "fragment: " + r.fragment.first_error()));
    s.vertex = std::move(r.vertex.code);
    s.fragment = std::move(r.fragment.code);
    s.instanced_vertex = embedded::kAtomVertexInstanced;
    s.bond_vertex = embedded::kBondVertexInstanced;
    s.bond_fragment = embedded::kBondFragmentInstanced;
    return s;
  }();
  return sources;
}

std::string_view atom_vertex_shader() {
  return atom_shader_sources().vertex;
}
std::string_view atom_fragment_shader() {
  return atom_shader_sources().fragment;
}

}  // namespace sx3d::x3d
