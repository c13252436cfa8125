// Purpose: the boundary of one grid component traced along cell edges into a polygon with
// holes, in grid units (integer coordinates, cells).
#pragma once

#include "io/grid_components.h"
#include "planner/geometry/polygon.h"

namespace surecover::io {

// Traces component `id` of `components` (labels of a width x height grid). Rings are open,
// hold only corner vertices, and have the component on their left: the outer ring
// counter-clockwise, holes clockwise. Where two cells of the component touch only at a
// corner (a diagonal pinch, the other two cells not in it), the boundary turns towards the
// obstacle cell it is following, so each ring stays with one 4-connected piece of the
// complement: the corner becomes a point where two different rings touch, never a ring
// touching itself (OGC and Boost.Geometry accept the former, not the latter). Since the
// component is 4-connected the interior stays connected, and the polygon is valid.
Polygon trace_component(const GridComponents& components, int width, int height, int id);

}  // namespace surecover::io
