// Purpose: one saved plan read back for playback (animation, viewer): W, the robot, and
// every step of plan.json with its possible-state segments (docs/OUTPUT.md). Read
// tolerantly: keys this reader does not know are ignored.
#pragma once

#include "planner/geometry/polygon.h"

#include <filesystem>
#include <string>
#include <optional>
#include <vector>

namespace surecover::render {

// One step of plan.json, as saved.
struct SavedStep {
  double u_deg = 0.0;      // commanded heading, degrees counter-clockwise from +x, [0, 360)
  Vec2 from_p, from_q;     // possible states before the step (a point for a known start)
  Vec2 to_p, to_q;         // possible states after it
  // from_arc_centre / to_arc_centre: the states are then a sub-arc about this point (the
  // robot touching a corner of W), not the segment.
  std::optional<Vec2> from_arc_centre, to_arc_centre;
  // The radius (metres) of the step's Theorem-1 region for a robot of radius rho: rho, less
  // the larger sagitta of a sub-arc's chord (planner/coverage/step_region.h).
  double region_radius(double rho) const;
};

struct SavedPlan {
  std::filesystem::path dir;     // the run folder
  std::string map_name;
  Polygon environment;           // W as planned (environment_wkt), metres
  double robot_radius = 0.0;     // rho, metres
  double theta_max_deg = 0.0;    // degrees
  Vec2 start{0.0, 0.0};          // the known start, on the boundary of C
  std::vector<SavedStep> steps;  // execution order
  double ccr_area = 0.0;         // m^2, as planned
  double free_area = 0.0;        // area of W, m^2
  double plan_length = 0.0;      // metres of the nominal execution, as planned
  int points_per_circle = 64;    // parameters.points_per_circle: the stadia's resolution
};

// Reads RUN_DIR/plan.json (`format` surecover-plan/1). The steps are converted while
// parsing, so a plan of 10^5 steps never exists as a JSON tree. Throws io::InputError
// naming the file (and the field) when it is missing, is not JSON or lacks a field.
SavedPlan read_saved_plan(const std::filesystem::path& run_dir);

}  // namespace surecover::render
