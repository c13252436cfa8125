// Purpose: inscribed polygons of stadia.
#include "planner/coverage/stadium.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace surecover {
namespace {

// direction(pi i / half) for i = 0 .. half, computed once per `half` (per thread).
const std::vector<Vec2>& half_circle(int half) {
  thread_local std::vector<std::vector<Vec2>> tables;
  if (static_cast<std::size_t>(half) >= tables.size()) tables.resize(static_cast<std::size_t>(half) + 1);
  std::vector<Vec2>& t = tables[static_cast<std::size_t>(half)];
  if (t.empty())
    for (int i = 0; i <= half; ++i) t.push_back(direction(std::numbers::pi * i / half));
  return t;
}

}  // namespace

Ring inscribed_stadium(const Vec2& a, const Vec2& b, double r, int points_per_circle) {
  const int n = std::max(points_per_circle, 8);
  Ring ring;
  const Vec2 d = b - a;
  const double len = d.norm();
  if (len <= 1e-12 * r) {  // a disk
    ring.reserve(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) ring.push_back(a + r * direction(2 * std::numbers::pi * i / n));
    return ring;
  }
  const int half = n / 2;  // steps per semicircle; both ends of each cap are vertices
  ring.reserve(static_cast<std::size_t>(2 * half + 2));
  // Cap around b from heading - 90 to heading + 90 degrees, then around a: the offsets
  // are the unit directions of pi i / half rotated by the heading (one table per size,
  // no sine or cosine per vertex). Rounding moves a vertex off the arc by ~1e-16 r, far
  // inside the CCR's margin (planner.h).
  const std::vector<Vec2>& unit = half_circle(half);
  const Vec2 along = d / len;                    // heading direction
  const Vec2 right(along.y(), -along.x());       // heading - 90 degrees
  const auto rotated = [&](const Vec2& u) -> Vec2 { return u.x() * right + u.y() * along; };
  for (int i = 0; i <= half; ++i) ring.push_back(b + r * rotated(unit[static_cast<std::size_t>(i)]));
  for (int i = 0; i <= half; ++i) ring.push_back(a - r * rotated(unit[static_cast<std::size_t>(i)]));
  return ring;
}

}  // namespace surecover
