shaderx3d_part(sx3d_render sx3d_x3d sx3d_slc sx3d_chem sx3d_base)

# The atom shader's uniforms from its manifest (render/atom_manifest.h, ManifestUniform rows).
set(manifest "${PROJECT_SOURCE_DIR}/shaders/atom/manifest.json")
set(manifest_header "${CMAKE_CURRENT_BINARY_DIR}/generated/render/atom_manifest.h")
add_custom_command(
  OUTPUT "${manifest_header}"
  COMMAND "${CMAKE_COMMAND}" -DMANIFEST=${manifest} -DOUT=${manifest_header} -DNAME=Atom
          -P "${CMAKE_CURRENT_SOURCE_DIR}/embed_manifest.cmake"
  DEPENDS "${manifest}" "${CMAKE_CURRENT_SOURCE_DIR}/embed_manifest.cmake"
  COMMENT "Embedding shaders/atom/manifest.json into atom_manifest.h")
add_custom_target(sx3d_render_manifest DEPENDS "${manifest_header}")
add_dependencies(sx3d_render sx3d_render_manifest)
target_include_directories(sx3d_render PUBLIC "${CMAKE_CURRENT_BINARY_DIR}/generated")
