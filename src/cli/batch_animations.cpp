// Purpose: animation settings of a batch -> animation options, and writing the clips.
#include "cli/batch_animations.h"

#include "reports/result_input.h"

#include <chrono>

namespace surecover::cli {

render::AnimationOptions animation_options(const batch::AnimationSettings& settings, int threads) {
  render::AnimationOptions options;
  options.fps = settings.fps;
  options.duration_s = settings.duration_s;
  options.width_px = settings.width_px;
  options.threads = threads;
  return options;
}

BatchAnimations write_batch_animations(const std::filesystem::path& dir, const batch::AnimationSettings& settings,
                                       int threads) {
  const auto t0 = std::chrono::steady_clock::now();
  const reports::ResultInput result = reports::read_result_input(dir);
  BatchAnimations out;
  const render::AnimationOptions options = animation_options(settings, threads);
  for (const reports::SummaryRow& row : result.summary.rows) {
    if (!row.ok()) continue;
    const std::filesystem::path run = result.run_dir(row);
    // One clip at a time: the frames are drawn by Cairo with the one shared font.
    out.clips.push_back(render::animate_run(run, run / ("animation." + settings.format), options));
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace surecover::cli
