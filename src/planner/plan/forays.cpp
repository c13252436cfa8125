// Purpose: the foray loop of Algorithm 1, with the coverage tests of blocks of edges run
// ahead on helper threads while the loop itself goes on (scan_ahead).
#include "planner/plan/forays.h"

#include "planner/plan/scan_ahead.h"

namespace surecover {

ForayPlan plan_forays(const SegmentGraph& graph, const Reachability& reach,
                      const EdgeRegion& region_of, CoverageTracker& tracker, int threads) {
  ForayPlan plan;
  const auto& edges = graph.edges();
  std::vector<bool> crossed(edges.size(), false);  // the loop's own
  const auto reachable = [&](std::size_t e) {
    return reach.from_start(edges[e].source) && reach.to_start(edges[e].target);
  };
  // An edge is skipped when, at some moment before the loop reaches it, it was unreachable
  // or added no coverage. Covered samples only ever grow (and a concurrent count is at least
  // the later one: CoverageGrid::mark), so "adds nothing" stays true; visit asks both again
  // at the edge's turn. The plan is the one-edge-at-a-time loop's exactly.
  const auto skip = [&](std::size_t e) { return !reachable(e) || !tracker.adds_coverage(region_of(e)); };
  const auto visit = [&](std::size_t e) {
    if (crossed[e] || !reachable(e) || !tracker.adds_coverage(region_of(e))) return;
    const Edge& edge = edges[e];
    std::vector<std::size_t> foray = reach.path_from_start(edge.source);
    foray.push_back(e);
    const std::vector<std::size_t> back = reach.path_to_start(edge.target);
    foray.insert(foray.end(), back.begin(), back.end());
    for (const std::size_t f : foray) {
      plan.steps.push_back(f);
      if (crossed[f]) continue;
      crossed[f] = true;
      plan.crossed.push_back(f);
      tracker.add(region_of(f));
      plan.covered.push_back(tracker.covered_samples());
    }
    ++plan.forays;
  };
  scan_ahead(edges.size(), skip, visit, threads);
  return plan;
}

}  // namespace surecover
