// Purpose: where two certainly covered regions differ: the area a new result gained (new
// minus old) and lost (old minus new), with the regions themselves for a picture. The one
// file of reports/ that includes Boost.Geometry (expensive to compile).
#pragma once

#include "planner/geometry/polygon.h"

namespace surecover::reports {

struct AreaChange {
  MultiPolygon gained;   // in the new region, not in the old
  MultiPolygon lost;     // in the old region, not in the new
  double gained_area = 0.0;  // m^2
  double lost_area = 0.0;    // m^2
};

// Set differences of two regions (as read from ccr.wkt: outer rings counter-clockwise,
// holes clockwise; orientation is corrected either way). Throws GeometryError when a
// region is not a valid multi-polygon.
AreaChange area_change(const MultiPolygon& old_region, const MultiPolygon& new_region);

}  // namespace surecover::reports
