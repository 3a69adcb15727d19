# Writes a header with the atom shader's sources as string literals, so that the wasm
# build (no file system) and the CLI carry the same shader. Run by src/x3d/CMakeLists.txt.
file(READ "${IN_DIR}/atom.vert" vert)
file(READ "${IN_DIR}/atom.frag" frag)
file(WRITE "${OUT}" "// Generated from shaders/atom/ by src/x3d/embed_shaders.cmake. Do not edit.\n#pragma once\nnamespace sx3d::x3d::embedded {\ninline constexpr const char* kAtomVertex = R\"sx3d(${vert})sx3d\";\ninline constexpr const char* kAtomFragment = R\"sx3d(${frag})sx3d\";\n}\n")
