// Purpose: analytic rows of stadia and of their intersection.
#include "planner/coverage/step_region.h"

#include <algorithm>
#include <cmath>

namespace surecover {

StadiumRows::StadiumRows(const Vec2& a, const Vec2& b, double r)
    : a_(a), b_(b), r_(r), y_min_(std::min(a.y(), b.y()) - r), y_max_(std::max(a.y(), b.y()) + r) {
  const Vec2 d = b - a;
  const double len = d.norm();
  if (len > 0.0) {
    const Vec2 n = left_normal(d) / len;
    const Vec2 corners[4] = {a - r * n, b - r * n, b + r * n, a + r * n};
    for (int i = 0; i < 4; ++i) {
      const Vec2& u = corners[i];
      const Vec2& v = corners[(i + 1) % 4];
      if (u.y() == v.y()) continue;  // horizontal: its end points are on the neighbours
      side_[sides_++] = {std::min(u.y(), v.y()), std::max(u.y(), v.y()), u, (v.x() - u.x()) / (v.y() - u.y())};
    }
  }
}

std::optional<std::pair<double, double>> StadiumRows::row(double y) const {
  if (y < y_min_ || y > y_max_) return std::nullopt;
  double lo = INFINITY;
  double hi = -INFINITY;
  for (const Vec2* c : {&a_, &b_}) {  // the end disks
    const double dy = y - c->y();
    if (std::abs(dy) > r_) continue;
    const double w = std::sqrt(r_ * r_ - dy * dy);
    lo = std::min(lo, c->x() - w);
    hi = std::max(hi, c->x() + w);
  }
  for (int i = 0; i < sides_; ++i) {  // the rectangle a +- r n, b +- r n
    const Side& s = side_[i];
    if (y < s.y_min || y > s.y_max) continue;
    const double x = s.start.x() + (y - s.start.y()) * s.slope;
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  if (!(lo <= hi)) return std::nullopt;
  return std::pair{lo, hi};
}

StepRegion::StepRegion(const Vec2& p_, const Vec2& q_, const Vec2& p2_, const Vec2& q2_, double rho_)
    : p(p_), q(q_), p2(p2_), q2(q2_), rho(rho_),
      stadia_{{p_, q2_, rho_}, {q_, p2_, rho_}, {p_, p2_, rho_}, {q_, q2_, rho_}} {}

bool StepRegion::contains(const Vec2& x) const {
  return distance_to_segment(x, p, q2) <= rho && distance_to_segment(x, q, p2) <= rho &&
         distance_to_segment(x, p, p2) <= rho && distance_to_segment(x, q, q2) <= rho;
}

std::optional<std::pair<double, double>> StepRegion::row(double y) const {
  double lo = -INFINITY;
  double hi = INFINITY;
  for (const StadiumRows& s : stadia_) {
    const auto r = s.row(y);
    if (!r) return std::nullopt;
    lo = std::max(lo, r->first);
    hi = std::min(hi, r->second);
    if (lo > hi) return std::nullopt;
  }
  return std::pair{lo, hi};
}

std::optional<std::pair<double, double>> StepRegion::band_extent(double y_lo, double y_hi) const {
  double lo = -INFINITY;
  double hi = INFINITY;
  const double slab_lo = y_lo - rho;
  const double slab_hi = y_hi + rho;
  for (const auto& [a, b] : {std::pair{p, q2}, std::pair{q, p2}, std::pair{p, p2}, std::pair{q, q2}}) {
    // The axis a + t (b - a), t in [0, 1], clipped to slab_lo <= y <= slab_hi.
    double t0 = 0.0, t1 = 1.0;
    const double dy = b.y() - a.y();
    if (dy == 0.0) {
      if (a.y() < slab_lo || a.y() > slab_hi) return std::nullopt;
    } else {
      const double ta = (slab_lo - a.y()) / dy;
      const double tb = (slab_hi - a.y()) / dy;
      t0 = std::max(t0, std::min(ta, tb));
      t1 = std::min(t1, std::max(ta, tb));
      if (t0 > t1) return std::nullopt;
    }
    const double x0 = a.x() + t0 * (b.x() - a.x());
    const double x1 = a.x() + t1 * (b.x() - a.x());
    lo = std::max(lo, std::min(x0, x1) - rho);
    hi = std::min(hi, std::max(x0, x1) + rho);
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
