// Purpose: Algorithm 1 over the start candidates.
#include "planner/plan/route_paper.h"

#include "planner/plan/forays.h"
#include "planner/plan/reachability.h"

#include <chrono>

namespace surecover {

Route route_paper(const RouteInputs& in, bool all_pairs) {
  Route best;
  std::vector<int> hops;
  if (all_pairs && !in.start.nodes.empty()) {
    const auto t0 = std::chrono::steady_clock::now();
    hops = floyd_warshall(in.graph);
    best.all_pairs_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  const double rho = in.regions.robot_radius();
  bool found = false;
  for (const int s : in.start.nodes) {
    const Reachability reach = all_pairs ? Reachability::from_matrix(in.graph, hops, s)
                                         : Reachability::by_search(in.graph, s);
    CoverageTracker tracker = in.new_tracker();
    if (in.start.first_step) {
      const StateSegment& x = *in.start.state;
      tracker.add({x.p, x.q, in.start.first_step->p, in.start.first_step->q, rho});
    }
    ForayPlan plan = plan_forays(in.graph, reach, in.regions, tracker, in.threads);
    if (!found || tracker.covered_samples() > best.covered_samples) {
      found = true;
      best.start_node = s;
      best.covered_samples = tracker.covered_samples();
      best.steps = std::move(plan.steps);
      best.crossed = std::move(plan.crossed);
      best.covered = std::move(plan.covered);
      best.forays = plan.forays;
    }
  }
  return best;
}

}  // namespace surecover
