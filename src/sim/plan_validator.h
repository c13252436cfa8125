// Purpose: execute a plan in the independent simulator under adversarial and random
// disturbances and check what the plan claims (possible-state segments, certainly covered
// region). Shares no geometry code with the planner.
#pragma once

#include "sim/disk_simulator.h"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace surecover::sim {

// Possible states: the segment [p, q], or with `arc_centre` the shorter arc from p to q of
// the circle about it of radius ClaimedPlan::radius (the robot touching a corner of W).
struct Segment {
  Point p;
  Point q;
  std::optional<Point> arc_centre = std::nullopt;
};

struct PlanStep {
  double heading = 0.0;  // commanded direction u, radians CCW from +x
  Segment from;          // possible states before the step (a superset is allowed)
  Segment to;            // possible states after the step
};

struct RegionPolygon {  // one polygon of the claimed certainly covered region
  std::vector<Point> outer;
  std::vector<std::vector<Point>> holes;
};

struct ClaimedPlan {
  World world;
  double radius = 0.3;     // robot radius rho, metres
  double theta_max = 0.0;  // radians
  Point start;             // known start state
  std::vector<PlanStep> steps;
  std::vector<RegionPolygon> region;  // the claimed certainly covered region
};

enum class Disturbance {
  kPlusExtreme,     // +theta_max every step
  kMinusExtreme,    // -theta_max every step
  kAlternating,     // +theta_max, -theta_max, ... (and the opposite phase)
  kRandomExtreme,   // +-theta_max chosen at random each step
  kUniform,         // uniform in [-theta_max, theta_max] each step
};

struct ValidationOptions {
  int random_trials = 50;      // trials of each random policy (the extreme ones run once)
  int region_points = 500;     // points sampled uniformly in the claimed region
  std::uint64_t seed = 1;      // all sampling is deterministic given the seed
  double position_tolerance = 1e-6;  // metres: slack for "lies on the predicted segment"
  double coverage_tolerance = 1e-7;  // metres: slack for "within rho of the path"
  // Also check that every sampled region point lies inside W and within the Theorem-2
  // reach rho (1 + 1 / sin theta_max) of W's boundary (no plan can cover farther points).
  bool check_region_bounds = true;
};

struct Violation {
  std::string kind;  // "position" (left the predicted segment), "coverage" (point missed),
                     // "outside_world" (region point not in W) or "beyond_envelope"
                     // (region point farther than the Theorem-2 reach from W's boundary)
  int trial = 0;
  int step = -1;     // step index for position violations
  Point where;       // offending position or region point
  double amount = 0.0;  // metres beyond the tolerance
};

struct ValidationReport {
  int trials = 0;
  int steps_simulated = 0;
  int points_checked = 0;            // region points times trials
  std::vector<Violation> violations;  // worst first, at most 20 kept
  int violation_count = 0;
  std::map<std::string, int> violations_by_kind;  // all violations counted by kind
  double worst_position_error = 0.0;  // metres, largest distance outside a predicted segment
  double worst_coverage_gap = 0.0;    // metres, largest (distance to path - rho) seen; negative
                                      // (a safety margin) when every point is covered, 0 if none
};

// Trials run in this order: kPlusExtreme, kMinusExtreme, kAlternating (starting with +, then
// with -), random_trials x kRandomExtreme, random_trials x kUniform; Violation::trial indexes
// them. Region points are sampled once per call (polygons are assumed disjoint). Throws
// std::runtime_error (naming trial and step) if a step's ray never touches W.
ValidationReport validate_plan(const ClaimedPlan& plan, const ValidationOptions& options);

}  // namespace surecover::sim
