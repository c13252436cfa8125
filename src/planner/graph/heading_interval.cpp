// Purpose: angular interval arithmetic for edge headings.
#include "planner/graph/heading_interval.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace surecover {

std::optional<AngleInterval> directions_to(const Vec2& x, const Vec2& a, const Vec2& b) {
  const Vec2 da = a - x;
  const Vec2 db = b - x;
  const double c = cross(da, db);
  if (!(c > 0.0)) return std::nullopt;
  return AngleInterval{angle_of(da), std::atan2(c, da.dot(db))};
}

std::optional<AngleInterval> intersect(const AngleInterval& i, const AngleInterval& j) {
  // Express j's start relative to i's start in (-pi, pi].
  const double shift = wrap_angle(j.low - i.low);
  const double lo = std::max(0.0, shift);
  const double hi = std::min(i.width, shift + j.width);
  if (hi < lo) return std::nullopt;
  return AngleInterval{i.low + lo, hi - lo};
}

std::optional<AngleInterval> landing_actions(const Vec2& p, const Vec2& q, const Vec2& a,
                                             const Vec2& b, double inward_angle, double theta_max,
                                             double margin) {
  const auto from_q = directions_to(q, a, b);  // u - theta_max must lie here
  if (!from_q) return std::nullopt;
  const auto from_p = directions_to(p, a, b);  // u + theta_max must lie here
  if (!from_p) return std::nullopt;
  auto u = intersect({from_q->low + theta_max, from_q->width},
                     {from_p->low - theta_max, from_p->width});
  if (!u) return std::nullopt;
  // Both extremal headings into C: u in (angle(inward) - pi/2 + theta, ... + pi/2 - theta).
  const double into = std::numbers::pi - 2.0 * (theta_max + margin);
  if (into <= 0.0) return std::nullopt;
  return intersect(*u, {inward_angle - std::numbers::pi / 2 + theta_max + margin, into});
}

}  // namespace surecover
