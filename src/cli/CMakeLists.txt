# The CLI's sources are compiled straight into the executable (not a static library), so
# that every command file's self-registration is linked in.
file(GLOB cli_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(shaderx3d ${cli_sources})
set_target_properties(shaderx3d PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
target_compile_options(shaderx3d PRIVATE ${SHADERX3D_WARNINGS})
target_compile_definitions(shaderx3d PRIVATE
  SHADERX3D_VERSION="${PROJECT_VERSION}"
  SHADERX3D_DEFAULT_WEB_ROOT="${PROJECT_SOURCE_DIR}/build/wasm/site")
target_link_libraries(shaderx3d PRIVATE sx3d_muse sx3d_render sx3d_x3d sx3d_slc sx3d_slc_validate sx3d_chem
                      sx3d_base)
