// Purpose: a diff as one self-contained HTML page: the verdict, the run table (sortable
// with JavaScript, readable without), runs on one side only, changed maps and parameters,
// and for every run whose certainly covered region changed a picture of what it gained
// and lost (PNG inlined).
#pragma once

#include "reports/run_diff.h"

#include <string>

namespace surecover::reports {

struct DiffHtmlOptions {
  int figure_width_px = 900;
  std::size_t max_pictures = 40;  // the runs with the largest change of area first
};

std::string diff_html(const DiffResult& diff, const DiffHtmlOptions& options = {});

}  // namespace surecover::reports
