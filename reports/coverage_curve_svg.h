// Purpose: the curve the viewer walks along: certainly covered share of W against plan
// length for one run, as an inline SVG chart with a marker the page's script moves.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace surecover::reports {

// An <svg> of width x height CSS pixels: x plan length (m, 0 .. plan_length), y coverage
// (%, 0 .. 100), round ticks and grid, the curve through `points` ((metres, ratio) in
// order), a vertical line (id "chart-now") and a marker (id "chart-marker") at the start.
// The axes' mapping is in data attributes (data-x-max, data-left, data-right, data-top,
// data-bottom) so a script can move the two to a point of the plan.
std::string coverage_curve_svg(const std::vector<std::pair<double, double>>& points, double plan_length, int width,
                               int height);

}  // namespace surecover::reports
