# bench_slc_wasm: SLC conversion time in WebAssembly, run by node (wasm tree only; added from
# src/slc/CMakeLists.txt), linked as bench_chem_wasm is (see tests/bench/chem_wasm).
add_executable(bench_slc_wasm "${CMAKE_CURRENT_SOURCE_DIR}/slc_wasm.cpp")
set_target_properties(bench_slc_wasm PROPERTIES SUFFIX ".js")
target_compile_options(bench_slc_wasm PRIVATE ${SHADERX3D_WARNINGS})
target_include_directories(bench_slc_wasm PRIVATE "${PROJECT_SOURCE_DIR}/tests/bench")
target_link_libraries(bench_slc_wasm PRIVATE sx3d_slc sx3d_base)
set(slc_wasm_link_flags ${SHADERX3D_WASM_LINK_FLAGS})
list(FILTER slc_wasm_link_flags EXCLUDE REGEX
  "^-s(ENVIRONMENT|FILESYSTEM|MODULARIZE|EXPORT_ES6|EXPORT_NAME)=")
target_link_options(bench_slc_wasm PRIVATE ${slc_wasm_link_flags}
  -sENVIRONMENT=node -sFILESYSTEM=1 -sNODERAWFS=1 -sMODULARIZE=0 -sEXPORT_ES6=0)
