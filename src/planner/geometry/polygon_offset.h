// Purpose: a polygon grown or shrunk by a distance (its Minkowski sum with a disk, or the
// points farther than the distance from its outside), with round joins.
#pragma once

#include "planner/geometry/polygon.h"

namespace surecover {

// `polygon` (valid, any ring orientation) offset by `distance` metres: > 0 grows it, < 0
// shrinks it; the result may fall apart into several polygons, or vanish. Straight sides
// lie exactly `distance` from the input's edges; round joins are chords of the exact
// circles with their vertices on the circles, so they lie inside them by at most
// `chord_error` metres (> 0; at most a quarter of |distance| is used). Coordinates are
// rounded to about 1e-15 of the polygon's extent. Outer rings counter-clockwise, holes
// clockwise, valid for Boost.Geometry. By Clipper: much faster than Boost.Geometry's
// buffer on traced grid maps (thousands of short edges).
MultiPolygon offset_polygon(const Polygon& polygon, double distance, double chord_error);

}  // namespace surecover
