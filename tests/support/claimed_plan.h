// Purpose: test helper: turn a planner result into what the independent simulator checks,
// and load maps from the repository's maps/ folder.
#pragma once

#include "support/repo_path.h"

#include "planner/plan/planner.h"
#include "sim/plan_validator.h"

#include <string>

namespace surecover::testing {

inline sim::Point to_sim(const Vec2& v) { return {v.x(), v.y()}; }

inline std::vector<sim::Point> to_sim(const Ring& ring) {
  std::vector<sim::Point> out;
  for (const Vec2& v : ring) out.push_back(to_sim(v));
  return out;
}

inline sim::ClaimedPlan claimed_plan(const Environment& env, const PlannerOptions& options,
                                     const PlanResult& result) {
  sim::ClaimedPlan plan;
  plan.world.rings.push_back(to_sim(env.polygon().outer));
  for (const Ring& hole : env.polygon().holes) plan.world.rings.push_back(to_sim(hole));
  plan.radius = options.robot_radius;
  plan.theta_max = options.theta_max;
  plan.start = to_sim(result.start);
  for (const PlanStep& s : result.steps) {
    sim::PlanStep step{s.u, {to_sim(s.from_p), to_sim(s.from_q), {}}, {to_sim(s.to_p), to_sim(s.to_q), {}}};
    if (s.from_arc_centre) step.from.arc_centre = to_sim(*s.from_arc_centre);
    if (s.to_arc_centre) step.to.arc_centre = to_sim(*s.to_arc_centre);
    plan.steps.push_back(step);
  }
  for (const Polygon& p : result.ccr) {
    sim::RegionPolygon r;
    r.outer = to_sim(p.outer);
    for (const Ring& h : p.holes) r.holes.push_back(to_sim(h));
    plan.region.push_back(std::move(r));
  }
  return plan;
}

}  // namespace surecover::testing
