// Purpose: the figures `surecover batch` and `surecover merge` draw into a finished result
// directory, from the settings of its config (output.figures).
#pragma once

#include "batch/batch_config.h"
#include "render/render_result_dir.h"

#include <filesystem>

namespace surecover::cli {

// The render options the settings name (they were checked when the config was read).
render::RenderOptions render_options(const batch::FigureSettings& settings);

// Draws every figure of `dir` into dir/figures/, `threads` at once.
// Throws io::InputError when a result or a figure cannot be read or written.
render::RenderReport draw_batch_figures(const std::filesystem::path& dir, const batch::FigureSettings& settings,
                                        int threads);

}  // namespace surecover::cli
