// Purpose: coverage trackers and the exact union of crossed steps' regions.
#include "planner/plan/edge_regions.h"

#include "planner/coverage/certainly_covered.h"
#include "planner/coverage/region_union.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

namespace surecover {

CoverageTracker make_coverage_tracker(const Environment& environment, double min_gain, double spacing) {
  return CoverageTracker(min_gain, CoverageGrid(environment, spacing));
}

MultiPolygon certainly_covered_union(const std::vector<StepRegion>& steps, double margin,
                                     int points_per_circle, bool accumulate, int threads) {
  // Each polygon in its own slot: the order, and so the union, does not depend on threads.
  std::vector<MultiPolygon> polygons(steps.size());
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t i = next++; i < steps.size(); i = next++) {
      const StepRegion& r = steps[i];
      polygons[i] = certainly_covered(r.p, r.q, r.p2, r.q2, r.rho - margin, points_per_circle);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  return accumulate ? union_accumulated(polygons) : union_all(polygons, threads);
}

}  // namespace surecover
