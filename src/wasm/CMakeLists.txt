# The WebAssembly module of the page: the core plus JS bindings, written with the page's
# files into build/wasm/site/, which `shaderx3d serve` serves.
set(SHADERX3D_SITE_DIR "${CMAKE_BINARY_DIR}/site")
file(GLOB wasm_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(shaderx3d_wasm ${wasm_sources})
set_target_properties(shaderx3d_wasm PROPERTIES
  OUTPUT_NAME shaderx3d
  SUFFIX ".js"
  RUNTIME_OUTPUT_DIRECTORY "${SHADERX3D_SITE_DIR}")
target_compile_options(shaderx3d_wasm PRIVATE ${SHADERX3D_WARNINGS})
target_link_libraries(shaderx3d_wasm PRIVATE sx3d_render sx3d_x3d sx3d_slc sx3d_chem sx3d_base)
target_link_options(shaderx3d_wasm PRIVATE ${SHADERX3D_WASM_LINK_FLAGS})

# The page's own files (web/) are copied beside the module on every build.
add_custom_target(shaderx3d_site ALL
  COMMAND ${CMAKE_COMMAND} -E copy_directory "${PROJECT_SOURCE_DIR}/web" "${SHADERX3D_SITE_DIR}"
  COMMENT "Copying web/ into ${SHADERX3D_SITE_DIR}")
add_dependencies(shaderx3d_wasm shaderx3d_site)
target_compile_definitions(shaderx3d_wasm PRIVATE SHADERX3D_VERSION_STRING="${PROJECT_VERSION}")
