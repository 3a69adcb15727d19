// shaderx3d: the native command line over the same core that the page runs as WebAssembly.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <iostream>
#include <new>

#include "base/error.h"
#include "cli/command.h"

#ifndef SHADERX3D_VERSION
#define SHADERX3D_VERSION "unknown"
#endif

namespace sx3d::cli {
namespace {

std::vector<Command>& registry() {
  static std::vector<Command> all;
  return all;
}

void print_help(std::ostream& out) {
  out << "shaderx3d " SHADERX3D_VERSION
         " - molecules to shaded X3D, and shaders between languages\n\n"
         "usage: shaderx3d COMMAND [OPTIONS] [ARGS]\n"
         "       shaderx3d COMMAND --help\n\n"
         "commands:\n";
  for (const auto& c : commands()) {
    out << "  " << c.name << std::string(c.name.size() < 10 ? 10 - c.name.size() : 1, ' ')
        << c.summary << "\n";
  }
  out << "\nA file argument of - means standard input or output.\n"
         "Exit codes: 0 ok, 1 failed, 2 bad usage.\n";
}

}  // namespace

const std::vector<Command>& commands() {
  auto& all = registry();
  std::sort(all.begin(), all.end(),
            [](const Command& a, const Command& b) { return a.name < b.name; });
  return all;
}

CommandRegistration::CommandRegistration(Command command) {
  registry().push_back(std::move(command));
}

}  // namespace sx3d::cli

int main(int argc, char** argv) {
  using namespace sx3d::cli;
  std::vector<std::string> words(argv + 1, argv + argc);
  if (words.empty()) {
    print_help(std::cerr);
    return kBadUsage;
  }
  const std::string name = words.front();
  if (name == "--help" || name == "-h" || name == "help") {
    print_help(std::cout);
    return kOk;
  }
  if (name == "--version") {
    std::cout << "shaderx3d " SHADERX3D_VERSION "\n";
    return kOk;
  }
  const auto& all = commands();
  auto it = std::find_if(all.begin(), all.end(), [&](const Command& c) { return c.name == name; });
  if (it == all.end()) {
    std::cerr << "shaderx3d: unknown command '" << name << "' (see shaderx3d --help)\n";
    return kBadUsage;
  }
  words.erase(words.begin());
  if (std::find(words.begin(), words.end(), "--help") != words.end()) {
    std::cout << it->usage;
    return kOk;
  }
  try {
    Args args(std::move(words));
    return it->run(args);
  } catch (const UsageError& e) {
    std::cerr << "shaderx3d " << name << ": " << e.what() << "\nusage:\n" << it->usage;
    return kBadUsage;
  } catch (const std::bad_alloc&) {
    // What a command did not word itself: never "std::bad_alloc" alone.
    std::cerr << "shaderx3d " << name
              << ": not enough memory for this input (a smaller file, or a larger machine)\n";
    return kFailed;
  } catch (const std::exception& e) {
    std::cerr << "shaderx3d " << name << ": " << e.what() << "\n";
    return kFailed;
  }
}
