// Purpose: the intersection of polygons with every vertex kept where it was: on Clipper's
// integer grid of about 1e-15 of the extent, so walls that survive the intersection stay
// on their lines (Boost.Geometry's overlay rescales to a coarser grid and moves them by up
// to about 1e-7 of the extent).
#pragma once

#include "planner/geometry/polygon.h"

namespace surecover {

// a n b (any ring orientation; non-zero fill). Outer rings counter-clockwise, holes
// clockwise, islands in holes as polygons of their own; valid for Boost.Geometry (rings
// that would touch themselves are split).
MultiPolygon intersect_polygons(const Polygon& a, const MultiPolygon& b);

}  // namespace surecover
