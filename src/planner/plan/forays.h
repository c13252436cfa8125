// Purpose: Algorithm 1 (COMPUTECOVERAGEEDGES): forays from the start node across every
// edge that adds coverage and can be reached from and returned to the start.
#pragma once

#include "planner/coverage/coverage_tracker.h"
#include "planner/plan/reachability.h"

#include <functional>
#include <vector>

namespace surecover {

struct ForayPlan {
  std::vector<std::size_t> steps;  // edge indices in execution order
  int forays = 0;
  std::size_t regions_built = 0;   // Theorem-1 polygons computed (crossed edges)
  std::size_t edges_crossed = 0;   // distinct edges whose regions are in the CCR
};

// The analytic region of an edge (cheap) and its polygon (built only for crossed edges).
struct EdgeRegions {
  std::function<StepRegion(std::size_t edge)> step;
  std::function<MultiPolygon(std::size_t edge)> polygon;
};

// Considers edges in index order. An edge qualifies when its source is reachable from
// `start`, its target reaches `start`, it was not already crossed, and its region adds
// coverage (tracker's test). For each, appends start -> source, the edge, target -> start
// and adds the regions of all newly crossed edges to `tracker`.
ForayPlan plan_forays(const SegmentGraph& graph, const Reachability& reach,
                      const EdgeRegions& regions, CoverageTracker& tracker);

}  // namespace surecover
