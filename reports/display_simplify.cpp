// Purpose: display simplification by Boost.Geometry (Douglas-Peucker on each ring).
#include "reports/display_simplify.h"

#include <boost/geometry/algorithms/simplify.hpp>
#include <boost/geometry/geometries/linestring.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/strategies/agnostic/simplify_douglas_peucker.hpp>
#include <boost/geometry/strategies/cartesian/distance_projected_point.hpp>

#include <cmath>

namespace surecover::reports {
namespace {

namespace bg = boost::geometry;
using BPoint = bg::model::d2::point_xy<double>;
using BLine = bg::model::linestring<BPoint>;

// A ring as a closed line (first point repeated): simplify keeps both ends, so the ring
// stays closed and its first point stays put.
Ring simplified(const Ring& ring, double tolerance) {
  BLine line;
  line.reserve(ring.size() + 1);
  for (const Vec2& p : ring) line.emplace_back(p.x(), p.y());
  line.emplace_back(ring.front().x(), ring.front().y());
  BLine out;
  bg::simplify(line, out, tolerance);
  Ring result;
  for (std::size_t i = 0; i + 1 < out.size(); ++i) result.emplace_back(out[i].x(), out[i].y());
  return result;
}

}  // namespace

std::vector<Ring> display_rings(const MultiPolygon& region, double tolerance) {
  std::vector<Ring> rings;
  const auto add = [&](const Ring& ring) {
    if (ring.size() < 3) return;
    Ring r = simplified(ring, tolerance);
    if (r.size() >= 3 && std::fabs(signed_area(r)) >= tolerance * tolerance) rings.push_back(std::move(r));
  };
  for (const Polygon& p : region) {
    add(p.outer);
    for (const Ring& h : p.holes) add(h);
  }
  return rings;
}

}  // namespace surecover::reports
