// Purpose: marker outlines.
#include "render/marker.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace surecover::render {

Path marker_outline(Point c, MarkerShape shape, double size) {
  const double r = size / 2.0;
  Path out;
  // A regular polygon of n vertices, the first at angle `start` (radians, y down).
  const auto regular = [&](int n, double radius, double start) {
    for (int i = 0; i < n; ++i) {
      const double a = start + 2.0 * std::numbers::pi * i / n;
      out.push_back({c.x + radius * std::cos(a), c.y + radius * std::sin(a)});
    }
  };
  switch (shape) {
    case MarkerShape::kCircle:
      regular(std::clamp(static_cast<int>(std::ceil(r * 4.0)), 24, 256), r, 0.0);
      break;
    case MarkerShape::kSquare:
      regular(4, r * 0.9 * std::numbers::sqrt2, std::numbers::pi / 4);
      break;
    case MarkerShape::kDiamond:
      regular(4, r * 1.1, 0.0);
      break;
    case MarkerShape::kTriangle:  // apex up
      regular(3, r * 1.3, -std::numbers::pi / 2);
      break;
    case MarkerShape::kInvertedTriangle:
      regular(3, r * 1.3, std::numbers::pi / 2);
      break;
  }
  return out;
}

}  // namespace surecover::render
