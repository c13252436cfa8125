// Purpose: validation and normalisation of W with Boost.Geometry's validity rules.
#include "planner/geometry/environment.h"

#include "planner/geometry/boost_geometry.h"

#include <boost/geometry/algorithms/area.hpp>
#include <boost/geometry/algorithms/correct.hpp>
#include <boost/geometry/algorithms/is_valid.hpp>

#include <cmath>
#include <string>

namespace surecover {
namespace {

// Removes repeated points (consecutive and the closing one) and vertices whose neighbours
// are exactly collinear with them (cross product zero in floating point relative to the
// edge lengths: such a vertex does not change the shape).
Ring clean_ring(const Ring& raw, const std::string& what) {
  Ring ring;
  for (const Vec2& v : raw) {
    if (!std::isfinite(v.x()) || !std::isfinite(v.y()))
      throw GeometryError(what + " has a non-finite coordinate");
    if (ring.empty() || v != ring.back()) ring.push_back(v);
  }
  while (ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();
  bool changed = true;
  while (changed && ring.size() >= 3) {
    changed = false;
    for (std::size_t i = 0; i < ring.size() && ring.size() >= 3; ++i) {
      const Vec2& prev = ring[(i + ring.size() - 1) % ring.size()];
      const Vec2& next = ring[(i + 1) % ring.size()];
      const Vec2 d1 = ring[i] - prev;
      const Vec2 d2 = next - ring[i];
      const bool collinear = std::abs(cross(d1, d2)) <= 1e-14 * d1.norm() * d2.norm();
      if (collinear && d1.dot(d2) > 0.0) {  // straight through: drop the middle point
        ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
        changed = true;
      }
    }
  }
  if (ring.size() < 3) throw GeometryError(what + " has fewer than 3 distinct points");
  return ring;
}

}  // namespace

Environment Environment::from_polygon(const Polygon& raw) {
  Polygon clean;
  clean.outer = clean_ring(raw.outer, "outer ring");
  for (std::size_t h = 0; h < raw.holes.size(); ++h)
    clean.holes.push_back(clean_ring(raw.holes[h], "hole " + std::to_string(h + 1)));

  // A hole with a vertex outside the outer ring's bounding box is outside W: rejected
  // before is_valid, whose integer rescaling overflows (signed, undefined) on such spans
  // in Boost 1.74 (found by fuzz_wkt: tests/corpus/bad/wkt_hole_far_outside.wkt).
  Vec2 lo = clean.outer.front(), hi = clean.outer.front();
  for (const Vec2& v : clean.outer) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  for (std::size_t h = 0; h < clean.holes.size(); ++h)
    for (const Vec2& v : clean.holes[h])
      if (v.x() < lo.x() || v.y() < lo.y() || v.x() > hi.x() || v.y() > hi.y())
        throw GeometryError("invalid polygon: hole " + std::to_string(h + 1) + " reaches outside the outer ring");

  bgx::Polygon b = bgx::to_boost(clean);
  boost::geometry::correct(b);  // orientation: outer CCW, holes CW (this model's order)
  std::string reason;
  if (!boost::geometry::is_valid(b, reason)) throw GeometryError("invalid polygon: " + reason);
  if (!(boost::geometry::area(b) > 0.0)) throw GeometryError("polygon has zero area");

  Environment env;
  env.polygon_ = bgx::from_boost(b);
  env.area_ = boost::geometry::area(b);
  const auto add_ring = [&env](const Ring& ring, int index) {
    for (std::size_t i = 0; i < ring.size(); ++i)
      env.edges_.push_back({ring[i], ring[(i + 1) % ring.size()], index});
  };
  add_ring(env.polygon_.outer, 0);
  for (std::size_t h = 0; h < env.polygon_.holes.size(); ++h)
    add_ring(env.polygon_.holes[h], static_cast<int>(h) + 1);
  env.min_ = env.max_ = env.polygon_.outer.front();
  for (const Vec2& v : env.polygon_.outer) {
    env.min_ = env.min_.cwiseMin(v);
    env.max_ = env.max_.cwiseMax(v);
  }
  env.scale_ = std::max((env.max_ - env.min_).maxCoeff(), 1e-9);
  return env;
}

}  // namespace surecover
