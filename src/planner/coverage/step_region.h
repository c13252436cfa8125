// Purpose: the exact (analytic) Theorem-1 region of one step, for fast point and row
// queries without building a polygon.
#pragma once

#include "planner/geometry/vec2.h"

#include <optional>
#include <utility>

namespace surecover {

// Stad(a, b, r) prepared for row queries: the end disks, and the rectangle's long sides
// that are not horizontal with their slopes (dx/dy), so a row costs no division, and a row
// crossing both long sides no square root.
class StadiumRows {
 public:
  StadiumRows(const Vec2& a, const Vec2& b, double r);
  // The x-interval of the stadium on the line at height y, or nullopt. Inlined into
  // StepRegion's row queries (step_region.cpp), the only callers.
  inline std::optional<std::pair<double, double>> row(double y) const;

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

}  // namespace surecover
