// Purpose: intersection of the four corner stadia with Boost.Geometry.
#include "planner/coverage/certainly_covered.h"

#include "planner/coverage/stadium.h"
#include "planner/geometry/boost_geometry.h"

#include <boost/geometry/algorithms/intersection.hpp>

namespace surecover {

MultiPolygon certainly_covered(const Vec2& p, const Vec2& q, const Vec2& p2, const Vec2& q2,
                               double rho, int points_per_circle) {
  const auto stadium = [&](const Vec2& a, const Vec2& b) {
    bgx::Polygon poly;
    poly.outer() = bgx::to_ring(inscribed_stadium(a, b, rho, points_per_circle));
    return poly;
  };
  bgx::MultiPolygon current;
  boost::geometry::intersection(stadium(p, q2), stadium(q, p2), current);
  for (const auto& [a, b] : {std::pair{p, p2}, std::pair{q, q2}}) {
    if (current.empty()) break;
    bgx::MultiPolygon next;
    boost::geometry::intersection(current, stadium(a, b), next);
    current = std::move(next);
  }
  return bgx::from_boost(current);
}

}  // namespace surecover
