shaderx3d_part(sx3d_base)
if(NOT EMSCRIPTEN)
  target_link_libraries(sx3d_base PUBLIC ZLIB::ZLIB)
endif()
