// Purpose: intersection of the four corner stadia by convex clipping.
#include "planner/coverage/certainly_covered.h"

#include "planner/coverage/stadium.h"
#include "planner/geometry/convex_clip.h"

namespace surecover {

// The inscribed stadia are convex, so their intersection is one convex polygon: clipping
// one by the half-planes of the others gives it exactly (up to one rounding per new
// vertex), about 50x faster than a general overlay (docs/PERFORMANCE.md).
MultiPolygon certainly_covered(const Vec2& p, const Vec2& q, const Vec2& p2, const Vec2& q2,
                               double rho, int points_per_circle) {
  Ring current = inscribed_stadium(p, q2, rho, points_per_circle);
  for (const auto& [a, b] : {std::pair{q, p2}, std::pair{p, p2}, std::pair{q, q2}}) {
    current = clip_convex(current, inscribed_stadium(a, b, rho, points_per_circle));
    if (current.empty()) return {};
  }
  return {Polygon{std::move(current), {}}};
}

}  // namespace surecover
