# bench_chem_wasm: read + perceive of a molecule file in WebAssembly, run by node (wasm tree
# only; added from the top CMakeLists.txt), linked by shaderx3d_node_program
# (emsdk-config/wasm.cmake).
shaderx3d_node_program(bench_chem_wasm "${CMAKE_CURRENT_SOURCE_DIR}/chem_wasm.cpp"
                       sx3d_chem sx3d_base)

# bench_chem_web: the same measurement in a browser, with the project's settings unchanged
# (an ES6 module like the page's); chem_web.html and run_chromium.py drive it.
add_executable(bench_chem_web "${CMAKE_CURRENT_SOURCE_DIR}/chem_web.cpp")
set_target_properties(bench_chem_web PROPERTIES SUFFIX ".js")
target_compile_options(bench_chem_web PRIVATE ${SHADERX3D_WARNINGS})
target_link_libraries(bench_chem_web PRIVATE sx3d_chem sx3d_base)
target_link_options(bench_chem_web PRIVATE ${SHADERX3D_WASM_LINK_FLAGS})
