// Purpose: the plan's vocabulary shared by the planner's stages and its result: one step
// of the plan, and a point of the coverage-against-length curve.
#pragma once

#include "planner/geometry/vec2.h"

#include <cstddef>
#include <optional>

namespace surecover {

struct PlanStep {
  double u = 0.0;       // commanded heading, radians CCW from +x
  Vec2 from_p, from_q;  // possible states before the step (the source node's segment, a
                        // superset of the exact set; [x, x] for a known start)
  Vec2 to_p, to_q;      // possible states after the step
  // When set, the states before (after) the step are not the segment but the shorter arc
  // from p to q of the circle of radius rho about this centre: the robot touching a convex
  // corner of W (a node on an arc of dC).
  std::optional<Vec2> from_arc_centre, to_arc_centre;
};

// Coverage as the plan goes on: after `step` steps, `length` metres of nominal driving,
// `covered` m^2 certainly covered, estimated on the coverage grid's sample points.
struct CoveragePoint {
  std::size_t step = 0;
  double length = 0.0;
  double covered = 0.0;
};

}  // namespace surecover
