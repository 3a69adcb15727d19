cmake_minimum_required(VERSION 3.25)
project(ShaderX3D VERSION 0.1.0 LANGUAGES C CXX)

# One core, three trees: build/native (g++: CLI, tests, benchmarks), build/fuzz (clang with
# ASan and UBSan: the fuzzers, and the native tests again) and build/wasm (Emscripten, via
# emsdk-config/toolchain.cmake).
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SHADERX3D_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(SHADERX3D_TESTS "Build the native tests" ON)
option(SHADERX3D_BENCHMARKS "Build the Google Benchmark programs" ON)

# Warnings are errors for project code only; third-party sources get their own flags.
set(SHADERX3D_WARNINGS -Wall -Wextra -Werror)

if(EMSCRIPTEN)
  include(emsdk-config/wasm.cmake)
  shaderx3d_wasm_glm_include(SHADERX3D_GLM_INCLUDE)
else()
  set(SHADERX3D_GLM_INCLUDE "")
endif()

if(SHADERX3D_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SHADERX3D_FUZZ needs clang: -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(SHADERX3D_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined)
  add_compile_options(${SHADERX3D_FUZZ_FLAGS} -g)
  add_link_options(-fsanitize=address,undefined)
  # The same tree runs the native tests under ASan and UBSan (.ci/test); no benchmarks.
  set(SHADERX3D_BENCHMARKS OFF)
endif()

# Adds a project library target with the project's warnings and include root (src/).
function(shaderx3d_library name)
  add_library(${name} STATIC ${ARGN})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(${name} PRIVATE ${SHADERX3D_WARNINGS})
  if(EMSCRIPTEN)
    target_compile_options(${name} PUBLIC ${SHADERX3D_WASM_COMPILE_FLAGS})
    if(SHADERX3D_GLM_INCLUDE)
      target_include_directories(${name} SYSTEM PUBLIC ${SHADERX3D_GLM_INCLUDE})
    endif()
  endif()
endfunction()

# A part of the core (src/chem, src/slc, ...): every .cpp in the folder, except that files
# ending in _gl.cpp or _wasm.cpp need WebGL/Emscripten and join only the wasm tree.
function(shaderx3d_part name)
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
  if(NOT EMSCRIPTEN)
    list(FILTER sources EXCLUDE REGEX "_(gl|wasm)\\.cpp$")
  endif()
  if(sources)
    shaderx3d_library(${name} ${sources})
    target_link_libraries(${name} PUBLIC ${ARGN})
  else()
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(${name} INTERFACE ${ARGN})
  endif()
endfunction()

add_subdirectory(src)

if(NOT EMSCRIPTEN)
  if(SHADERX3D_TESTS)
    enable_testing()
    add_subdirectory(tests)
  endif()
  if(SHADERX3D_FUZZ)
    add_subdirectory(tests/fuzz)
  endif()
  if(SHADERX3D_BENCHMARKS)
    add_subdirectory(tests/bench)
  endif()
else()
  # The WebAssembly benchmarks (run by node): the wasm tree's only programs besides the page.
  add_subdirectory(tests/bench/chem_wasm)
  add_subdirectory(tests/bench/slc_wasm)
endif()
