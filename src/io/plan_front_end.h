// Purpose: what every front end (the `plan` command, the Python module) does around the
// planner for one map: the same checks before planning and the same call, so both accept
// the same inputs and report the same one-line messages. Each front end names its settings
// its own way ("--radius" on the command line, "radius" in Python).
#pragma once

#include "planner/plan/planner.h"

#include <string>

namespace surecover::io {

// Throws InputError "NAME: must be in (0, 90) degrees, got X".
void check_theta_max_deg(double theta_max_deg, const std::string& name);

// Throws InputError "NAME: must be a positive number of metres, got X".
void check_robot_radius(double radius, const std::string& name);

// A disk wider than the map's bounding box fits nowhere. Said before planning, because a
// radius like 1e300 overflows the geometry library before the planner can say it. Throws
// InputError "ORIGIN: the map (W x H m) is narrower than the robot (RADIUS_NAME R m)";
// `origin` names the map (its file).
void check_robot_fits(const Environment& environment, const std::string& origin, double radius,
                      const std::string& radius_name);

// plan_coverage(environment, options), the planner's GeometryError (empty C, a start off
// dC) turned into InputError "ORIGIN: problem". std::invalid_argument (options the planner
// refuses, its message naming the option) passes through.
PlanResult plan_map(const Environment& environment, const std::string& origin, const PlannerOptions& options);

}  // namespace surecover::io
