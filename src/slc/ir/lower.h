// IR-to-IR passes between the two shapes of an entry point, and the X3D binding.
//   Cg/HLSL shape: an entry function whose parameters and result carry semantics.
//   GLSL shape:    void main() with in/out/uniform globals and the gl_ built-ins.
// The back ends print one shape each; these passes turn one into the other.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "slc/ir/check.h"
#include "slc/ir/ir.h"

namespace sx3d::slc::ir {

// Picks the entry for Cg/HLSL input ("" = guess from names and semantics) and drops what
// it does not reach (a file may hold both stages). Throws ParseError when none fits.
void select_entry(Module& module, const std::string& requested, bool drop_unreached = true);

// Cg/HLSL names that start with gl_, GLSL's reserved prefix (OGRE's unified shaders name the
// HLSL entry's parameters gl_Position, gl_FragColor), take fresh ones (glPosition), by
// declaration, before the lowering brings in GLSL's own gl_ names.
void rename_gl_prefixed(Module& module);

// Cg/HLSL shape -> GLSL shape, with neutral gl_ names: POSITION in -> gl_Vertex, out ->
// gl_Position, TEXCOORDn -> v_TEXCOORDn (vec4), COLOR out of a fragment -> gl_FragColor.
// int_varyings: integer values travel as flat ivec4 (GLSL ES 3.00) or as vec4 (GLSL 1.20).
void entry_to_globals(Module& module, bool int_varyings, std::vector<Diag>* diags);

// GLSL shape -> Cg/HLSL shape: an entry "main" with semantics; for_cg picks WPOS/FACE.
// `semantics` (varying name -> semantic) is filled with what was chosen; entries already
// there are kept (program linking hands the vertex stage's choice to the fragment stage).
void globals_to_entry(Module& module, bool for_cg, std::map<std::string, std::string>* semantics,
                      std::vector<Diag>* diags);

// Uniforms named in the table become the bound expression (GLSL, over gl_ built-ins and
// x3d_ names). Uniforms written by the shader become private copies first.
void bind_uniforms(Module& module, const std::vector<std::pair<std::string, std::string>>& table,
                   std::vector<Diag>* diags);

// Uniforms the shader writes to (Cg and old HLSL allow it) become private copies, set at
// the start of `entry`.
void copy_written_uniforms(Module& module, const std::string& entry, std::vector<Diag>* diags);

// Legacy gl_ built-ins -> declared X_ITE names (x3d_ModelViewMatrix, x3d_Vertex ...),
// varyings, and one fragment output, for GLSL ES 3.00.
void legacy_to_es(Module& module, std::vector<Diag>* diags);

// GLSL indexes an array of samplers only with a constant (DX9 HLSL and Cg loops do
// tex2D(layers[i], uv); fxc unrolled them): a lookup through a variable index becomes
// (i == 0 ? texture(layers[0], uv) : i == 1 ? ... : texture(layers[N-1], uv)).
void constant_sampler_indexes(Module& module);

// GLSL (ES 3.00 and 1.20) takes only constant expressions as the initialisers of globals and
// of const variables; HLSL statics are often set from uniforms (static float4 tint = color *
// 2;) and an HLSL const only forbids writes (const float k = tint.a * 2;). A const set from
// something else becomes a plain variable (a note says so); a global's initialiser that is no
// constant expression moves to the start of main. `es`: GLSL ES 3.00 (else 1.20), whose back
// end writes some built-ins differently. Run it last, on the module the GLSL back end prints.
void constant_initializers(Module& module, bool es, std::vector<Diag>* diags);

// Names of the in (or out) globals of a GLSL-shaped module.
std::vector<std::string> interface_names(const Module& module, Storage storage);

// Replaces reads of the named fragment inputs by (0, 0, 0, 1): the vertex stage of the
// program does not write them, and GLSL would refuse to link.
void drop_inputs(Module& module, const std::vector<std::string>& names);

}  // namespace sx3d::slc::ir
