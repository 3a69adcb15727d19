// glslang as a library: does glslang accept this GLSL (ES 3.00, 1.20 ...) or HLSL text?
// Native only (Debian's glslang-dev); the wasm tree leaves this folder out.
#pragma once

#include <string>
#include <string_view>

#include "slc/slc.h"

namespace sx3d::slc {

struct ValidationResult {
  bool ok = false;
  std::string log;  // glslang's info log (errors and warnings)
};

// language: kGlslEs300, kGlsl120 (any #version in the text is honoured) or kHlsl.
// entry: the HLSL entry function.
ValidationResult validate(std::string_view code, Language language, Stage stage,
                          const std::string& entry = "main");

// Links a GLSL vertex + fragment pair (varyings must match).
ValidationResult validate_program(std::string_view vertex, std::string_view fragment,
                                  Language language);

}  // namespace sx3d::slc
