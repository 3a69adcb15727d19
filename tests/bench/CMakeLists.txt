# benchmarks: one Google Benchmark program per file, bench_<name>
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
foreach(src ${bench_sources})
  get_filename_component(name "${src}" NAME_WE)
  add_executable(bench_${name} "${src}")
  target_compile_options(bench_${name} PRIVATE ${SHADERX3D_WARNINGS})
  target_compile_definitions(bench_${name} PRIVATE
    SHADERX3D_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SHADERX3D_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
  target_link_libraries(bench_${name} PRIVATE sx3d_render sx3d_x3d sx3d_slc sx3d_chem sx3d_base benchmark::benchmark)
endforeach()
