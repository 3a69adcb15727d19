# Native tests: every folder tests/<part>/ with .cpp files becomes one GoogleTest program
# test_<part>, linked against the whole core. Tests find the real data in tests/data through
# SHADERX3D_DATA_DIR and the tree through SHADERX3D_SOURCE_DIR; nothing outside the checkout.
find_package(GTest REQUIRED)
include(GoogleTest)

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
    SHADERX3D_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    SHADERX3D_CLI="$<TARGET_FILE:shaderx3d>")
  target_link_libraries(test_${part} PRIVATE sx3d_muse sx3d_render sx3d_x3d sx3d_slc sx3d_chem
                        sx3d_base GTest::gtest_main)
  if(part STREQUAL "slc" OR part STREQUAL "render")
    target_link_libraries(test_${part} PRIVATE sx3d_slc_validate)  # glslang acceptance checks
  endif()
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

# node_types_table.cpp is what gen_node_types.py makes of the X3D object model in tests/data.
find_package(Python3 COMPONENTS Interpreter)
if(CLANG_FORMAT AND Python3_FOUND)
  add_test(NAME x3d.node_types_generated
           COMMAND sh -c "'${Python3_EXECUTABLE}' src/x3d/gen_node_types.py tests/data/schemas/X3dUnifiedObjectModel-4.0.xml | '${CLANG_FORMAT}' --assume-filename=src/x3d/node_types_table.cpp | diff -u src/x3d/node_types_table.cpp -"
           WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
endif()

# tests/data holds unchanged copies: every file has its SHA-256 in sha256.txt, and no file lacks one.
add_test(NAME data.unchanged
         COMMAND sh -c "sha256sum --quiet -c sha256.txt && listed=$(wc -l < sha256.txt) && present=$(find . -type f ! -name SOURCES.md ! -name sha256.txt | wc -l) && [ \"$listed\" = \"$present\" ] || { echo \"tests/data: $present files, $listed in sha256.txt\"; exit 1; }"
         WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/data")
