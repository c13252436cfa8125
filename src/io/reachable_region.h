// Purpose: the part of a map the robot can reach: free space farther than the robot's
// radius from every position of one component of its configuration space C is never
// touched by it (behind a gap narrower than the robot), so no plan can cover it. Cutting it
// off leaves the walls the robot can touch unchanged.
#pragma once

#include "planner/geometry/polygon.h"

#include <optional>

namespace surecover::io {

struct ReachableRegion {
  Polygon polygon;              // valid, outer CCW, holes CW, inside the input
  int components = 0;           // components of (an outer approximation of) C
  double dropped_area = 0.0;    // m^2 given up
};

// `polygon` (valid, metres) cut to the points within rho of one component of C: the one
// nearest to `near` when given, else the largest. C is approximated from outside by the
// erosion by rho minus a small margin (passages a hair narrower than 2 rho count as open),
// and the cut runs farther than rho plus a margin from it, through free space only; so
// every position of the robot in that component, and every wall within rho of one, is
// unchanged. With one component, or none (components == 0: the robot fits nowhere), the
// polygon is returned as it is.
ReachableRegion reachable_region(const Polygon& polygon, double rho, const std::optional<Vec2>& near);

}  // namespace surecover::io
