// The third shape of a fragment stage, after the Cg/HLSL and GLSL ones (lower.h): a surface
// function that a host program calls on a point it found itself (the molecule renderer's
// ray-cast hit) instead of on an interpolated fragment:
//
//   vec4 NAME(vec4 NAME_slot0, ..., vec4 NAME_slotN-1)
//
// returns the colour the stage's main would have written. It runs on a module already in the
// GLSL shape (after entry_to_globals, bind_uniforms and legacy_to_es):
//   - each `in` global becomes a private global set from its slot at the start: the input named
//     slots[k].glsl_name, or (Cg/HLSL, where inputs are v_SEMANTIC) carrying slots[k].semantic,
//     converted from the slot's vec4 to its own type; an input no slot gives is an error at
//     its line, listing what the host gives;
//   - the one `out` global becomes a private global that every return hands back; discard
//     stays a discard;
//   - uniforms in host_uniforms are not declared (the host declares them, with the types the
//     X3D binding gives: a shader that declares one with another type is an error); the other
//     uniforms keep their names, for the host sets them by name;
//   - globals and functions whose names are in host_names (the host's own) take "NAME_".
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "slc/ir/ir.h"

namespace sx3d::slc::ir {

struct SurfaceSlot {
  std::string glsl_name;  // as a GLSL fragment stage names it: "vNormal"
  std::string semantic;   // as a Cg/HLSL one gives it: "TEXCOORD1"
  std::string meaning;    // for errors: "eye-space normal"
};

struct SurfaceHost {
  std::vector<SurfaceSlot> slots;
  std::map<std::string, Type> uniforms;  // declared by the host: x3d_ProjectionMatrix ...
  std::set<std::string> names;           // the host's own globals and functions
};

// input_lines: where each `in` global came from in the source (Cg/HLSL: the entry parameter
// that became v_SEMANTIC), for errors; inputs not in it use their own declaration's place.
// Throws ParseError.
void to_surface_function(Module& module, const std::string& name, const SurfaceHost& host,
                         const std::map<std::string, Loc>& input_lines);

}  // namespace sx3d::slc::ir
