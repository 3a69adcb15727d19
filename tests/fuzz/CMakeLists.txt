# libFuzzer targets: every tests/fuzz/fuzz_<name>.cpp becomes build/fuzz/fuzz_<name>, with
# its seed corpus in tests/fuzz/corpus/<name>/. Configure with clang and -DSHADERX3D_FUZZ=ON.
file(GLOB fuzz_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp")
foreach(src ${fuzz_sources})
  get_filename_component(name "${src}" NAME_WE)
  add_executable(${name} "${src}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
  target_compile_options(${name} PRIVATE ${SHADERX3D_WARNINGS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE sx3d_muse sx3d_x3d sx3d_slc sx3d_chem sx3d_base)
  if(name MATCHES "^fuzz_(cartoon|surface)$")
    target_link_libraries(${name} PRIVATE sx3d_render)  # the cartoon and surface builders
  endif()
endforeach()
