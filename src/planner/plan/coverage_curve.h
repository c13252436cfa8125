// Purpose: how a plan's coverage grows with the distance driven: the nominal (error-free)
// length of each step, and the certainly covered area after each step estimated on the
// coverage grid (for the coverage-against-length curve and length_to_90 / length_to_99).
#pragma once

#include "planner/coverage/coverage_tracker.h"
#include "planner/cspace/ray_shooter.h"
#include "planner/plan/plan_step.h"

#include <vector>

namespace surecover {

// Metres of each step when executed without error from `start`: the ray from the current
// position at the step's heading (radians) to dC. Steps after a ray that hits nothing
// (impossible from a point of C) have length 0.
std::vector<double> nominal_step_lengths(const RayShooter& rays, const Vec2& start, const std::vector<double>& headings);

struct CoverageProgress {
  std::vector<CoveragePoint> curve;  // at most about kCurvePoints points, the plan's end last
  double length_to_90 = 0.0;         // metres until 90 % of the final estimate is covered
  double length_to_99 = 0.0;
};

inline constexpr std::size_t kCurvePoints = 200;

// The curve and the lengths to 90 % and 99 % from each step's nominal length
// (nominal_step_lengths) and the area covered after it (m^2, non-decreasing).
CoverageProgress coverage_progress(const std::vector<double>& lengths, const std::vector<double>& covered_after);

// The area covered after each step, estimated by marking each step's region on `tracker`
// in order (steps with first_time[i] false cross an edge crossed before: nothing new).
std::vector<double> covered_after_steps(CoverageTracker tracker, const std::vector<StepRegion>& regions,
                                        const std::vector<bool>& first_time, double sample_area);

}  // namespace surecover
