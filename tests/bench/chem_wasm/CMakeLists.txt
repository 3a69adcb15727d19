# bench_chem_wasm: read + perceive of a molecule file in WebAssembly, run by node (wasm tree
# only; added from src/chem/CMakeLists.txt). The project's Emscripten settings
# (emsdk-config/wasm.cmake) with only what a node command-line program needs changed:
# ENVIRONMENT=node, FILESYSTEM with NODERAWFS (the runner passes a path), and no
# MODULARIZE/ES6 export so that main() runs.
add_executable(bench_chem_wasm "${CMAKE_CURRENT_SOURCE_DIR}/chem_wasm.cpp")
set_target_properties(bench_chem_wasm PROPERTIES SUFFIX ".js")
target_compile_options(bench_chem_wasm PRIVATE ${SHADERX3D_WARNINGS})
target_link_libraries(bench_chem_wasm PRIVATE sx3d_chem sx3d_base)
set(chem_wasm_link_flags ${SHADERX3D_WASM_LINK_FLAGS})
list(FILTER chem_wasm_link_flags EXCLUDE REGEX
  "^-s(ENVIRONMENT|FILESYSTEM|MODULARIZE|EXPORT_ES6|EXPORT_NAME)=")
target_link_options(bench_chem_wasm PRIVATE ${chem_wasm_link_flags}
  -sENVIRONMENT=node -sFILESYSTEM=1 -sNODERAWFS=1 -sMODULARIZE=0 -sEXPORT_ES6=0)

# bench_chem_web: the same measurement in a browser, with the project's settings unchanged
# (an ES6 module like the page's); chem_web.html and run_chromium.py drive it.
add_executable(bench_chem_web "${CMAKE_CURRENT_SOURCE_DIR}/chem_web.cpp")
set_target_properties(bench_chem_web PROPERTIES SUFFIX ".js")
target_compile_options(bench_chem_web PRIVATE ${SHADERX3D_WARNINGS})
target_link_libraries(bench_chem_web PRIVATE sx3d_chem sx3d_base)
target_link_options(bench_chem_web PRIVATE ${SHADERX3D_WASM_LINK_FLAGS})
