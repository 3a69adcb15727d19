shaderx3d_part(sx3d_base)
if(NOT EMSCRIPTEN)
  find_package(Threads REQUIRED)  # run_together.h
  target_link_libraries(sx3d_base PUBLIC ZLIB::ZLIB Threads::Threads)
endif()
