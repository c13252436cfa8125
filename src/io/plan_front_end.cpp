// Purpose: the checks and the planner call shared by the front ends (plan_front_end.h).
#include "io/plan_front_end.h"

#include "io/input_error.h"
#include "io/number_format.h"

#include <algorithm>
#include <cmath>

namespace surecover::io {

void check_theta_max_deg(double theta_max_deg, const std::string& name) {
  if (!(theta_max_deg > 0.0 && theta_max_deg < 90.0))
    throw InputError(name + ": must be in (0, 90) degrees, got " + format_double(theta_max_deg));
}

void check_robot_radius(double radius, const std::string& name) {
  if (!(radius > 0.0) || !std::isfinite(radius))
    throw InputError(name + ": must be a positive number of metres, got " + format_double(radius));
}

void check_robot_fits(const Environment& environment, const std::string& origin, double radius,
                      const std::string& radius_name) {
  const Vec2 extent = environment.max_corner() - environment.min_corner();
  if (2.0 * radius > std::min(extent.x(), extent.y()))
    throw InputError(origin + ": the map (" + format_double(extent.x()) + " x " + format_double(extent.y()) +
                     " m) is narrower than the robot (" + radius_name + " " + format_double(radius) + " m)");
}

PlanResult plan_map(const Environment& environment, const std::string& origin, const PlannerOptions& options) {
  try {
    return plan_coverage(environment, options);
  } catch (const GeometryError& e) {
    throw InputError(origin + ": " + e.what());
  }
}

}  // namespace surecover::io
