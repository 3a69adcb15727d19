// Code in a scene: the Script, ShaderPart and ShaderProgram nodes, their inline sources and
// the data: URLs our writers give them.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "x3d/scene.h"

namespace sx3d::x3d {

// Script and shader text inline in a url value, as X3D allows: a data: URL ("data:x-shader/
// x-vertex,<source>", which X_ITE requires and we write) or, as older files have it, the bare
// source. Percent escapes are decoded only when all of them are well formed (X_ITE's rule:
// "a % b" in GLSL stays as it is). Nullopt for a plain URL of an external file.
std::optional<std::string> inline_source(std::string_view url);

// The url entry the sourceCode (the XML encoding's CDATA) of a Script, ShaderPart or
// ShaderProgram stands for, as the classic encodings have it: "ecmascript:...", "data:..."
// without the white space around it. compare_scenes takes a node with sourceCode and one with
// that entry first in its url as the same.
std::string script_code_url(std::string_view source_code);
// Whether n is one of those three (built in), whose CDATA is code.
bool holds_code(const Node& n);

// The data: URL our writers put in a ShaderPart (X_ITE reads nothing else inline).
std::string shader_data_url(bool vertex, std::string_view source);

}  // namespace sx3d::x3d
