// Purpose: the foray loop of Algorithm 1.
#include "planner/plan/forays.h"

namespace surecover {

ForayPlan plan_forays(const SegmentGraph& graph, const Reachability& reach,
                      const EdgeRegion& region_of, CoverageTracker& tracker) {
  ForayPlan plan;
  const auto& edges = graph.edges();
  std::vector<bool> crossed(edges.size(), false);
  for (std::size_t e = 0; e < edges.size(); ++e) {
    if (crossed[e]) continue;
    const Edge& edge = edges[e];
    if (!reach.from_start(edge.source) || !reach.to_start(edge.target)) continue;
    if (!tracker.adds_coverage(region_of(e))) continue;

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
    }
    ++plan.forays;
  }
  return plan;
}

}  // namespace surecover
