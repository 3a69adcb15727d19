// The CLI's subcommands. Each lives in its own file and registers itself with a static
// CommandRegistration, so adding a command never edits a shared table.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "cli/args.h"

namespace sx3d::cli {

// Exit codes shared by every subcommand.
enum ExitCode : int { kOk = 0, kFailed = 1, kBadUsage = 2 };

struct Command {
  std::string name;     // "pdb2cml"
  std::string summary;  // one line for `shaderx3d --help`
  std::string usage;    // the full text for `shaderx3d NAME --help`
  std::function<int(Args&)> run;
};

const std::vector<Command>& commands();

struct CommandRegistration {
  explicit CommandRegistration(Command command);
};

}  // namespace sx3d::cli
