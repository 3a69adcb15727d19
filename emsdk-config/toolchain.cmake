# CMake toolchain for the WebAssembly tree: cmake -B build/wasm -DCMAKE_TOOLCHAIN_FILE=emsdk-config/toolchain.cmake
# Every Emscripten setting of the project lives in emsdk-config/; nothing else repeats them.
set(SHADERX3D_EMSDK_CONFIG_DIR "${CMAKE_CURRENT_LIST_DIR}")
set(SHADERX3D_EM_CACHE "${CMAKE_BINARY_DIR}/emcache" CACHE PATH "Emscripten cache (in the build tree)")
set(ENV{SHADERX3D_EM_CACHE} "${SHADERX3D_EM_CACHE}")
set(CMAKE_C_COMPILER "${CMAKE_CURRENT_LIST_DIR}/emcc" CACHE FILEPATH "emcc wrapper")
set(CMAKE_CXX_COMPILER "${CMAKE_CURRENT_LIST_DIR}/em++" CACHE FILEPATH "em++ wrapper")
set(CMAKE_AR "${CMAKE_CURRENT_LIST_DIR}/emar" CACHE FILEPATH "emar wrapper")
set(CMAKE_RANLIB "${CMAKE_CURRENT_LIST_DIR}/emranlib" CACHE FILEPATH "emranlib wrapper")
include(/usr/share/emscripten/cmake/Modules/Platform/Emscripten.cmake)
set(CMAKE_CROSSCOMPILING_EMULATOR "${CMAKE_CURRENT_LIST_DIR}/node" CACHE FILEPATH "node without fetch")
