// Purpose: `surecover render RESULT_DIR`: re-renders the figures of saved results.
#pragma once

#include <CLI/CLI.hpp>

namespace surecover::cli {

// Registers the subcommand; its callback renders and sets `exit_code`.
void add_render_command(CLI::App& app, int& exit_code);

}  // namespace surecover::cli
