// Purpose: simplification of a polygon that never adds area: every point of the result lies
// in the input, and the removed points lie near the input's boundary.
#pragma once

#include "planner/geometry/polygon.h"

#include <functional>

namespace surecover::io {

struct InsideSimplification {
  Polygon polygon;           // valid (Boost.Geometry is_valid), outer CCW, holes CW
  double area_removed = 0.0; // input area minus result area (>= 0)
  int pieces_dropped = 0;    // pieces cut off from the largest one and dropped
  double dropped_area = 0.0; // their area (part of area_removed)
};

// `polygon` must be valid with its outer ring counter-clockwise and holes clockwise (free
// space on the left of every ring, as trace_component gives). Each ring gets straight walls
// (straighten_ring) where that gives up free space only, else is simplified by
// Douglas-Peucker made one-sided: a chord is accepted only when every vertex it skips lies
// within `tolerance` of it and on its obstacle side, so chords run through free space and
// cut off free area only (holes can only grow, the outer ring only shrink). The rings are
// then mapped by `place` (a similarity: grid cells to metres) and put together again with
// Boost.Geometry in the mapped coordinates, the ones the planner gets (intersection with
// the mapped input as a safety net, which also settles chords crossing other rings); a
// ring whose simplification is not simple is kept as it was. The one-sided tests run in
// the input's own coordinates (exact on a grid). Every removed point lies within
// `tolerance` of the input's boundary, except pieces cut off through passages narrower than
// about 2 * tolerance, which are dropped (pieces_dropped, dropped_area). tolerance <= 0
// returns the mapped input. Areas are in mapped units.
InsideSimplification simplify_inside(const Polygon& polygon, double tolerance,
                                     const std::function<Vec2(const Vec2&)>& place);
// The same in the input's coordinates.
InsideSimplification simplify_inside(const Polygon& polygon, double tolerance);

}  // namespace surecover::io
