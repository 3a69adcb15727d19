shaderx3d_part(sx3d_x3d sx3d_chem sx3d_slc tinyxml2)

# The atom shader's GLSL, embedded at build time (the wasm build has no file system).
set(atom_dir "${PROJECT_SOURCE_DIR}/shaders/atom")
set(atom_header "${CMAKE_CURRENT_BINARY_DIR}/generated/x3d/atom_shader_sources.h")
add_custom_command(
  OUTPUT "${atom_header}"
  COMMAND "${CMAKE_COMMAND}" -DIN_DIR=${atom_dir} -DOUT=${atom_header}
          -DINSTANCED=${CMAKE_CURRENT_SOURCE_DIR}/atom_instanced.vert
          -DBOND_DIR=${CMAKE_CURRENT_SOURCE_DIR}
          -P "${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake"
  DEPENDS "${atom_dir}/atom_vert.cg"
          "${atom_dir}/atom_frag.cg" "${CMAKE_CURRENT_SOURCE_DIR}/atom_instanced.vert"
          "${CMAKE_CURRENT_SOURCE_DIR}/bond_instanced.vert"
          "${CMAKE_CURRENT_SOURCE_DIR}/bond_instanced.frag"
          "${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake"
  COMMENT "Embedding shaders/atom into atom_shader_sources.h")
add_custom_target(sx3d_x3d_shaders DEPENDS "${atom_header}")
add_dependencies(sx3d_x3d sx3d_x3d_shaders)
target_include_directories(sx3d_x3d PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated")
