// A small argument reader: subcommands take the options they know, then ask for what is
// left. Anything unknown or missing throws UsageError, which the CLI turns into exit code 2.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace sx3d::cli {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Args {
 public:
  explicit Args(std::vector<std::string> words) : words_(std::move(words)) {}

  // "--json": true when present (and removes it).
  bool flag(const std::string& name);
  // "-o OUT" or "--port=N": the value when present.
  std::optional<std::string> option(const std::string& name);
  // Every occurrence of a repeatable option ("--bind a=b --bind c=d").
  std::vector<std::string> options(const std::string& name);
  // An option that must be one of the given values.
  std::optional<std::string> choice(const std::string& name,
                                    const std::vector<std::string>& allowed);
  std::optional<int> integer(const std::string& name, int min, int max);
  // The positional arguments; call after every option was taken. Throws on a leftover
  // "-x" word that no option claimed ("-" alone is a positional: stdin/stdout).
  std::vector<std::string> positionals(size_t min, size_t max);

 private:
  std::vector<std::string> words_;
};

}  // namespace sx3d::cli
