// Purpose: regions made light enough for a browser to draw: every ring simplified for
// display only (the saved regions stay exact). Boost.Geometry lives in the .cpp.
#pragma once

#include "planner/geometry/polygon.h"

#include <vector>

namespace surecover::reports {

// The rings (outer and holes alike, any orientation) of `region`, each simplified by
// Douglas-Peucker within `tolerance` metres (Boost.Geometry's simplify); rings left with
// fewer than 3 points or an area under tolerance^2 are dropped. For filling with the
// even-odd rule: a simplified ring may touch or cross another, so this is no valid
// geometry, only a picture within `tolerance` of the region's boundary.
std::vector<Ring> display_rings(const MultiPolygon& region, double tolerance);

}  // namespace surecover::reports
