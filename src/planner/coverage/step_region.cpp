// Purpose: analytic rows of stadia and of their intersection.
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

[[gnu::always_inline]] inline std::optional<std::pair<double, double>> StadiumRows::row(double y) const {
  if (y < y_min_ || y > y_max_) return std::nullopt;
  // A row that meets both long sides meets the stadium's boundary there and nowhere else
  // (it is convex): the end disks lie between.
  if (sides_ == 2 && y >= side_[0].y_min && y <= side_[0].y_max && y >= side_[1].y_min && y <= side_[1].y_max) {
    const double x0 = side_[0].start.x() + (y - side_[0].start.y()) * side_[0].slope;
    const double x1 = side_[1].start.x() + (y - side_[1].start.y()) * side_[1].slope;
    return std::pair{std::min(x0, x1), std::max(x0, x1)};
  }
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

std::optional<std::pair<double, double>> StepRegion::row(double y) const {
  const auto wide = row_superset(y);
  if (!wide) return std::nullopt;
  return refine_row(y, *wide);
}

std::optional<std::pair<double, double>> StepRegion::row_superset(double y) const {
  return intersect_rows(y, {-INFINITY, INFINITY}, 0, 2);
}

std::optional<std::pair<double, double>> StepRegion::refine_row(double y, std::pair<double, double> superset) const {
  return intersect_rows(y, superset, 2, 4);
}

std::optional<std::pair<double, double>> StepRegion::intersect_rows(double y, std::pair<double, double> interval,
                                                                    int first, int last) const {
  auto [lo, hi] = interval;
  for (int i = first; i < last; ++i) {
    const auto r = stadia_[i].row(y);
    if (!r) return std::nullopt;
    lo = std::max(lo, r->first);
    hi = std::min(hi, r->second);
    if (lo > hi) return std::nullopt;
  }
  return std::pair{lo, hi};
}

std::optional<std::pair<double, double>> StepRegion::band_extent(double y_lo, double y_hi) const {
  const auto wide = band_extent_superset(y_lo, y_hi);
  if (!wide) return std::nullopt;
  return refine_band_extent(y_lo, y_hi, *wide);
}

std::optional<std::pair<double, double>> StepRegion::band_extent_superset(double y_lo, double y_hi) const {
  return intersect_extents(y_lo, y_hi, {-INFINITY, INFINITY}, 0, 2);
}

std::optional<std::pair<double, double>> StepRegion::refine_band_extent(double y_lo, double y_hi,
                                                                        std::pair<double, double> superset) const {
  return intersect_extents(y_lo, y_hi, superset, 2, 4);
}

std::optional<std::pair<double, double>> StepRegion::intersect_extents(double y_lo, double y_hi,
                                                                       std::pair<double, double> interval, int first,
                                                                       int last) const {
  auto [lo, hi] = interval;
  for (int i = first; i < last; ++i) {
    const Axis& axis = axes_[i];
    const Vec2& a = axis.a;
    double left = 0.0, right = 0.0;
    if (axis.horizontal) {  // a horizontal axis: disks of radius <= rho around it
      if (a.y() < y_lo - rho || a.y() > y_hi + rho) return std::nullopt;
      left = axis.x_lo - rho;
      right = axis.x_hi + rho;
    } else {
      // The axis as x = X(y), its part within rho of the band: [ya, yb].
      const double k = axis.k;
      const auto X = [&](double y) { return a.x() + (y - a.y()) * k; };
      const double ya = std::max(axis.y_lo, y_lo - rho);
      const double yb = std::min(axis.y_hi, y_hi + rho);
      if (ya > yb) return std::nullopt;
      // A point of the axis at height y in the band reaches rho either way; one at
      // distance s above (below) the band reaches sqrt(rho^2 - s^2) into it, and over s the
      // farthest reach of X +- that is X(band edge) +- rho sqrt(1 + k^2) when the axis
      // leans that way (else the nearest such point, bounded by +- rho).
      const double g = axis.reach;
      left = INFINITY;
      right = -INFINITY;
      const double c0 = std::max(ya, y_lo), c1 = std::min(yb, y_hi);
      if (c0 <= c1) {  // the part inside the band
        left = std::min(X(c0), X(c1)) - rho;
        right = std::max(X(c0), X(c1)) + rho;
      }
      if (yb > y_hi) {  // the part above the band
        const double y = std::max(ya, y_hi);
        right = std::max(right, k > 0.0 ? X(y_hi) + g : X(y) + rho);
        left = std::min(left, k < 0.0 ? X(y_hi) - g : X(y) - rho);
      }
      if (ya < y_lo) {  // the part below the band
        const double y = std::min(yb, y_lo);
        right = std::max(right, k < 0.0 ? X(y_lo) + g : X(y) + rho);
        left = std::min(left, k > 0.0 ? X(y_lo) - g : X(y) - rho);
      }
    }
    lo = std::max(lo, left);
    hi = std::min(hi, right);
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

double arc_step_radius(double rho, double source_chord, bool source_on_arc, double landing_chord,
                       bool landing_on_arc) {
  const auto sagitta = [rho](double chord) {
    const double half = std::min(0.5 * chord, rho);
    return rho - std::sqrt(rho * rho - half * half);
  };
  return rho - std::max(source_on_arc ? sagitta(source_chord) : 0.0, landing_on_arc ? sagitta(landing_chord) : 0.0);
}

}  // namespace surecover
