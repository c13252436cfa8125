// Purpose: the exact (analytic) Theorem-1 region of one step, for fast point and row
// queries without building a polygon.
#pragma once

#include "planner/geometry/vec2.h"

#include <optional>
#include <utility>

namespace surecover {

// The points within rho of all four corner segments [p, q2], [q, p2], [p, p2], [q, q2] of
// a step from [p, q] to [p2, q2] (Theorem 1 with the labelling-proof extra stadia).
struct StepRegion {
  Vec2 p, q, p2, q2;
  double rho = 0.0;

  bool contains(const Vec2& x) const;
  // The x-interval of the region on the horizontal line at height y (it is convex), or
  // nullopt when the line misses it.
  std::optional<std::pair<double, double>> row(double y) const;
  // Bounding box (lo, hi) of the region's superset Stad(p, q2) n Stad(q, p2).
  std::pair<Vec2, Vec2> bounds() const;
};

// The x-interval of Stad(a, b, r) on the line at height y, or nullopt.
std::optional<std::pair<double, double>> stadium_row(const Vec2& a, const Vec2& b, double r, double y);

}  // namespace surecover
