// Purpose: `surecover --version` and `surecover version`: the package version and the
// build's `git describe`.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace surecover::cli {

// "surecover 0.1.0 (06e974b)": the package version, then the build's git description when
// it says more (a tree that is not a git checkout gives "surecover 0.1.0").
std::string version_line();

// Registers the --version flag and the `version` subcommand; both print version_line() on
// stdout and exit 0.
void add_version_command(CLI::App& app);

}  // namespace surecover::cli
