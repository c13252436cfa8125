// Purpose: the version flag and subcommand.
#include "cli/version_command.h"

#include "batch/version.h"

#include <iostream>

namespace surecover::cli {

std::string version_line() {
  const std::string package = batch::package_version();
  const std::string build = batch::tool_version();
  return "surecover " + package + (build == package ? "" : " (" + build + ")");
}

void add_version_command(CLI::App& app) {
  app.set_version_flag("--version", version_line(), "Print the version and exit");
  CLI::App* cmd = app.add_subcommand("version", "Print the version");
  cmd->callback([] { std::cout << version_line() << "\n"; });
}

}  // namespace surecover::cli
