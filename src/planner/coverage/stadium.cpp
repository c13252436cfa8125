// Purpose: inscribed polygons of stadia.
#include "planner/coverage/stadium.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace surecover {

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
  const double heading = angle_of(d);
  const int half = n / 2;  // steps per semicircle; both ends of each cap are vertices
  ring.reserve(static_cast<std::size_t>(2 * half + 2));
  // Cap around b from heading - 90 to heading + 90 degrees, then around a.
  for (int i = 0; i <= half; ++i)
    ring.push_back(b + r * direction(heading - std::numbers::pi / 2 + std::numbers::pi * i / half));
  for (int i = 0; i <= half; ++i)
    ring.push_back(a + r * direction(heading + std::numbers::pi / 2 + std::numbers::pi * i / half));
  return ring;
}

}  // namespace surecover
