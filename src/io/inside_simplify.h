// Purpose: simplification of a polygon that never adds area: every point of the result lies
// in the input, and the removed points lie near the input's boundary.
#pragma once

#include "planner/geometry/polygon.h"

namespace surecover::io {

struct InsideSimplification {
  Polygon polygon;           // valid (Boost.Geometry is_valid), outer CCW, holes CW
  double area_removed = 0.0; // input area minus result area (>= 0)
  int pieces_dropped = 0;    // pieces cut off from the largest one and dropped
  double dropped_area = 0.0; // their area (part of area_removed)
};

// `polygon` must be valid with its outer ring counter-clockwise and holes clockwise (free
// space on the left of every ring, as trace_component gives). Each ring is simplified by
// Douglas-Peucker made one-sided: a chord is accepted only when every vertex it skips lies
// within `tolerance` of it and on its obstacle side, so chords run through free space and
// cut off free area only (holes can only grow, the outer ring only shrink). The rings are
// then put together again with Boost.Geometry (intersection with the input as a safety
// net, which also settles chords crossing other rings), and a ring whose simplification is
// not simple is kept as it was. Every removed point lies within `tolerance` of the input's
// boundary, except pieces cut off through passages narrower than about 2 * tolerance, which
// are dropped (pieces_dropped, dropped_area). tolerance <= 0 returns the input unchanged.
InsideSimplification simplify_inside(const Polygon& polygon, double tolerance);

}  // namespace surecover::io
