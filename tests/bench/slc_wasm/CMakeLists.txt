# bench_slc_wasm: SLC conversion time in WebAssembly, run by node (wasm tree only; added from
# the top CMakeLists.txt), linked by shaderx3d_node_program (emsdk-config/wasm.cmake).
shaderx3d_node_program(bench_slc_wasm "${CMAKE_CURRENT_SOURCE_DIR}/slc_wasm.cpp"
                       sx3d_slc sx3d_base)
target_include_directories(bench_slc_wasm PRIVATE "${PROJECT_SOURCE_DIR}/tests/bench")
