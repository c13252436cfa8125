// Purpose: Theorem 1, the region certainly covered by one safe step.
#pragma once

#include "planner/geometry/polygon.h"

namespace surecover {

// The region certainly covered by a safe step from possible states [p, q] to [p2, q2]:
// Stad(p, q2) n Stad(q, p2) n Stad(p, p2) n Stad(q, q2), radius rho. The two extra stadia
// make the result correct under either labelling (NOTES.md). Each stadium is inscribed,
// so the result never claims a point outside the true region. Empty when the stadia do not
// all meet. The result is convex (at most one polygon).
MultiPolygon certainly_covered(const Vec2& p, const Vec2& q, const Vec2& p2, const Vec2& q2,
                               double rho, int points_per_circle);

}  // namespace surecover
