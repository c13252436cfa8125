// Purpose: `surecover plan MAP --theta-max DEG --out DIR`.
#pragma once

#include <CLI/CLI.hpp>

namespace surecover::cli {

// Registers the subcommand; its callback runs the planner and sets `exit_code`.
void add_plan_command(CLI::App& app, int& exit_code);

}  // namespace surecover::cli
