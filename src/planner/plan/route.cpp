// Purpose: router names and the route settings' checks.
#include "planner/plan/route.h"

#include <cmath>
#include <stdexcept>

namespace surecover {

std::string router_name(RouterKind router) { return router == RouterKind::kPaper ? "paper" : "tour"; }

RouterKind parse_router(const std::string& name) {
  if (name == "paper") return RouterKind::kPaper;
  if (name == "tour") return RouterKind::kTour;
  throw std::invalid_argument("must be paper or tour, got '" + name + "'");
}

void validate_route_settings(const RouteSettings& s) {
  if (!(s.coverage_tolerance >= 0.0 && s.coverage_tolerance < 1.0))
    throw std::invalid_argument("coverage tolerance must be a ratio in [0, 1)");
  if (s.max_length && !(*s.max_length > 0.0 && std::isfinite(*s.max_length)))
    throw std::invalid_argument("max length must be a positive number of metres");
  if (s.coverage_target && !(*s.coverage_target > 0.0 && *s.coverage_target <= 1.0))
    throw std::invalid_argument("coverage target must be a ratio in (0, 1]");
}

}  // namespace surecover
