// Purpose: the robot-reachable part of a map, by erosion and dilation (polygon offsets)
// and an intersection that keeps the walls where they are.
#include "io/reachable_region.h"

#include "planner/geometry/boost_geometry.h"
#include "planner/geometry/polygon_intersection.h"
#include "planner/geometry/polygon_offset.h"

#include <boost/geometry/algorithms/area.hpp>
#include <boost/geometry/algorithms/correct.hpp>
#include <boost/geometry/algorithms/distance.hpp>
#include <boost/geometry/algorithms/envelope.hpp>
#include <boost/geometry/algorithms/is_valid.hpp>
#include <boost/geometry/strategies/strategies.hpp>

#include <cmath>
#include <numbers>

namespace surecover::io {
namespace {

namespace bg = boost::geometry;

// Largest gap between the round joins' chords and their circles, as a share of the
// radius: as with 64 vertices per circle, r (1 - cos(pi / 64)) = 0.0012 r.
const double kChordShare = 1.0 - std::cos(std::numbers::pi / 64.0);

}  // namespace

ReachableRegion reachable_region(const Polygon& polygon, double rho, const std::optional<Vec2>& near) {
  ReachableRegion result;
  result.polygon = polygon;
  bgx::Polygon w = bgx::to_boost(polygon);
  bg::correct(w);
  bgx::Box box;
  bg::envelope(w, box);
  const double scale = std::max(box.max_corner().x() - box.min_corner().x(), box.max_corner().y() - box.min_corner().y());
  // Margins, metres: the erosion gives up 1e-4 x rho of width, so it holds all of C (its
  // round joins' chords cut across C's arcs on the side away from C); the dilation of the
  // chosen piece by rho plus twice its chords' sagitta plus 1e-6 of the map holds every
  // point within rho of it, so the cut stays clear of every robot position.
  const double erode = rho * (1.0 - 1e-4);
  const double sagitta = (rho + 1.0) * kChordShare;
  const double dilate = rho + 2.0 * sagitta + 1e-6 * scale;
  // Both offsets and the cut take rings of any orientation.
  const MultiPolygon eroded = offset_polygon(polygon, -erode, kChordShare * erode);
  result.components = static_cast<int>(eroded.size());
  if (eroded.size() <= 1) return result;
  std::size_t chosen = 0;
  if (near) {
    double best = 1e300;
    for (std::size_t i = 0; i < eroded.size(); ++i) {
      const double d = bg::distance(bgx::to_point(*near), bgx::to_boost(eroded[i]));
      if (d < best) best = d, chosen = i;
    }
  } else {
    for (std::size_t i = 1; i < eroded.size(); ++i)
      if (area(eroded[i]) > area(eroded[chosen])) chosen = i;
  }
  const MultiPolygon reach = offset_polygon(eroded[chosen], dilate, kChordShare * dilate);
  const bgx::MultiPolygon cut = bgx::to_boost(intersect_polygons(polygon, reach));
  if (cut.empty()) return result;
  std::size_t largest = 0;
  for (std::size_t i = 1; i < cut.size(); ++i)
    if (bg::area(cut[i]) > bg::area(cut[largest])) largest = i;
  bgx::Polygon kept = cut[largest];
  bg::correct(kept);
  if (!bg::is_valid(kept)) return result;  // keep the whole map rather than an invalid one
  result.polygon = bgx::from_boost(kept);
  result.dropped_area = std::max(0.0, bg::area(w) - bg::area(kept));
  return result;
}

}  // namespace surecover::io
