// Purpose: which route the planner takes over its graph (route.h) and the budgets of the
// tour: plain settings, for the readers of configs and command lines.
#pragma once

#include <optional>
#include <string>

namespace surecover {

enum class RouterKind {
  kPaper,  // Algorithm 1: a foray start -> edge -> start for every edge that adds coverage
  kTour,   // one walk: chosen edges ordered as a rural postman tour, no return trips
};

// "paper" / "tour"; parse_router throws std::invalid_argument naming the choices.
std::string router_name(RouterKind router);
RouterKind parse_router(const std::string& name);

struct RouteSettings {
  RouterKind router = RouterKind::kTour;
  // Tour: coverage ratio the tour may give up against crossing every edge it can reach
  // (chosen edges are dropped while the loss stays within it).
  double coverage_tolerance = 0.001;
  std::optional<double> max_length;       // metres of nominal driving: the best plan within it
  std::optional<double> coverage_target;  // ratio of W in (0, 1]: the shortest plan reaching it
};

// Throws std::invalid_argument naming the setting.
void validate_route_settings(const RouteSettings& settings);

}  // namespace surecover
