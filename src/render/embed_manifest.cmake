# Writes a header with a shader manifest's uniforms (shaders/NAME/manifest.json: name, type,
# default, min, max, step, widget) as a constexpr table, so that the core, the CLI and the
# page (through the wasm bindings) take ranges and defaults from the manifest alone.
# Run by src/render/CMakeLists.txt: cmake -DMANIFEST=... -DOUT=... -DNAME=... -P this file.
file(READ "${MANIFEST}" json)
string(JSON count LENGTH "${json}" uniforms)
math(EXPR last "${count} - 1")
set(rows "")
foreach(i RANGE ${last})
  string(JSON name GET "${json}" uniforms ${i} name)
  string(JSON type GET "${json}" uniforms ${i} type)
  string(JSON lo GET "${json}" uniforms ${i} min)
  string(JSON hi GET "${json}" uniforms ${i} max)
  string(JSON step ERROR_VARIABLE no_step GET "${json}" uniforms ${i} step)
  if(no_step)
    set(step 0)
  endif()
  string(JSON widget ERROR_VARIABLE no_widget GET "${json}" uniforms ${i} widget)
  if(no_widget)
    set(widget "slider")
  endif()
  string(JSON kind TYPE "${json}" uniforms ${i} default)
  if(kind STREQUAL "ARRAY")
    string(JSON n LENGTH "${json}" uniforms ${i} default)
    set(values "")
    math(EXPR n_last "${n} - 1")
    foreach(k RANGE ${n_last})
      string(JSON v GET "${json}" uniforms ${i} default ${k})
      list(APPEND values "${v}")
    endforeach()
  else()
    set(n 1)
    string(JSON v GET "${json}" uniforms ${i} default)
    set(values "${v}")
  endif()
  list(JOIN values ", " values)
  string(APPEND rows "    {\"${name}\", \"${type}\", ${n}, {${values}}, ${lo}, ${hi}, ${step}, \"${widget}\"},\n")
endforeach()
file(WRITE "${OUT}.tmp" "// Generated from ${MANIFEST} by src/render/embed_manifest.cmake. Do not edit.
#pragma once
#include \"render/shader_manifest.h\"
namespace sx3d::render::manifest {
inline constexpr ManifestUniform k${NAME}Uniforms[] = {
${rows}};
}
")
# Rewritten only when it changes, so that a touched manifest rebuilds only what it must.
file(COPY_FILE "${OUT}.tmp" "${OUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUT}.tmp")
