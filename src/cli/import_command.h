// Purpose: `surecover import INPUT -o OUT.wkt|.yaml`: convert any supported map into a
// polygon map file and say what the conversion did.
#pragma once

#include <CLI/CLI.hpp>

namespace surecover::cli {

// Registers the subcommand; its callback converts the map and sets `exit_code`.
void add_import_command(CLI::App& app, int& exit_code);

}  // namespace surecover::cli
