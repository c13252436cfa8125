// Purpose: the step viewer of each run of a result directory,
// runs/<env>/theta_<v>/viewer.html: one self-contained page (data, script and style
// inlined; no network) with a slider and play/pause over the plan's steps, the layers of
// the animation, and the curve of coverage against plan length beside it.
#pragma once

#include "reports/result_input.h"
#include "reports/viewer_data.h"

#include <filesystem>
#include <string>
#include <vector>

namespace surecover::reports {

// The page of one run. `back_href`: link to the report it belongs to ("" for none).
// Deterministic: the same plan gives the same bytes.
std::string viewer_html(const render::SavedPlan& plan, const ViewerData& data, const std::string& back_href);

struct ViewerSummary {
  std::vector<std::filesystem::path> files;  // written, in summary.csv order
  std::size_t bytes = 0;                     // all pages together
};

// RUN_DIR/viewer.html for a run folder holding plan.json. Throws io::InputError naming the
// file that is missing, malformed or cannot be written.
std::filesystem::path write_run_viewer(const std::filesystem::path& run_dir, const std::string& back_href,
                                       const ViewerDataOptions& options = {});

// The viewer of every successful run of a result directory (its summary.csv rows), on
// `threads` threads (pages do not depend on it), each page written atomically. Throws
// io::InputError for the first run that cannot be read or written.
ViewerSummary write_run_viewers(const ResultInput& result, int threads = 1, const ViewerDataOptions& options = {});

}  // namespace surecover::reports
