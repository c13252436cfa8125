// Purpose: out-of-line helpers for Vec2.
#include "planner/geometry/vec2.h"

#include <algorithm>
#include <numbers>

namespace surecover {

double wrap_angle(double a) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  // fmod is exact and leaves |a| < 2 pi as it is: only larger angles need it (most callers
  // wrap differences of two wrapped angles).
  if (!(std::abs(a) < two_pi)) a = std::fmod(a, two_pi);
  if (a <= -std::numbers::pi) a += two_pi;
  if (a > std::numbers::pi) a -= two_pi;
  return a;
}

double distance_to_segment(const Vec2& x, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double len2 = d.squaredNorm();
  if (len2 == 0.0) return (x - a).norm();
  const double t = std::clamp((x - a).dot(d) / len2, 0.0, 1.0);
  return (x - (a + t * d)).norm();
}

}  // namespace surecover
