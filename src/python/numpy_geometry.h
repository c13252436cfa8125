// Purpose: the planner's geometry as numpy arrays and back: a point is a float64 array of
// shape (2,), a ring (n, 2) (open: the first vertex is not repeated), a polygon a list of
// rings (outer first, then holes), a segment [p, q] (2, 2). Metres throughout.
#pragma once

#include "planner/geometry/polygon.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>

namespace surecover::python {

pybind11::array_t<double> point_array(const Vec2& point);
pybind11::array_t<double> ring_array(const Ring& ring);
// [outer, hole, ...]
pybind11::list polygon_rings(const Polygon& polygon);
// [[outer, hole, ...], ...]
pybind11::list multipolygon_rings(const MultiPolygon& polygons);

// Anything numpy reads as an array of n rows of (x, y) (a list of pairs, an (n, 2) array).
// Throws pybind11::type_error "NAME: expected ..." for anything else.
Ring ring_from(pybind11::handle value, const std::string& name);
// A pair (x, y) of numbers. Throws pybind11::type_error naming `name` otherwise.
Vec2 point_from(pybind11::handle value, const std::string& name);

}  // namespace surecover::python
