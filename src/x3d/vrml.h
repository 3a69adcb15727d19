// The classic VRML encoding: X3D's (.x3dv, "#X3D V3.3 utf8") and VRML97's (.wrl,
// "#VRML V2.0 utf8"), read into the same scene model as the XML encoding.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "x3d/scene.h"
#include "x3d/x3d_xml.h"

namespace sx3d::x3d {

// True when the bytes start with "#VRML" or "#X3D" (after a UTF-8 byte order mark).
bool looks_like_classic(std::string_view bytes);

// Either encoding, read by the reader its bytes call for: classic when they start with
// "#VRML" or "#X3D", XML when they start with '<' (after a byte order mark and white space);
// anything else by options.name (.wrl, .x3dv and their compressed names: classic, which then
// says its header line is missing; otherwise XML). So garbage named .wrl is not "malformed XML".
Scene read_scene(std::string_view bytes, const ReadOptions& options = {});

// The words of the classic encodings that cannot name a node type (DEF, NULL, PROFILE, ...):
// an unknown node of such a name could not be written back, so both readers refuse it.
bool is_classic_keyword(std::string_view word);

// Reads .x3dv and VRML97 .wrl (PROTO, EXTERNPROTO, DEF/USE, ROUTE, IS, Script fields, the
// BS Contact shader nodes). VRML97 names are mapped to X3D ones (LOD level -> children,
// Switch choice -> children). Throws sx3d::ParseError with line:column. VRML 1.0 is refused.
Scene read_vrml(std::string_view bytes, const ReadOptions& options = {});

// "#X3D V4.0 utf8" with PROFILE, COMPONENT, UNIT and META statements.
std::string write_x3dv(const Scene& scene);

struct Vrml97Options {
  // Write Appearance + ComposedShader as the BS Contact nodes the dissertation used
  // (ShaderAppearance, VertexShader, FragmentShader); otherwise they stay X3D nodes.
  bool bs_contact_shaders = false;
};

// "#VRML V2.0 utf8". X3D-only nodes are written as they are (VRML97 browsers that know
// them, like BS Contact for shaders, read them); head meta become comments.
std::string write_vrml97(const Scene& scene, const Vrml97Options& options = {});

// What of the scene VRML97 lacks, for a warning beside write_vrml97's output: the X3D node
// types it uses that are not among VRML97's 54 ("MetadataString (12 nodes)"), sorted; the
// shader nodes not when they go in BS Contact's form. Empty when the file is plain VRML97.
std::vector<std::string> vrml97_missing_nodes(const Scene& scene,
                                              const Vrml97Options& options = {});

}  // namespace sx3d::x3d
