// Purpose: one-sided Douglas-Peucker (Boost.Geometry's simplify with a point-segment
// distance strategy that refuses chords passing on the obstacle side of a vertex), then
// reassembly checked (or, where rings interfere, redone) with Boost.Geometry.
#include "io/inside_simplify.h"

#include "io/wall_straightening.h"
#include "planner/coverage/region_union.h"
#include "planner/geometry/boost_geometry.h"

#include <boost/geometry/algorithms/area.hpp>
#include <boost/geometry/algorithms/correct.hpp>
#include <boost/geometry/algorithms/covered_by.hpp>
#include <boost/geometry/algorithms/difference.hpp>
#include <boost/geometry/algorithms/envelope.hpp>
#include <boost/geometry/algorithms/intersection.hpp>
#include <boost/geometry/algorithms/is_valid.hpp>
#include <boost/geometry/algorithms/simplify.hpp>
#include <boost/geometry/strategies/agnostic/simplify_douglas_peucker.hpp>
#include <boost/geometry/strategies/cartesian/distance_projected_point.hpp>

#include <algorithm>
#include <optional>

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

// Whether `ring` (free space on its left) is a simple ring of the right orientation.
bool simple_ring(const bgx::Ring& ring, bool hole) {
  if (ring.size() < 4) return false;
  bgx::Polygon check;
  check.outer() = ring;
  if (hole) std::reverse(check.outer().begin(), check.outer().end());
  return bg::area(check) > 0.0 && bg::is_valid(check);
}

// The ring with straight walls (straighten_ring), else simplified by the one-sided
// Douglas-Peucker, else the ring itself, whichever first is still a simple ring of the same
// orientation (Douglas-Peucker tried at tolerance, tolerance / 2 and tolerance / 4).
bgx::Ring simplify_ring(const bgx::Ring& ring, double tolerance, bool hole, bool straighten) {
  // Outer rings counter-clockwise and holes clockwise: free space on the left of both. The
  // straight ring is kept only when it gives up free space and adds none.
  bgx::Ring out = straighten ? bgx::to_ring(straighten_ring(bgx::from_ring(ring), tolerance)) : ring;
  if (straighten && simple_ring(out, hole) && out.size() < ring.size()) {
    bgx::Polygon before, after;
    before.outer() = ring;
    after.outer() = out;
    if (hole) {
      std::reverse(before.outer().begin(), before.outer().end());
      std::reverse(after.outer().begin(), after.outer().end());
    }
    if (hole ? bg::covered_by(before, after) : bg::covered_by(after, before)) return out;
  }
  for (double t = tolerance; t >= tolerance / 4.0; t /= 2.0) {
    out.clear();
    bg::simplify(ring, out, t, OneSidedDouglasPeucker());
    if (simple_ring(out, hole)) return out;
  }
  return ring;
}

// Whether `p` lies in `q`, up to rounding: covered_by, or a difference of at most
// (1e-6 x q's extent)^2. Rounding leaves slivers far thinner; a corner of q's walls (right
// angles and staircases on grids) cut that little is at most 1e-6 x the extent deep, which
// the planner's regions keep clear of (kRegionMarginPerSize, planner/plan/planner.h), so
// W never claims more than rounding beyond the traced free space.
bool inside(const bgx::Polygon& p, const bgx::Polygon& q) {
  if (bg::covered_by(p, q)) return true;
  bgx::MultiPolygon outside;
  bg::difference(p, q, outside);
  bgx::Box box;
  bg::envelope(q, box);
  const double extent = std::max(box.max_corner().get<0>() - box.min_corner().get<0>(),
                                 box.max_corner().get<1>() - box.min_corner().get<1>());
  const double margin = 1e-6 * extent;
  return bg::area(outside) <= margin * margin;
}

// The largest piece of `m` (m not empty).
bgx::Polygon largest_piece(const bgx::MultiPolygon& m) {
  std::size_t largest = 0;
  for (std::size_t i = 1; i < m.size(); ++i)
    if (bg::area(m[i]) > bg::area(m[largest])) largest = i;
  bgx::Polygon p = m[largest];
  bg::correct(p);
  return p;
}

// `kept` with what lies outside `exact` cut away once more. The intersection that made
// `kept` can lose a hole of `exact` that touches other rings only at vertices (seen on the
// depot: a one-cell obstacle); the difference of the two finds it again.
bgx::Polygon cut_to(const bgx::Polygon& kept, const bgx::Polygon& exact) {
  bgx::MultiPolygon outside;
  bg::difference(kept, exact, outside);
  if (outside.empty()) return kept;
  bgx::MultiPolygon rest;
  bg::difference(kept, outside, rest);
  return rest.empty() ? kept : largest_piece(rest);
}

// The simplification of `input` (rings simplified one by one, with or without straight
// walls), placed; nullopt when the pieces could not be put together inside `exact` (the
// placed input).
std::optional<InsideSimplification> assemble(const bgx::Polygon& input, const bgx::Polygon& exact, double tolerance,
                                             bool straighten, const std::function<bgx::Ring(const bgx::Ring&)>& placed) {
  InsideSimplification result;
  const double exact_area = bg::area(exact);
  bgx::Polygon simplified;
  simplified.outer() = placed(simplify_ring(input.outer(), tolerance, false, straighten));
  for (const bgx::Ring& hole : input.inners())
    simplified.inners().push_back(placed(simplify_ring(hole, tolerance, true, straighten)));

  // Usually the rings fit together and lie inside the input (checked: covered_by is far
  // cheaper than an intersection; placing can move a vertex on an input ring a rounding
  // off it, which `inside` allows). Otherwise a chord crossed another ring or a grown hole
  // overlaps its neighbours: rebuild with set operations and clip to the input.
  if (bg::is_valid(simplified) && inside(simplified, exact)) {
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
  if (pieces.empty()) return std::nullopt;
  bgx::Polygon kept = largest_piece(pieces);
  if (!inside(kept, exact)) kept = cut_to(kept, exact);
  // Set operations on rings that cross each other many times can go wrong: the result is
  // kept only when it is valid and inside the input (covered_by, or else, for vertices a
  // rounding off the input's rings, a difference of negligible area).
  if (!bg::is_valid(kept) || !inside(kept, exact)) return std::nullopt;
  result.polygon = bgx::from_boost(kept);
  result.pieces_dropped = static_cast<int>(pieces.size()) - 1;
  result.dropped_area = area_of(pieces) - bg::area(kept);
  result.area_removed = std::max(0.0, exact_area - bg::area(kept));
  return result;
}

}  // namespace


InsideSimplification simplify_inside(const Polygon& polygon, double tolerance,
                                     const std::function<Vec2(const Vec2&)>& place) {
  const bgx::Polygon input = bgx::to_boost(polygon);
  // A placement that mirrors (grid rows counted downwards, world y upwards) turns every
  // ring's orientation: placed rings are reversed then, so that they stay valid as placed.
  const auto mirrors = [&] {
    const Ring& outer = polygon.outer;
    double before = 0.0, after = 0.0;
    for (std::size_t i = 0; i < outer.size(); ++i) {
      const Vec2& a = outer[i];
      const Vec2& b = outer[(i + 1) % outer.size()];
      before += cross(a, b);
      after += cross(place(a), place(b));
    }
    return before * after < 0.0;
  }();
  const auto placed = [&](const bgx::Ring& ring) {
    bgx::Ring out;
    for (const bgx::Point& p : ring) out.push_back(bgx::to_point(place(bgx::to_vec(p))));
    if (mirrors) std::reverse(out.begin(), out.end());
    return out;
  };
  bgx::Polygon exact;
  exact.outer() = placed(input.outer());
  for (const bgx::Ring& hole : input.inners()) exact.inners().push_back(placed(hole));
  InsideSimplification result;
  result.polygon = bgx::from_boost(exact);
  if (!(tolerance > 0.0)) return result;
  // Straight walls first; where their rings do not fit together, Douglas-Peucker alone; else
  // the exact polygon.
  for (const bool straighten : {true, false})
    if (std::optional<InsideSimplification> s = assemble(input, exact, tolerance, straighten, placed)) return *s;
  return result;
}

InsideSimplification simplify_inside(const Polygon& polygon, double tolerance) {
  return simplify_inside(polygon, tolerance, [](const Vec2& v) { return v; });
}

}  // namespace surecover::io
