# The converter core (front/ ir/ back/ and the API in this folder) builds for both trees.
# The glslang validator (validate/) is native only: Debian's glslang cannot go into wasm.
file(GLOB slc_sources CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp"
  "${CMAKE_CURRENT_SOURCE_DIR}/front/*.cpp"
  "${CMAKE_CURRENT_SOURCE_DIR}/ir/*.cpp"
  "${CMAKE_CURRENT_SOURCE_DIR}/back/*.cpp")
if(NOT EMSCRIPTEN)
  list(FILTER slc_sources EXCLUDE REGEX "_(gl|wasm)\\.cpp$")
endif()
shaderx3d_library(sx3d_slc ${slc_sources})
target_link_libraries(sx3d_slc PUBLIC sx3d_base tinyxml2)

if(NOT EMSCRIPTEN)
  find_package(Threads REQUIRED)
  find_package(glslang CONFIG REQUIRED)
  file(GLOB slc_validate_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/validate/*.cpp")
  shaderx3d_library(sx3d_slc_validate ${slc_validate_sources})
  target_link_libraries(sx3d_slc_validate PUBLIC sx3d_slc glslang::glslang
                        glslang::glslang-default-resource-limits)
  # Debian's glslang is built without RTTI, so UBSan's vptr check (fuzz tree) cannot link
  # against its classes.
  if(SHADERX3D_FUZZ)
    target_compile_options(sx3d_slc_validate PRIVATE -fno-sanitize=vptr)
  endif()
  # Only what validates links it (the CLI's slc --validate, test_slc): glslang does not
  # ride into every consumer of the converter.
endif()

