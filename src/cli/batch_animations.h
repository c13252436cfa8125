// Purpose: the clips `surecover batch` and `surecover merge` write into a finished result
// directory when its config asks for them (output.animations): one per successful run.
#pragma once

#include "batch/batch_config.h"
#include "render/animate_run.h"

#include <filesystem>
#include <vector>

namespace surecover::cli {

// The animation options the settings name (they were checked when the config was read).
render::AnimationOptions animation_options(const batch::AnimationSettings& settings, int threads);

struct BatchAnimations {
  std::vector<render::AnimationReport> clips;  // summary.csv order
  double seconds = 0.0;
};

// runs/<env>/theta_<v>/animation.<format> for every successful run of `dir` (its
// summary.csv), each written atomically. Throws io::InputError naming the run or file that
// cannot be read or written.
BatchAnimations write_batch_animations(const std::filesystem::path& dir, const batch::AnimationSettings& settings,
                                       int threads);

}  // namespace surecover::cli
