// Purpose: the foray loop of Algorithm 1, with the coverage tests of blocks of edges run
// ahead on helper threads while the loop itself goes on.
#include "planner/plan/forays.h"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <memory>
#include <thread>

namespace surecover {
namespace {

// Edges per look-ahead block, and how many blocks helpers may run ahead of the loop: far
// enough to keep them busy, near enough that few "adds coverage" answers go stale. Small
// blocks let the loop compute blocks ahead itself instead of waiting for a helper's.
constexpr std::size_t kBlock = 64;
constexpr std::size_t kLead = 24;

}  // namespace

ForayPlan plan_forays(const SegmentGraph& graph, const Reachability& reach,
                      const EdgeRegion& region_of, CoverageTracker& tracker, int threads) {
  ForayPlan plan;
  const auto& edges = graph.edges();
  const std::size_t blocks = (edges.size() + kBlock - 1) / kBlock;
  std::vector<bool> crossed(edges.size(), false);  // the loop's own
  const auto reachable = [&](std::size_t e) {
    return reach.from_start(edges[e].source) && reach.to_start(edges[e].target);
  };
  // may_add[e]: the tracker's answer for edge e at some moment before the loop reaches it.
  // Covered samples only ever grow (and a concurrent count is at least the later one:
  // CoverageGrid::mark), so "adds nothing" stays true and skips the edge; "adds" is asked
  // again at the edge's turn. The plan is the one-edge-at-a-time loop's exactly.
  std::vector<std::uint8_t> may_add(edges.size(), 0);
  const auto ready = std::make_unique<std::atomic<bool>[]>(blocks);
  std::atomic<std::size_t> next_block{0};  // next block whose answers nobody computes yet
  std::atomic<std::size_t> current{0};     // block the loop is on
  const auto look_ahead = [&](std::size_t b) {
    for (std::size_t e = b * kBlock; e < std::min(edges.size(), (b + 1) * kBlock); ++e)
      may_add[e] = reachable(e) && tracker.adds_coverage(region_of(e)) ? 1 : 0;
    ready[b].store(true, std::memory_order_release);
    ready[b].notify_all();
  };
  const auto helper = [&] {
    for (std::size_t b = next_block++; b < blocks; b = next_block++) {
      for (std::size_t c = current.load(); b > c + kLead; c = current.load()) current.wait(c);
      look_ahead(b);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::max(1, threads); ++t) pool.emplace_back(helper);

  for (std::size_t b = 0; b < blocks; ++b) {
    // Until this block's answers are in, compute the next untaken block's here (this one's
    // when no helper has taken it, or when there is no helper).
    while (!ready[b].load(std::memory_order_acquire)) {
      const std::size_t c = next_block.load() <= b + kLead ? next_block++ : blocks;
      if (c < blocks) look_ahead(c);
      else ready[b].wait(false, std::memory_order_acquire);
    }
    for (std::size_t e = b * kBlock; e < std::min(edges.size(), (b + 1) * kBlock); ++e) {
      if (!may_add[e] || crossed[e]) continue;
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
    current.store(b + 1);
    current.notify_all();
  }
  for (auto& t : pool) t.join();
  return plan;
}

}  // namespace surecover
