// Purpose: `surecover animate RUN_DIR`: a saved plan played back as an MP4 or GIF clip.
#pragma once

#include <CLI/CLI.hpp>

namespace surecover::cli {

// Registers the subcommand; its callback writes the clip and sets `exit_code`.
void add_animate_command(CLI::App& app, int& exit_code);

}  // namespace surecover::cli
