// Purpose: what the step viewer of one run needs, computed once and inlined in its page:
// W, every step (possible-state segments and heading, in compact indexed form), the
// nominal plan length after each step, and the coverage after blocks of steps as
// display-simplified polygons with its exact area (render::CoverageProgression).
#pragma once

#include "render/coverage_progression.h"
#include "render/saved_plan.h"

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace surecover::reports {

struct ViewerDataOptions {
  std::size_t max_blocks = 200;     // coverage snapshots (a plan with fewer steps: one a step)
  double tolerance_per_size = 5e-4;  // display simplification, as a fraction of W's extent
  double unit_per_size = 5e-5;       // coordinate quantum of the page, as a fraction of W's extent
};

struct ViewerData {
  std::string json;  // the page's data (format "surecover-viewer/1"; reports/README.md)
  // Coverage against plan length at the block ends, from (0, 0): (metres, ratio of W).
  std::vector<std::pair<double, double>> curve;
  std::vector<std::size_t> block_steps;   // steps done at each block end
  std::vector<double> block_areas;        // m^2 certainly covered then (exact)
  std::size_t ring_points = 0;            // vertices of the blocks' display rings
};

// Runs `progression` (fresh: at step 0) to the end in at most options.max_blocks blocks.
// Deterministic: the same plan gives the same text.
ViewerData viewer_data(const render::SavedPlan& plan, render::CoverageProgression& progression,
                       const ViewerDataOptions& options = {});

}  // namespace surecover::reports
