// Purpose: the exact (analytic) Theorem-1 region of one step, for fast point and row
// queries without building a polygon.
#pragma once

#include "planner/geometry/vec2.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

namespace surecover {

// Stad(a, b, r) prepared for row queries: the end disks, and the rectangle's long sides
// that are not horizontal with their slopes (dx/dy), so a row costs no division, and a row
// crossing both long sides no square root.
class StadiumRows {
 public:
  StadiumRows(const Vec2& a, const Vec2& b, double r);
  // The x-interval of the stadium on the line at height y, or nullopt.
  std::optional<std::pair<double, double>> row(double y) const;

 private:
  struct Side {
    double y_min, y_max;  // the side's extent in y
    Vec2 start;           // one end
    double slope;         // dx / dy
  };
  Vec2 a_, b_;
  double r_;
  double y_min_, y_max_;  // the stadium's extent in y
  int sides_ = 0;
  Side side_[2];
};

// The radius (metres) for the Theorem-1 region of the chords of a step whose source or
// landing states are sub-arcs of arcs of dC (radius rho): a state on a sub-arc lies within
// the sagitta of its chord, so a path between arc states lies within the larger sagitta of
// a path between chord points, and the chords' region with rho less that sagitta holds.
// Chord lengths in metres; a side not on an arc contributes nothing.
double arc_step_radius(double rho, double source_chord, bool source_on_arc, double landing_chord,
                       bool landing_on_arc);

// The points within rho of all four corner segments [p, q2], [q, p2], [p, p2], [q, q2] of
// a step from [p, q] to [p2, q2] (Theorem 1 with the labelling-proof extra stadia).
class StepRegion {
 public:
  StepRegion(const Vec2& p, const Vec2& q, const Vec2& p2, const Vec2& q2, double rho);

  bool contains(const Vec2& x) const;
  // The x-interval of the region on the horizontal line at height y (it is convex), or
  // nullopt when the line misses it.
  std::optional<std::pair<double, double>> row(double y) const;
  // row(y) in two halves: the interval of Stad(p, q2) n Stad(q, p2) on that line (a superset
  // of the region's, or nullopt), then the region's from it; row(y) is
  // refine_row(y, *row_superset(y)), to the bit. A row whose superset holds nothing to count
  // costs half.
  std::optional<std::pair<double, double>> row_superset(double y) const;
  std::optional<std::pair<double, double>> refine_row(double y, std::pair<double, double> superset) const;
  // A superset of the region's x-extent between heights y_lo <= y_hi, or nullopt when the
  // region misses that band: each stadium's extent over the band (exact up to where its
  // axis ends), intersected (the region lies in all four stadia).
  std::optional<std::pair<double, double>> band_extent(double y_lo, double y_hi) const;
  // band_extent in two halves, as row_superset and refine_row: the extent of the axes of
  // Stad(p, q2) and Stad(q, p2), then band_extent from it, to the bit.
  std::optional<std::pair<double, double>> band_extent_superset(double y_lo, double y_hi) const;
  std::optional<std::pair<double, double>> refine_band_extent(double y_lo, double y_hi,
                                                              std::pair<double, double> superset) const;
  // Bounding box (lo, hi) of the region's superset Stad(p, q2) n Stad(q, p2).
  std::pair<Vec2, Vec2> bounds() const;

  const Vec2 p, q, p2, q2;  // the step's corners (read-only: the stadia are derived)
  const double rho;

 private:
  // A corner segment's axis as band_extent needs it, worked out once per region.
  struct Axis {
    Vec2 a;                // one end (the other is b)
    bool horizontal;       // b.y == a.y
    double k;              // dx / dy (not horizontal)
    double reach;          // rho sqrt(1 + k^2): the stadium's half width along a row
    double y_lo, y_hi;     // the axis's extent in y
    double x_lo, x_hi;     // ... and in x
  };
  // The interval on the line at y of `interval` and stadia [first, last), or nullopt.
  std::optional<std::pair<double, double>> intersect_rows(double y, std::pair<double, double> interval, int first,
                                                          int last) const;
  // The same for band extents over axes [first, last).
  std::optional<std::pair<double, double>> intersect_extents(double y_lo, double y_hi, std::pair<double, double> interval,
                                                             int first, int last) const;
  StadiumRows stadia_[4];  // Stad(p, q2), Stad(q, p2), Stad(p, p2), Stad(q, q2)
  Axis axes_[4];
};

// The row and band queries are defined here, so that the coverage grid's loops, which ask
// them for every row or band of every region, inline them (open at 1 degree: 1.9 % fewer
// instructions than calls into step_region.cpp).

inline std::optional<std::pair<double, double>> StadiumRows::row(double y) const {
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

inline std::optional<std::pair<double, double>> StepRegion::row(double y) const {
  const auto wide = row_superset(y);
  if (!wide) return std::nullopt;
  return refine_row(y, *wide);
}

inline std::optional<std::pair<double, double>> StepRegion::row_superset(double y) const {
  return intersect_rows(y, {-INFINITY, INFINITY}, 0, 2);
}

inline std::optional<std::pair<double, double>> StepRegion::refine_row(double y,
                                                                        std::pair<double, double> superset) const {
  return intersect_rows(y, superset, 2, 4);
}

inline std::optional<std::pair<double, double>> StepRegion::intersect_rows(double y, std::pair<double, double> interval,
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

inline std::optional<std::pair<double, double>> StepRegion::band_extent(double y_lo, double y_hi) const {
  const auto wide = band_extent_superset(y_lo, y_hi);
  if (!wide) return std::nullopt;
  return refine_band_extent(y_lo, y_hi, *wide);
}

inline std::optional<std::pair<double, double>> StepRegion::band_extent_superset(double y_lo, double y_hi) const {
  return intersect_extents(y_lo, y_hi, {-INFINITY, INFINITY}, 0, 2);
}

inline std::optional<std::pair<double, double>> StepRegion::refine_band_extent(double y_lo, double y_hi,
                                                                        std::pair<double, double> superset) const {
  return intersect_extents(y_lo, y_hi, superset, 2, 4);
}

inline std::optional<std::pair<double, double>> StepRegion::intersect_extents(double y_lo, double y_hi,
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

}  // namespace surecover
