shaderx3d_part(sx3d_render sx3d_x3d sx3d_slc sx3d_chem sx3d_base)

# The shader library from its manifests (render/shader_library_table.h): every shader's
# fragment sources and uniforms, re-embedded when a manifest or a shader file changes.
file(GLOB library_files CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/shaders/*/*")
set(library_header "${CMAKE_CURRENT_BINARY_DIR}/generated/render/shader_library_table.h")
add_custom_command(
  OUTPUT "${library_header}"
  COMMAND "${CMAKE_COMMAND}" -DSHADERS=${PROJECT_SOURCE_DIR}/shaders -DOUT=${library_header}
          -P "${CMAKE_CURRENT_SOURCE_DIR}/embed_library.cmake"
  DEPENDS ${library_files} "${CMAKE_CURRENT_SOURCE_DIR}/embed_library.cmake"
  COMMENT "Embedding the shader library (shaders/*/manifest.json)")
add_custom_target(sx3d_render_library DEPENDS "${library_header}")
add_dependencies(sx3d_render sx3d_render_library)
target_include_directories(sx3d_render PUBLIC "${CMAKE_CURRENT_BINARY_DIR}/generated")
