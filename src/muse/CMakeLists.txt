shaderx3d_part(sx3d_muse sx3d_base)
find_package(Threads REQUIRED)
target_link_libraries(sx3d_muse PUBLIC Threads::Threads)
