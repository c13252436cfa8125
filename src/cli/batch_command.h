// Purpose: `surecover batch CONFIG ...` and `surecover merge SHARD_DIR... --out DIR`.
#pragma once

#include <CLI/CLI.hpp>

namespace surecover::cli {

void add_batch_command(CLI::App& app, int& exit_code);
void add_merge_command(CLI::App& app, int& exit_code);

}  // namespace surecover::cli
