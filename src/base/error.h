// Errors that carry where in the input they happened. Every parser in the project throws
// sx3d::ParseError so that the CLI, the page and the tests can show "file:line:column: what".
#pragma once

#include <stdexcept>
#include <string>

namespace sx3d {

struct SourceLocation {
  std::string file;  // as the user named it; "-" for stdin, "" when unknown
  int line = 0;      // 1-based; 0 when unknown
  int column = 0;    // 1-based; 0 when unknown
};

// "file:line:column: " with the parts that are known.
std::string format_location(const SourceLocation& where);

class ParseError : public std::runtime_error {
 public:
  ParseError(SourceLocation where, const std::string& message)
      : std::runtime_error(format_location(where) + message),
        where_(std::move(where)),
        message_(message) {}
  const SourceLocation& where() const { return where_; }
  // The message without the location prefix.
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string message_;
};

// An error that is not about a position in an input (a missing file, a bad option).
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace sx3d
