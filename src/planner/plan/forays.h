// Purpose: Algorithm 1 (COMPUTECOVERAGEEDGES): forays from the start node across every
// edge that adds coverage and can be reached from and returned to the start.
#pragma once

#include "planner/coverage/coverage_tracker.h"
#include "planner/plan/reachability.h"

#include <functional>
#include <vector>

namespace surecover {

struct ForayPlan {
  std::vector<std::size_t> steps;    // edge indices in execution order
  std::vector<std::size_t> crossed;  // distinct edges crossed, in order of first crossing:
                                     // the CCR is the union of their Theorem-1 regions
  std::vector<std::size_t> covered;  // the tracker's covered samples after each of `crossed`
  int forays = 0;
};

// The analytic Theorem-1 region of an edge.
using EdgeRegion = std::function<StepRegion(std::size_t edge)>;

// Considers edges in index order. An edge qualifies when its source is reachable from
// `start`, its target reaches `start`, it was not already crossed, and its region adds
// coverage (tracker's test). For each, appends start -> source, the edge, target -> start
// and adds the regions of all newly crossed edges to `tracker`. `threads` > 1 runs the
// coverage tests of blocks of edges ahead concurrently (region_of must then be safe to call
// from several threads); the plan does not depend on it.
ForayPlan plan_forays(const SegmentGraph& graph, const Reachability& reach,
                      const EdgeRegion& region_of, CoverageTracker& tracker, int threads = 1);

}  // namespace surecover
