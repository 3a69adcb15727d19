# Native tests: every folder tests/<part>/ with .cpp files becomes one GoogleTest program
# test_<part>, linked against the whole core. Tests find the real data through
# SHADERX3D_SHARED_DIR (../shared beside the checkout) and the tree through SHADERX3D_SOURCE_DIR.
find_package(GTest REQUIRED)
include(GoogleTest)

set(SHADERX3D_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "shared/ data and schemas")
get_filename_component(SHADERX3D_SHARED_DIR "${SHADERX3D_SHARED_DIR}" ABSOLUTE)

file(GLOB part_dirs LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/*")
foreach(dir ${part_dirs})
  get_filename_component(part "${dir}" NAME)
  if(NOT IS_DIRECTORY "${dir}" OR part MATCHES "^(browser|fuzz|bench)$")
    continue()
  endif()
  file(GLOB sources CONFIGURE_DEPENDS "${dir}/*.cpp")
  if(NOT sources)
    continue()
  endif()
  add_executable(test_${part} ${sources})
  target_compile_options(test_${part} PRIVATE ${SHADERX3D_WARNINGS})
  target_include_directories(test_${part} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_compile_definitions(test_${part} PRIVATE
    SHADERX3D_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SHADERX3D_SHARED_DIR="${SHADERX3D_SHARED_DIR}"
    SHADERX3D_CLI="$<TARGET_FILE:shaderx3d>")
  target_link_libraries(test_${part} PRIVATE sx3d_muse sx3d_render sx3d_x3d sx3d_slc sx3d_chem
                        sx3d_base GTest::gtest_main)
  add_dependencies(test_${part} shaderx3d)
  gtest_discover_tests(test_${part} TEST_PREFIX "${part}." DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 600)
endforeach()

# The tree follows .clang-format: every tracked C++ file, checked without rewriting it.
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  add_test(NAME format.clang_format
           COMMAND sh -c "git ls-files -z -- 'src/*.cpp' 'src/*.h' 'tests/*.cpp' 'tests/*.h' | xargs -0 '${CLANG_FORMAT}' --dry-run -Werror"
           WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
endif()
