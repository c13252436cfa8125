// Purpose: plain polygon types of the planner's public API (no Boost.Geometry in headers).
// Rings are open (the first point is not repeated at the end). Orientation of the planner's
// own output: outer rings counter-clockwise, holes clockwise, so the interior is on the left
// of every directed edge.
#pragma once

#include "planner/geometry/vec2.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace surecover {

using Ring = std::vector<Vec2>;

struct Polygon {
  Ring outer;
  std::vector<Ring> holes;
};

using MultiPolygon = std::vector<Polygon>;

// Signed area of a ring: > 0 for counter-clockwise.
double signed_area(const Ring& ring);
// Area of a polygon (outer minus holes), whatever the rings' orientation.
double area(const Polygon& polygon);
double area(const MultiPolygon& polygons);

// Thrown for geometry that the planner cannot work with (invalid map, empty C, ...).
// what() is one line that says what is wrong, without a file name (readers add it).
class GeometryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace surecover
