// Purpose: one-sided Douglas-Peucker (Boost.Geometry's simplify with a point-segment
// distance strategy that refuses chords passing on the obstacle side of a vertex), then
// reassembly checked (or, where rings interfere, redone) with Boost.Geometry.
#include "io/inside_simplify.h"

#include "planner/coverage/region_union.h"
#include "planner/geometry/boost_geometry.h"

#include <boost/geometry/algorithms/area.hpp>
#include <boost/geometry/algorithms/correct.hpp>
#include <boost/geometry/algorithms/covered_by.hpp>
#include <boost/geometry/algorithms/difference.hpp>
#include <boost/geometry/algorithms/intersection.hpp>
#include <boost/geometry/algorithms/is_valid.hpp>
#include <boost/geometry/algorithms/simplify.hpp>
#include <boost/geometry/strategies/agnostic/simplify_douglas_peucker.hpp>
#include <boost/geometry/strategies/cartesian/distance_projected_point.hpp>

#include <algorithm>

namespace surecover::io {
namespace {

namespace bg = boost::geometry;

// Distance of a vertex to a chord for Douglas-Peucker: the ordinary distance when the vertex
// lies on the chord's right (the obstacle side: the ring has free space on its left) or on
// it, and more than any tolerance when it lies on the left, so such a chord is split there.
struct OneSidedDistance : bg::strategy::distance::projected_point<double> {
  static constexpr double kRefused = 1e12;  // larger than any tolerance in use

  template <typename P, typename PS>
  double apply(const P& p, const PS& a, const PS& b) const {
    const double d = bg::strategy::distance::projected_point<double>::apply(p, a, b);
    const double ux = bg::get<0>(b) - bg::get<0>(a), uy = bg::get<1>(b) - bg::get<1>(a);
    const double vx = bg::get<0>(p) - bg::get<0>(a), vy = bg::get<1>(p) - bg::get<1>(a);
    const double side = ux * vy - uy * vx;  // > 0: p on the left of a -> b
    return side > 0.0 ? kRefused + d : d;
  }
};

}  // namespace
}  // namespace surecover::io

namespace boost::geometry::strategy::distance::services {

template <>
struct tag<surecover::io::OneSidedDistance> {
  using type = strategy_tag_distance_point_segment;
};
template <typename P, typename PS>
struct return_type<surecover::io::OneSidedDistance, P, PS> {
  using type = double;
};
template <>
struct comparable_type<surecover::io::OneSidedDistance> {
  using type = surecover::io::OneSidedDistance;
};
template <>
struct get_comparable<surecover::io::OneSidedDistance> {
  static surecover::io::OneSidedDistance apply(const surecover::io::OneSidedDistance& s) { return s; }
};
template <typename P, typename PS>
struct result_from_distance<surecover::io::OneSidedDistance, P, PS> {
  template <typename T>
  static double apply(const surecover::io::OneSidedDistance&, const T& distance) { return distance; }
};

}  // namespace boost::geometry::strategy::distance::services

namespace surecover::io {
namespace {

using OneSidedDouglasPeucker = bg::strategy::simplify::douglas_peucker<bgx::Point, OneSidedDistance>;

double area_of(const bgx::MultiPolygon& m) { return bg::area(m); }

// The ring simplified, or the ring itself when the result is no longer a simple ring of the
// same orientation (tried at tolerance, tolerance / 2 and tolerance / 4).
bgx::Ring simplify_ring(const bgx::Ring& ring, double tolerance, bool hole) {
  for (double t = tolerance; t >= tolerance / 4.0; t /= 2.0) {
    bgx::Ring out;
    bg::simplify(ring, out, t, OneSidedDouglasPeucker());
    if (out.size() < 4) continue;
    bgx::Polygon check;
    check.outer() = out;
    if (hole) std::reverse(check.outer().begin(), check.outer().end());
    if (bg::area(check) > 0.0 && bg::is_valid(check)) return out;
  }
  return ring;
}

}  // namespace


InsideSimplification simplify_inside(const Polygon& polygon, double tolerance) {
  InsideSimplification result;
  result.polygon = polygon;
  if (!(tolerance > 0.0)) return result;
  const bgx::Polygon exact = bgx::to_boost(polygon);
  const double exact_area = bg::area(exact);

  bgx::Polygon simplified;
  simplified.outer() = simplify_ring(exact.outer(), tolerance, false);
  for (const bgx::Ring& hole : exact.inners()) simplified.inners().push_back(simplify_ring(hole, tolerance, true));

  // Usually the rings fit together and lie inside the input (checked: covered_by is far
  // cheaper than an intersection). Otherwise a chord crossed another ring or a grown hole
  // overlaps its neighbours: rebuild with set operations and clip to the input.
  if (bg::is_valid(simplified) && bg::covered_by(simplified, exact)) {
    result.polygon = bgx::from_boost(simplified);
    result.area_removed = std::max(0.0, exact_area - bg::area(simplified));
    return result;
  }
  bgx::Polygon outer_only;
  outer_only.outer() = simplified.outer();
  std::vector<MultiPolygon> holes;
  for (const bgx::Ring& h : simplified.inners()) {
    bgx::Polygon p;
    p.outer() = h;
    std::reverse(p.outer().begin(), p.outer().end());
    holes.push_back({bgx::from_boost(p)});
  }
  const bgx::MultiPolygon obstacles = bgx::to_boost(union_all(holes));
  bgx::MultiPolygon shrunk;
  bg::difference(outer_only, obstacles, shrunk);
  bgx::MultiPolygon pieces;
  bg::intersection(shrunk, exact, pieces);
  if (pieces.empty()) return result;  // nothing sensible left: keep the exact polygon
  std::size_t largest = 0;
  for (std::size_t i = 1; i < pieces.size(); ++i)
    if (bg::area(pieces[i]) > bg::area(pieces[largest])) largest = i;
  bgx::Polygon kept = pieces[largest];
  bg::correct(kept);
  if (!bg::is_valid(kept)) return result;  // keep the exact polygon
  result.polygon = bgx::from_boost(kept);
  result.pieces_dropped = static_cast<int>(pieces.size()) - 1;
  result.dropped_area = area_of(pieces) - bg::area(kept);
  result.area_removed = std::max(0.0, exact_area - bg::area(kept));
  return result;
}

}  // namespace surecover::io
