// Purpose: `surecover validate RESULT_DIR [--trials N] [--points M] [--seed S] [--jobs N]`.
#pragma once

#include <CLI/CLI.hpp>

namespace surecover::cli {

void add_validate_command(CLI::App& app, int& exit_code);

}  // namespace surecover::cli
