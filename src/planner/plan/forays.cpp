// Purpose: the foray loop of Algorithm 1, with the coverage test of a block of edges run
// ahead in parallel.
#include "planner/plan/forays.h"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <thread>

namespace surecover {
namespace {

// Edges whose coverage test is run ahead at once; big enough to keep threads busy, small
// enough that few "adds coverage" answers go stale before their edge's turn.
constexpr std::size_t kBlock = 512;

}  // namespace

ForayPlan plan_forays(const SegmentGraph& graph, const Reachability& reach,
                      const EdgeRegion& region_of, CoverageTracker& tracker, int threads) {
  ForayPlan plan;
  const auto& edges = graph.edges();
  std::vector<bool> crossed(edges.size(), false);
  const auto eligible = [&](std::size_t e) {
    return !crossed[e] && reach.from_start(edges[e].source) && reach.to_start(edges[e].target);
  };
  // may_add[e - first]: the tracker's answer for edge e at the start of its block. Covered
  // samples only ever grow, so "adds nothing" stays true and skips the edge; "adds" is
  // asked again at the edge's turn. The result is the one-edge-at-a-time loop's exactly.
  std::vector<std::uint8_t> may_add(kBlock);
  const int workers = std::max(1, threads);
  for (std::size_t first = 0; first < edges.size(); first += kBlock) {
    const std::size_t last = std::min(edges.size(), first + kBlock);
    std::atomic<std::size_t> next{first};
    const auto ahead = [&] {
      for (std::size_t e = next++; e < last; e = next++)
        may_add[e - first] = eligible(e) && tracker.adds_coverage(region_of(e)) ? 1 : 0;
    };
    if (workers == 1) {
      ahead();
    } else {
      std::vector<std::thread> pool;
      for (int t = 1; t < workers; ++t) pool.emplace_back(ahead);
      ahead();
      for (auto& t : pool) t.join();
    }
    for (std::size_t e = first; e < last; ++e) {
      if (!may_add[e - first] || !eligible(e)) continue;
      if (!tracker.adds_coverage(region_of(e))) continue;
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
      }
      ++plan.forays;
    }
  }
  return plan;
}

}  // namespace surecover
