// Purpose: stadia (Definition 4) as polygons inscribed in the true shape.
#pragma once

#include "planner/geometry/polygon.h"

namespace surecover {

// Stad(a, b, r): the points within r of segment ab, as a counter-clockwise convex ring
// whose vertices lie on the true boundary (so the polygon is inside the true stadium).
// `points_per_circle` (>= 8) vertices approximate a full circle; each cap gets half.
Ring inscribed_stadium(const Vec2& a, const Vec2& b, double r, int points_per_circle);

}  // namespace surecover
