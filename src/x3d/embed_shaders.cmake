# Writes a header with the atom shader's sources as string literals, so that the wasm
# build (no file system) and the CLI carry the same shader. Run by src/x3d/CMakeLists.txt.
# The Cg pair is what molecule_scene converts through the SLC; the instanced vertex stage
# and the instanced bond shader (two base colours, one per half) are ours (src/x3d/).
file(READ "${IN_DIR}/atom_vert.cg" vert_cg)
file(READ "${IN_DIR}/atom_frag.cg" frag_cg)
file(READ "${INSTANCED}" vert_instanced)
file(READ "${BOND_DIR}/bond_instanced.vert" bond_vert)
file(READ "${BOND_DIR}/bond_instanced.frag" bond_frag)
file(WRITE "${OUT}" "// Generated from shaders/atom/ by src/x3d/embed_shaders.cmake. Do not edit.
#pragma once
namespace sx3d::x3d::embedded {
inline constexpr const char* kAtomVertexCg = R\"sx3d(${vert_cg})sx3d\";
inline constexpr const char* kAtomFragmentCg = R\"sx3d(${frag_cg})sx3d\";
inline constexpr const char* kAtomVertexInstanced = R\"sx3d(${vert_instanced})sx3d\";
inline constexpr const char* kBondVertexInstanced = R\"sx3d(${bond_vert})sx3d\";
inline constexpr const char* kBondFragmentInstanced = R\"sx3d(${bond_frag})sx3d\";
}
")
