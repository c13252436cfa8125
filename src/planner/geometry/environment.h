// Purpose: the environment W, a validated polygon with holes in normalised form.
#pragma once

#include "planner/geometry/polygon.h"

#include <vector>

namespace surecover {

// One directed edge of W. The interior of W is on its left.
struct WallEdge {
  Vec2 a;
  Vec2 b;
  int ring = 0;  // 0: outer ring, k > 0: hole k-1
};

class Environment {
 public:
  // Validates and normalises `raw`: drops a repeated closing point, repeated consecutive
  // points and exactly collinear vertices; orients the outer ring counter-clockwise and
  // holes clockwise. Throws GeometryError with a one-line reason for non-finite
  // coordinates, rings with fewer than 3 distinct points, zero area, self-intersection,
  // holes outside or crossing the outer ring, and overlapping holes.
  static Environment from_polygon(const Polygon& raw);

  const Polygon& polygon() const { return polygon_; }
  const std::vector<WallEdge>& edges() const { return edges_; }
  double area() const { return area_; }
  // Largest extent of the bounding box, metres: the scale of relative tolerances.
  double scale() const { return scale_; }
  Vec2 min_corner() const { return min_; }
  Vec2 max_corner() const { return max_; }

 private:
  Polygon polygon_;
  std::vector<WallEdge> edges_;
  double area_ = 0.0;
  double scale_ = 1.0;
  Vec2 min_{0, 0};
  Vec2 max_{0, 0};
};

}  // namespace surecover
