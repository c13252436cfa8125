// Purpose: a union that grows by new regions over time and tells its area after each
// growth, kept as Clipper's integer paths in one fixed frame: no conversion back to
// polygons (nor validity pass) unless the region itself is asked for.
#pragma once

#include "planner/geometry/polygon.h"

#include <memory>
#include <vector>

namespace surecover {

class GrowingUnion {
 public:
  // The frame: integers of about 1e-15 of the box [lo, hi] (metres), the box every ring
  // added must lie in (as clipper_paths.h's frame_for; the only rounding is there).
  GrowingUnion(const Vec2& lo, const Vec2& hi);
  ~GrowingUnion();
  GrowingUnion(GrowingUnion&&) noexcept;
  GrowingUnion& operator=(GrowingUnion&&) noexcept;

  // Unions `rings` (simple rings without holes, either orientation) into the region, in
  // one Clipper union with what it holds.
  void add(const std::vector<Ring>& rings);
  // m^2 of the region as held (the integer paths' signed areas summed), exact but for the
  // rounding into the frame.
  double area() const { return area_; }
  // The region as polygons (outer rings counter-clockwise, holes clockwise, valid for
  // Boost.Geometry): one more Clipper pass, as union_all ends.
  MultiPolygon region() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double area_ = 0.0;
};

}  // namespace surecover
