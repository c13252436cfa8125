// Purpose: conversions between plain polygons and Boost.Geometry models.
#include "planner/geometry/boost_geometry.h"

namespace surecover::bgx {

Ring to_ring(const surecover::Ring& ring) {
  Ring out;
  out.reserve(ring.size() + 1);
  for (const Vec2& v : ring) out.push_back(to_point(v));
  if (!ring.empty()) out.push_back(to_point(ring.front()));
  return out;
}

surecover::Ring from_ring(const Ring& ring) {
  surecover::Ring out;
  if (ring.empty()) return out;
  out.reserve(ring.size());
  const std::size_t n = ring.size() - 1;  // drop the closing point
  for (std::size_t i = 0; i < n; ++i) out.push_back(to_vec(ring[i]));
  return out;
}

Polygon to_boost(const surecover::Polygon& polygon) {
  Polygon out;
  out.outer() = to_ring(polygon.outer);
  for (const surecover::Ring& hole : polygon.holes) out.inners().push_back(to_ring(hole));
  return out;
}

MultiPolygon to_boost(const surecover::MultiPolygon& polygons) {
  MultiPolygon out;
  out.reserve(polygons.size());
  for (const auto& p : polygons) out.push_back(to_boost(p));
  return out;
}

surecover::Polygon from_boost(const Polygon& polygon) {
  surecover::Polygon out;
  out.outer = from_ring(polygon.outer());
  for (const Ring& hole : polygon.inners()) out.holes.push_back(from_ring(hole));
  return out;
}

surecover::MultiPolygon from_boost(const MultiPolygon& polygons) {
  surecover::MultiPolygon out;
  out.reserve(polygons.size());
  for (const auto& p : polygons) out.push_back(from_boost(p));
  return out;
}

}  // namespace surecover::bgx
