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

LandingActions::LandingActions(double inward_angle, double theta_max, double margin)
    : inward_angle_(inward_angle),
      theta_max_(theta_max),
      margin_(margin),
      cos_2theta_(std::cos(2.0 * theta_max)),
      sin_2theta_(std::sin(2.0 * theta_max)) {}

std::optional<AngleInterval> LandingActions::operator()(const Vec2& p, const Vec2& q, const Vec2& a,
                                                        const Vec2& b) const {
  // The same vectors as landing_actions': a - q, b - q from q, a - p, b - p from p.
  const Vec2 qa = a - q, qb = b - q, pa = a - p, pb = b - p;
  if (!(cross(qa, qb) > 0.0) || !(cross(pa, pb) > 0.0)) return std::nullopt;  // directions_to
  // q's cone turned by +theta runs from s1 = R(theta) qa to R(theta) qb, p's cone turned by
  // -theta from s2 = R(-theta) pa to R(-theta) pb, both narrower than pi; they meet iff s2
  // lies in the first or s1 in the second. Turning both by -theta: s1 -> qa, s2 -> P =
  // R(-2 theta) pa, p's end -> Q = R(-2 theta) pb; "d in [s, e]" is cross(s, d) >= 0 and
  // cross(d, e) >= 0. Each cross product is |x| |y| sin(angle); one below -kApart |x| |y|
  // puts the angle more than kApart radians past the bound, far beyond the rounding of
  // both this and intersect's angles (about 1e-15 radians), so the cones are apart and
  // intersect would say so too. Anything closer is left to the definition.
  constexpr double kApart = 1e-9;
  const Vec2 P(cos_2theta_ * pa.x() + sin_2theta_ * pa.y(), cos_2theta_ * pa.y() - sin_2theta_ * pa.x());
  const Vec2 Q(cos_2theta_ * pb.x() + sin_2theta_ * pb.y(), cos_2theta_ * pb.y() - sin_2theta_ * pb.x());
  // c < -kApart |x| |y|, squared (no square roots).
  const auto past = [](double c, const Vec2& x, const Vec2& y) {
    return c < 0.0 && c * c > kApart * kApart * x.squaredNorm() * y.squaredNorm();
  };
  const double a_p = cross(qa, P);
  const bool s2_outside = past(a_p, qa, P) || past(cross(P, qb), P, qb);
  const bool s1_outside = past(-a_p, qa, P) || past(cross(qa, Q), qa, Q);
  if (s2_outside && s1_outside) return std::nullopt;
  return landing_actions(p, q, a, b, inward_angle_, theta_max_, margin_);
}

}  // namespace surecover
