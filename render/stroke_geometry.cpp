// Purpose: stroke tessellation.
#include "render/stroke_geometry.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace surecover::render {

std::vector<Point> stroke_triangles(const Path& points, double width, bool closed) {
  std::vector<Point> out;
  if (points.empty() || !(width > 0.0)) return out;
  const double r = width / 2.0;
  // Disc polygon: chord error below 1/20 unit, at least 8 sides.
  const double step = std::acos(std::max(0.0, 1.0 - 0.05 / r));  // angle of a chord within 0.05 of the arc
  const int sides = std::clamp(static_cast<int>(std::ceil(std::numbers::pi / step)), 8, 96);
  std::vector<Point> unit(sides);
  for (int k = 0; k < sides; ++k) {
    const double a = 2.0 * std::numbers::pi * k / sides;
    unit[k] = {std::cos(a) * r, std::sin(a) * r};
  }
  const auto disc = [&](Point c) {
    for (int k = 1; k + 1 < sides; ++k) {
      out.push_back({c.x + unit[0].x, c.y + unit[0].y});
      out.push_back({c.x + unit[k].x, c.y + unit[k].y});
      out.push_back({c.x + unit[k + 1].x, c.y + unit[k + 1].y});
    }
  };
  const std::size_t n = points.size();
  const std::size_t segments = n < 2 ? 0 : (closed ? n : n - 1);
  out.reserve(segments * 6 + n * 3 * (sides - 2));
  for (std::size_t i = 0; i < segments; ++i) {
    const Point a = points[i];
    const Point b = points[(i + 1) % n];
    const double length = std::hypot(b.x - a.x, b.y - a.y);
    if (!(length > 0.0)) continue;
    const double nx = -(b.y - a.y) / length * r, ny = (b.x - a.x) / length * r;
    const Point a0{a.x + nx, a.y + ny}, a1{a.x - nx, a.y - ny}, b0{b.x + nx, b.y + ny}, b1{b.x - nx, b.y - ny};
    out.insert(out.end(), {a0, b0, b1, a0, b1, a1});
  }
  for (const Point& p : points) disc(p);
  return out;
}

}  // namespace surecover::render
