shaderx3d_part(sx3d_muse sx3d_base)
find_package(Threads REQUIRED)
# The page's files go compressed: gzip (zlib) and brotli, as Debian ships them.
pkg_check_modules(BROTLIENC REQUIRED IMPORTED_TARGET libbrotlienc)
target_link_libraries(sx3d_muse PUBLIC Threads::Threads ZLIB::ZLIB PkgConfig::BROTLIENC)
