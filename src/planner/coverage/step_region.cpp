// Purpose: stadia and step regions prepared for row queries (the queries themselves are
// inline in step_region.h), point tests and bounds.
#include "planner/coverage/step_region.h"

#include <algorithm>
#include <cmath>

namespace surecover {

StadiumRows::StadiumRows(const Vec2& a, const Vec2& b, double r)
    : a_(a), b_(b), r_(r), y_min_(std::min(a.y(), b.y()) - r), y_max_(std::max(a.y(), b.y()) + r) {
  const Vec2 d = b - a;
  const double len = d.norm();
  // The long sides a +- r n -> b +- r n only: the short sides through a and b are diameters
  // of the end disks, inside them on every row that meets them. Horizontal sides are left
  // out too: their end points are on the disks.
  if (len > 0.0) {
    const Vec2 n = left_normal(d) / len;
    const Vec2 ends[2][2] = {{a - r * n, b - r * n}, {b + r * n, a + r * n}};
    for (const auto& [u, v] : ends) {
      if (u.y() == v.y()) continue;
      side_[sides_++] = {std::min(u.y(), v.y()), std::max(u.y(), v.y()), u, (v.x() - u.x()) / (v.y() - u.y())};
    }
  }
}

StepRegion::StepRegion(const Vec2& p_, const Vec2& q_, const Vec2& p2_, const Vec2& q2_, double rho_)
    : p(p_), q(q_), p2(p2_), q2(q2_), rho(rho_),
      stadia_{{p_, q2_, rho_}, {q_, p2_, rho_}, {p_, p2_, rho_}, {q_, q2_, rho_}} {
  const std::pair<Vec2, Vec2> ends[4] = {{p, q2}, {q, p2}, {p, p2}, {q, q2}};
  for (int i = 0; i < 4; ++i) {
    const auto& [a, b] = ends[i];
    Axis& axis = axes_[i];
    axis.a = a;
    const double dy = b.y() - a.y();
    axis.horizontal = dy == 0.0;
    axis.k = axis.horizontal ? 0.0 : (b.x() - a.x()) / dy;
    axis.reach = rho * std::sqrt(1.0 + axis.k * axis.k);
    axis.y_lo = std::min(a.y(), b.y());
    axis.y_hi = std::max(a.y(), b.y());
    axis.x_lo = std::min(a.x(), b.x());
    axis.x_hi = std::max(a.x(), b.x());
  }
}

bool StepRegion::contains(const Vec2& x) const {
  return distance_to_segment(x, p, q2) <= rho && distance_to_segment(x, q, p2) <= rho &&
         distance_to_segment(x, p, p2) <= rho && distance_to_segment(x, q, q2) <= rho;
}

std::pair<Vec2, Vec2> StepRegion::bounds() const {
  const Vec2 r(rho, rho);
  const Vec2 lo = (p.cwiseMin(q2) - r).cwiseMax(q.cwiseMin(p2) - r);
  const Vec2 hi = (p.cwiseMax(q2) + r).cwiseMin(q.cwiseMax(p2) + r);
  return {lo, hi};
}

double arc_step_radius(double rho, double source_chord, bool source_on_arc, double landing_chord,
                       bool landing_on_arc) {
  const auto sagitta = [rho](double chord) {
    const double half = std::min(0.5 * chord, rho);
    return rho - std::sqrt(rho * rho - half * half);
  };
  return rho - std::max(source_on_arc ? sagitta(source_chord) : 0.0, landing_on_arc ? sagitta(landing_chord) : 0.0);
}

}  // namespace surecover
