// Purpose: analytic rows of stadia and of their intersection.
#include "planner/coverage/step_region.h"

#include <algorithm>
#include <cmath>

namespace surecover {

std::optional<std::pair<double, double>> stadium_row(const Vec2& a, const Vec2& b, double r, double y) {
  double lo = INFINITY;
  double hi = -INFINITY;
  for (const Vec2& c : {a, b}) {  // the end disks
    const double dy = y - c.y();
    if (std::abs(dy) > r) continue;
    const double w = std::sqrt(r * r - dy * dy);
    lo = std::min(lo, c.x() - w);
    hi = std::max(hi, c.x() + w);
  }
  const Vec2 d = b - a;
  const double len = d.norm();
  if (len > 0.0) {  // the rectangle a +- r n, b +- r n: clip the line against it
    const Vec2 n = left_normal(d) / len;
    const Vec2 corners[4] = {a - r * n, b - r * n, b + r * n, a + r * n};
    for (int i = 0; i < 4; ++i) {
      const Vec2& u = corners[i];
      const Vec2& v = corners[(i + 1) % 4];
      if ((u.y() - y) * (v.y() - y) > 0.0 || u.y() == v.y()) continue;
      const double x = u.x() + (y - u.y()) / (v.y() - u.y()) * (v.x() - u.x());
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  }
  if (!(lo <= hi)) return std::nullopt;
  return std::pair{lo, hi};
}

bool StepRegion::contains(const Vec2& x) const {
  return distance_to_segment(x, p, q2) <= rho && distance_to_segment(x, q, p2) <= rho &&
         distance_to_segment(x, p, p2) <= rho && distance_to_segment(x, q, q2) <= rho;
}

std::optional<std::pair<double, double>> StepRegion::row(double y) const {
  double lo = -INFINITY;
  double hi = INFINITY;
  for (const auto& [a, b] : {std::pair{p, q2}, std::pair{q, p2}, std::pair{p, p2}, std::pair{q, q2}}) {
    const auto r = stadium_row(a, b, rho, y);
    if (!r) return std::nullopt;
    lo = std::max(lo, r->first);
    hi = std::min(hi, r->second);
    if (lo > hi) return std::nullopt;
  }
  return std::pair{lo, hi};
}

std::pair<Vec2, Vec2> StepRegion::bounds() const {
  const Vec2 r(rho, rho);
  const Vec2 lo = (p.cwiseMin(q2) - r).cwiseMax(q.cwiseMin(p2) - r);
  const Vec2 hi = (p.cwiseMax(q2) + r).cwiseMin(q.cwiseMax(p2) + r);
  return {lo, hi};
}

}  // namespace surecover
