// The X3D scene model shared by the readers, the writers, the CML converter and the WebGL
// renderer. Plain data, built for walking:
//
//   * Every node of a scene lives in Scene::nodes and is named by its index (NodeId). A node's
//     children are NodeIds inside its SFNode / MFNode fields. DEF/USE is sharing: a USE is
//     the same NodeId appearing again (the writers print DEF at the first place in document
//     order and USE after), so a renderer that walks the graph sees the real DAG.
//   * A field value is a flat typed vector (Value): an MFVec3f of n points is 3n floats, an
//     SFRotation is 4 floats, an SFImage is its int32 words. No per-element objects, so
//     large molecules (an InstancedShape of a million translations) are one allocation.
//   * Only fields that were set (in the file, or by a converter) are stored, in the order
//     met; the rest take the defaults of node_types.h (default_value()).
//   * Scene::root and ProtoDeclare::body are statement lists, in document order: nodes,
//     ProtoDeclare / ExternProtoDeclare, ROUTE, IMPORT / EXPORT. A renderer draws the
//     statements of kind kNode and looks at the rest when it needs to.
//   * Prototypes: ProtoDeclare holds the interface (with defaults) and a body of its own
//     nodes (in the same Scene::nodes vector). An instance is a Node of kind kProtoInstance
//     whose fields are the fieldValues; IS/connect lives on the body nodes (Node::is).
//     instantiate() (prototypes.h) expands an instance into plain nodes for a renderer.
//   * Nodes and fields we do not know are kept (kind kUnknown / FieldType::kUnknown with the
//     raw text) and written back unchanged, with a warning in Scene::warnings.
//   * Comments are kept too: between statements in place (kComment), inside a node before
//     the child node they precede (NodeComment), inside a prototype declaration as a list
//     the writers put first in its body, and those of the head (and around the X3D element)
//     in Scene::head_comments. The text is without its
//     markers (<!-- -->, #) and the white space around it; lines are joined by '\n'.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "x3d/node_types.h"

namespace sx3d::x3d {

using NodeId = int32_t;
inline constexpr NodeId kNoNode = -1;

// What a field's components are stored as.
enum class ScalarKind : uint8_t { kBool, kInt32, kFloat, kDouble, kString, kNode, kRaw };

ScalarKind scalar_kind(FieldType type);
// Components per value: 3 for SFVec3f/MFVec3f, 4 for rotations, 16 for SFMatrix4f, 1 for
// scalars, strings and nodes; 0 for SFImage/MFImage (self-sized) and kUnknown.
int components(FieldType type);
bool is_multi(FieldType type);        // MF*
FieldType single_of(FieldType type);  // MFVec3f -> SFVec3f

// A typed field value. data holds one of the vectors, chosen by scalar_kind(type):
// kBool: uint8_t (0/1), kInt32: int32_t (also SFImage words), kFloat: float, kDouble: double
// (SFTime, SF/MFVec*d, SFDouble, matrices *d), kString: std::string, kNode: NodeId
// (kNoNode for NULL), kRaw: std::string (exactly one: the text as read).
struct Value {
  using Data = std::variant<std::vector<uint8_t>, std::vector<int32_t>, std::vector<float>,
                            std::vector<double>, std::vector<std::string>, std::vector<NodeId>>;
  FieldType type = FieldType::kUnknown;
  Data data;

  template <class T>
  static constexpr size_t kIndex = std::is_same_v<T, uint8_t>   ? 0
                                   : std::is_same_v<T, int32_t> ? 1
                                   : std::is_same_v<T, float>   ? 2
                                   : std::is_same_v<T, double>  ? 3
                                                                : 4;

  Value() = default;
  explicit Value(FieldType t);  // empty value of that type (SFNode: one kNoNode)

  // The stored vector; as<int32_t>() for int32 data, nodes() for node references (NodeId
  // is an int32_t too, so the two are told apart by position in the variant).
  template <class T>
  std::vector<T>& as() {
    return std::get<kIndex<T>>(data);
  }
  template <class T>
  const std::vector<T>& as() const {
    return std::get<kIndex<T>>(data);
  }
  std::vector<NodeId>& nodes() { return std::get<5>(data); }
  const std::vector<NodeId>& nodes() const { return std::get<5>(data); }
  // Number of scalar components stored.
  size_t size() const;
  // Number of X3D values (points in an MFVec3f, strings in an MFString).
  size_t count() const;
};

// The value a field has when an encoding needs one but none was given: zeros for SF numbers
// (0 0 1 0 for SFRotation, identity for matrices), "" , FALSE, NULL, 0 0 0 for SFImage; MF empty.
Value zero_value(FieldType type);

// Convenience constructors.
Value make_bool(bool v);
Value make_int(int32_t v);
Value make_float(float v);
Value make_double(FieldType type, double v);  // SFDouble or SFTime
Value make_string(std::string v);
Value make_strings(std::vector<std::string> v);           // MFString
Value make_floats(FieldType type, std::vector<float> v);  // SFVec3f, MFFloat, SFColor ...
Value make_ints(std::vector<int32_t> v);                  // MFInt32
Value make_node(NodeId v);                                // SFNode
Value make_nodes(std::vector<NodeId> v);                  // MFNode
Value make_raw(std::string text);                         // kUnknown: text as read

struct Field {
  std::string name;
  Value value;
};

// A declared field: a ProtoDeclare / ExternProtoDeclare interface field, or a <field> of a
// node with a programmable interface (ComposedShader, ShaderProgram, PackagedShader, Script).
struct FieldDecl {
  std::string name;
  FieldType type = FieldType::SFBool;
  AccessType access = AccessType::kInitializeOnly;
  Value value;  // initial or default value; empty for inputOnly / outputOnly
  bool has_value = false;
  std::string appinfo;  // XML encoding extras, kept for the round trip
  std::string documentation;
  std::string unknown_type;  // the type's name when type is kUnknown (a type we do not know)
};

// <IS><connect nodeField= protoField=/></IS>: the body node's field follows the prototype's.
struct IsConnect {
  std::string node_field;
  std::string proto_field;
};

enum class NodeKind : uint8_t {
  kBuiltin,        // a node type in node_specs()
  kProtoInstance,  // an instance of Scene::protos[proto] (or of an unknown prototype)
  kUnknown,        // a node nobody declared: kept with raw fields
};

// A comment inside a node, placed by the child node (a node of one of its fields) it comes
// before. kNoNode: at the start of the body (also where comments among plain fields,
// declarations and IS go: XML has no place between attributes); kCommentAtEnd: after the
// last child.
inline constexpr NodeId kCommentAtEnd = -2;
struct NodeComment {
  std::string text;
  NodeId before = kNoNode;
};

struct Node {
  std::string type;  // "Transform"; the prototype's name for an instance
  std::string def;   // DEF name, empty when none
  NodeKind kind = NodeKind::kBuiltin;
  int32_t spec = -1;                  // index into node_specs() for kBuiltin
  int32_t proto = -1;                 // index into Scene::protos for kProtoInstance
  std::vector<Field> fields;          // set fields, in order met
  std::vector<FieldDecl> decls;       // <field> declarations (programmable nodes)
  std::vector<IsConnect> is;          // only inside prototype bodies
  std::vector<NodeComment> comments;  // comments inside the node, in order
  int line = 0;                       // where it was read (1-based, 0: made in memory)
  int column = 0;

  const Field* find(std::string_view name) const;
  Field* find(std::string_view name);
};

struct Route {
  std::string from_node, from_field, to_node, to_field;
};

// X3D 4.1 gives both a description (classic: DESCRIPTION "text"); empty when none.
struct Import {  // IMPORT inline.exported AS local
  std::string inline_def, imported_def, as, description;
};
struct Export {  // EXPORT local AS name
  std::string local_def, as, description;
};

struct Statement {
  enum Kind : uint8_t { kNode, kProto, kRoute, kImport, kExport, kComment };
  Kind kind = kNode;
  int32_t index = 0;  // into Scene::nodes / protos / routes / imports / exports / comments
};

struct ProtoDeclare {
  std::string name;
  std::vector<FieldDecl> interface;
  std::vector<Statement> body;   // empty for an ExternProtoDeclare
  bool external = false;         // ExternProtoDeclare
  std::vector<std::string> url;  // ExternProtoDeclare
  // For an ExternProtoDeclare whose url resolved: the index of the ProtoDeclare read from
  // there (in Scene::protos, not in any statement list), whose body instances use.
  int32_t resolved = -1;
  std::string appinfo, documentation;
  std::vector<std::string> comments;  // comments inside the declaration and its interface
  int line = 0;
  const FieldDecl* find(std::string_view field) const;
};

struct Component {
  std::string name;
  int level = 1;
};
struct Unit {
  std::string category, name;
  double conversion_factor = 1;
};
// <meta name= content=/>, with any other attributes (http-equiv, lang, dir, scheme) kept.
struct Meta {
  std::string name, content;
  std::vector<std::pair<std::string, std::string>> other;
};

struct Scene {
  std::string version = "4.0";
  std::string profile = "Immersive";
  std::vector<Component> components;
  std::vector<Unit> units;
  std::vector<Meta> meta;
  std::vector<std::string> head_comments;  // in the head, and before or after the X3D element

  std::vector<Node> nodes;
  std::vector<ProtoDeclare> protos;
  std::vector<Route> routes;
  std::vector<Import> imports;
  std::vector<Export> exports;
  std::vector<std::string> comments;  // the text of kComment statements
  std::vector<Statement> root;        // the Scene element's contents, in order

  // Things kept but not understood ("line 12: unknown node Foo kept").
  std::vector<std::string> warnings;

  Node& node(NodeId id) { return nodes[static_cast<size_t>(id)]; }
  const Node& node(NodeId id) const { return nodes[static_cast<size_t>(id)]; }

  // Appends a built-in node ("Transform"; an unknown name makes a kUnknown node).
  NodeId add_node(std::string_view type, std::string def = {});
  // Appends a node to the Scene's top level.
  NodeId add_root_node(std::string_view type, std::string def = {});
  // Sets (replaces or appends) a field.
  Field& set(NodeId id, std::string_view field, Value value);
  // Appends a child to an MFNode field (creating it), or sets an SFNode field.
  void add_child(NodeId parent, std::string_view field, NodeId child);
  int32_t add_proto(ProtoDeclare proto);        // appends it and a root statement
  int find_proto(std::string_view name) const;  // -1 when none
  NodeId find_def(std::string_view def) const;  // first node with that DEF, kNoNode when none
};

// The node type's own spec of a field (the X3D tables); null for prototype instances, unknown
// nodes and fields the type lacks.
const FieldSpec* spec_field(const Node& node, std::string_view field);
// X3D 4.0's class, id and style, fields of every node (X3DNode) that VRML97 lacks.
bool is_html_field(std::string_view field);

// X3D's name of a field VRML97 named otherwise (LOD level and Switch choice: children,
// Collision collide: enabled); the name itself for every other field.
std::string_view x3d_field_name(const Node& node, std::string_view field);

// The type of a field of a node: the node type's, a declared field's (decls), the
// prototype's interface for instances, SFString for a built-in node's class, id and style;
// kUnknown when none of them knows it.
FieldType field_type(const Scene& scene, const Node& node, std::string_view field);
// What is wrong with a ROUTE from one node's field to another's, or nullopt when nothing is:
// a field the node lacks, an event going the wrong way (the source must send: outputOnly or
// inputOutput; the target must receive: inputOnly or inputOutput) or two types. The names
// set_x and x_changed of an inputOutput field x are its events. Unknown nodes, undeclared
// prototypes and the fields a node was given that its type lacks (kept) are not judged.
std::optional<std::string> route_problem(const Scene& scene, NodeId from,
                                         std::string_view from_field, NodeId to,
                                         std::string_view to_field);

// The value a field has when not set: the spec default or the prototype's interface default.
// Returns an empty Value of kUnknown type when there is none.
Value default_value(const Scene& scene, const Node& node, std::string_view field);
// The containerField a node goes into when the XML encoding does not name one.
std::string_view default_container_field(const Scene& scene, const Node& node);

}  // namespace sx3d::x3d
