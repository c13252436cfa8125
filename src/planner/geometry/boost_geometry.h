// Purpose: private bridge between the planner's plain polygons and Boost.Geometry models.
// Include only from .cpp files: Boost.Geometry headers are expensive to compile.
#pragma once

#include "planner/geometry/polygon.h"

#include <boost/geometry/geometries/box.hpp>
#include <boost/geometry/geometries/multi_polygon.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <boost/geometry/geometries/segment.hpp>

namespace surecover::bgx {

namespace bg = boost::geometry;

using Point = bg::model::d2::point_xy<double>;
// Counter-clockwise outer rings, clockwise holes, closed (first point repeated): the same
// orientation as the planner's own output, and the closure every Boost algorithm accepts.
using Polygon = bg::model::polygon<Point, /*ClockWise=*/false, /*Closed=*/true>;
using MultiPolygon = bg::model::multi_polygon<Polygon>;
using Ring = Polygon::ring_type;
using Box = bg::model::box<Point>;
using Segment = bg::model::segment<Point>;

inline Point to_point(const Vec2& v) { return {v.x(), v.y()}; }
inline Vec2 to_vec(const Point& p) { return {p.x(), p.y()}; }

// Plain ring (open) -> closed Boost ring, keeping the point order.
Ring to_ring(const surecover::Ring& ring);
// Closed Boost ring -> open plain ring.
surecover::Ring from_ring(const Ring& ring);

Polygon to_boost(const surecover::Polygon& polygon);
MultiPolygon to_boost(const surecover::MultiPolygon& polygons);
surecover::Polygon from_boost(const Polygon& polygon);
surecover::MultiPolygon from_boost(const MultiPolygon& polygons);

}  // namespace surecover::bgx
