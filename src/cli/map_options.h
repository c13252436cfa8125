// Purpose: the command-line options that say how a grid map becomes W (--cell-size,
// --simplify, --component), shared by `plan` and `import`.
#pragma once

#include "io/grid_map_settings.h"

#include <CLI/CLI.hpp>

namespace surecover::cli {

// Registers --cell-size, --simplify and --component on `cmd`, stored into `settings`.
void add_map_options(CLI::App* cmd, io::GridMapSettings& settings);

// The reader's options for a robot of `radius` metres. Throws io::InputError naming the
// option for a bad --component, --cell-size or --simplify.
io::MapReadOptions checked_map_options(const io::GridMapSettings& settings, double radius);

}  // namespace surecover::cli
