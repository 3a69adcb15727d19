// One lexer and preprocessor for Cg, HLSL and GLSL: C tokens, comments kept as trivia on
// the following token, #define (object and function-like, # and ##), #undef, #if/#ifdef/
// #ifndef/#elif/#else/#endif with full expressions, #line, #pragma, #version, #extension,
// #error, and #include through a caller's resolver only.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "slc/ir/ir.h"

namespace sx3d::slc::front {

enum class TokKind : uint8_t { kIdent, kInt, kFloat, kPunct, kString, kEnd };

struct Token {
  TokKind kind = TokKind::kEnd;
  std::string text;
  ir::Loc loc;
  std::string comment;  // comments between the previous token and this one
};

struct PreprocessOptions {
  std::vector<std::string> defines;  // "NAME" or "NAME=VALUE"
  std::function<std::optional<std::string>(std::string_view)> include_resolver;
  bool glsl = false;  // defines GL_ES etc. only for GLSL; #version is recorded
};

struct Preprocessed {
  std::vector<Token> tokens;                           // ends with kEnd
  int version = 0;                                     // #version N, 0 when absent
  bool es = false;                                     // "#version 300 es" / "100"
  std::vector<std::string> extensions;                 // "#extension X : behaviour" lines
  std::vector<std::pair<ir::Loc, std::string>> notes;  // dropped #pragma and the like
};

// Throws sx3d::ParseError (line:column) for malformed directives, unterminated comments,
// #error, #include without a resolver, unbalanced #if.
Preprocessed preprocess(std::string_view source, const PreprocessOptions& options);

}  // namespace sx3d::slc::front
