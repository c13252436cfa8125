// Purpose: gained and lost regions by Boost.Geometry set difference.
#include "reports/area_change.h"

#include <boost/geometry/algorithms/area.hpp>
#include <boost/geometry/algorithms/correct.hpp>
#include <boost/geometry/algorithms/difference.hpp>
#include <boost/geometry/algorithms/is_valid.hpp>
#include <boost/geometry/geometries/multi_polygon.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>

#include <string>

namespace surecover::reports {
namespace {

namespace bg = boost::geometry;
using BPoint = bg::model::d2::point_xy<double>;
using BPolygon = bg::model::polygon<BPoint, /*ClockWise=*/false, /*Closed=*/true>;
using BMulti = bg::model::multi_polygon<BPolygon>;

void append_ring(const Ring& ring, BPolygon::ring_type& out) {
  for (const Vec2& p : ring) out.emplace_back(p.x(), p.y());
  if (!ring.empty()) out.emplace_back(ring.front().x(), ring.front().y());
}

BMulti to_boost(const MultiPolygon& region, const char* which) {
  BMulti out;
  for (const Polygon& p : region) {
    BPolygon b;
    append_ring(p.outer, b.outer());
    for (const Ring& h : p.holes) {
      b.inners().emplace_back();
      append_ring(h, b.inners().back());
    }
    out.push_back(std::move(b));
  }
  bg::correct(out);
  std::string reason;
  if (!bg::is_valid(out, reason)) throw GeometryError(std::string(which) + " region is not valid: " + reason);
  return out;
}

Ring from_ring(const BPolygon::ring_type& ring) {
  Ring out;
  for (std::size_t i = 0; i + 1 < ring.size(); ++i) out.emplace_back(ring[i].x(), ring[i].y());
  return out;
}

MultiPolygon from_boost(const BMulti& region) {
  MultiPolygon out;
  for (const BPolygon& b : region) {
    Polygon p;
    p.outer = from_ring(b.outer());
    for (const auto& h : b.inners()) p.holes.push_back(from_ring(h));
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace

AreaChange area_change(const MultiPolygon& old_region, const MultiPolygon& new_region) {
  const BMulti a = to_boost(old_region, "old");
  const BMulti b = to_boost(new_region, "new");
  BMulti gained, lost;
  bg::difference(b, a, gained);
  bg::difference(a, b, lost);
  AreaChange c;
  c.gained_area = bg::area(gained);
  c.lost_area = bg::area(lost);
  c.gained = from_boost(gained);
  c.lost = from_boost(lost);
  return c;
}

}  // namespace surecover::reports
