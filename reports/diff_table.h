// Purpose: the run table of a diff as text cells, shared by its markdown and HTML forms
// (and the verdict line every form starts with).
#pragma once

#include "reports/run_diff.h"

#include <string>
#include <vector>

namespace surecover::reports {

// Column headings of diff_cells().
const std::vector<std::string>& diff_columns();
// One run's cells: environment, theta, old and new ratio, change, steps and plan-length
// changes, runtime ratio, gained and lost area, verdict. Blank where a side has no value.
std::vector<std::string> diff_cells(const RunDiff& run);

// "1 of 36 runs lost more than 0.005 of coverage ratio: maze, θmax 1.0°" (with a length
// tolerance also, or instead, "1 of 36 runs have plans more than 10 % longer: maze, θmax
// 1.0° (+12.5 %)"), or "no run lost more than 0.005 of coverage ratio (36 matched, 2
// changed)", or "... no changes".
std::string verdict(const DiffResult& diff);

// A share as a percentage: 0.1 -> "10 %", 0.125 -> "12.5 %".
std::string percent_text(double share);

// Signed fixed-point text: "+0.0123", "-3", "0".
std::string signed_fixed(double value, int decimals);

}  // namespace surecover::reports
