# Compile and link settings for WebAssembly targets; included by the top CMakeLists.txt
# when the wasm tree is configured. The browser page and node tests use the same module.

# Exceptions carry parser errors (file, line, column) out to JS. WebAssembly's own exception
# handling (in Chromium since 95, Firefox 100, Safari 15.2, node 17), not Emscripten's
# JS-based emulation: that one sends every call that may throw, from a function with
# destructors, through a JS trampoline (invoke_*). Debian's emscripten 3.1.6 names the
# wasm-EH system libraries libc++-except.a (the JS-based ones have no suffix).
set(SHADERX3D_WASM_COMPILE_FLAGS -fwasm-exceptions)

# 4 GiB is the wasm32 ceiling; multi-million-atom scenes need well over 2 GiB at peak.
set(SHADERX3D_WASM_LINK_FLAGS
  -fwasm-exceptions
  -sUSE_WEBGL2=1
  -sMAX_WEBGL_VERSION=2
  -sMIN_WEBGL_VERSION=2
  -sALLOW_MEMORY_GROWTH=1
  -sINITIAL_MEMORY=64MB
  -sMAXIMUM_MEMORY=4GB
  -sMODULARIZE=1
  -sEXPORT_ES6=1
  -sEXPORT_NAME=createShaderX3D
  -sENVIRONMENT=web,worker,node
  -sFILESYSTEM=0
  -sTOTAL_STACK=1MB
  --bind)

# Emscripten's own headers come from its sysroot; GLM is header-only and must be given
# as a folder that holds only glm (never -I/usr/include, which would shadow the sysroot).
function(shaderx3d_wasm_glm_include out_var)
  set(glm_dir "${CMAKE_BINARY_DIR}/deps/glm-only")
  if(NOT EXISTS "${glm_dir}/glm")
    file(MAKE_DIRECTORY "${glm_dir}")
    file(CREATE_LINK /usr/include/glm "${glm_dir}/glm" SYMBOLIC)
  endif()
  set(${out_var} "${glm_dir}" PARENT_SCOPE)
endfunction()

# A node command-line program (the wasm benchmarks): the settings above with what such a
# program needs changed: ENVIRONMENT=node, FILESYSTEM with NODERAWFS (it opens the paths it is
# given), and no MODULARIZE/ES6 export, so that main() runs. Remaining arguments: libraries.
function(shaderx3d_node_program target source)
  add_executable(${target} "${source}")
  set_target_properties(${target} PROPERTIES SUFFIX ".js")
  target_compile_options(${target} PRIVATE ${SHADERX3D_WARNINGS})
  target_link_libraries(${target} PRIVATE ${ARGN})
  set(flags ${SHADERX3D_WASM_LINK_FLAGS})
  list(FILTER flags EXCLUDE REGEX "^-s(ENVIRONMENT|FILESYSTEM|MODULARIZE|EXPORT_ES6|EXPORT_NAME)=")
  target_link_options(${target} PRIVATE ${flags}
    -sENVIRONMENT=node -sFILESYSTEM=1 -sNODERAWFS=1 -sMODULARIZE=0 -sEXPORT_ES6=0)
endfunction()
