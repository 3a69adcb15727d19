shaderx3d_part(sx3d_chem sx3d_base tinyxml2)

# The WebAssembly read + perceive benchmark (node), only in the wasm tree: tests/bench is
# added for the native tree only.
if(EMSCRIPTEN)
  add_subdirectory("${PROJECT_SOURCE_DIR}/tests/bench/chem_wasm"
                   "${CMAKE_BINARY_DIR}/tests/bench/chem_wasm")
endif()
