// Purpose: display simplification (reports/display_simplify.h): rings keep only vertices
// of the original within the tolerance of it, orientation and area (to the tolerance
// times the perimeter), and rings too small to see are dropped.
#include "reports/display_simplify.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace surecover::reports {
namespace {

Ring circle(double cx, double cy, double r, int points, bool ccw) {
  Ring ring;
  for (int i = 0; i < points; ++i) {
    const double a = (ccw ? 1 : -1) * 2 * std::numbers::pi * i / points;
    ring.emplace_back(cx + r * std::cos(a), cy + r * std::sin(a));
  }
  return ring;
}

double distance_to_ring(const Vec2& x, const Ring& ring) {
  double best = 1e300;
  for (std::size_t i = 0; i < ring.size(); ++i) best = std::min(best, distance_to_segment(x, ring[i], ring[(i + 1) % ring.size()]));
  return best;
}

TEST(DisplaySimplify, KeepsOriginalVerticesWithinTheToleranceAndTheOrientation) {
  const Polygon disc{circle(0, 0, 2.0, 2000, true), {circle(0, 0, 1.0, 1000, false)}};
  const double tolerance = 0.005;
  const std::vector<Ring> rings = display_rings({disc}, tolerance);
  ASSERT_EQ(rings.size(), 2u);
  EXPECT_LT(rings[0].size(), 200u) << "far fewer vertices";
  EXPECT_GT(signed_area(rings[0]), 0.0) << "outer ring stays counter-clockwise";
  EXPECT_LT(signed_area(rings[1]), 0.0) << "hole stays clockwise";
  const Ring* originals[2] = {&disc.outer, &disc.holes[0]};
  for (int r = 0; r < 2; ++r) {
    for (const Vec2& v : rings[r]) EXPECT_LT(distance_to_ring(v, *originals[r]), 1e-12) << "a vertex of the original";
    for (const Vec2& v : *originals[r]) EXPECT_LE(distance_to_ring(v, rings[r]), tolerance * (1 + 1e-9));
  }
  const double perimeter = 2 * std::numbers::pi * 3.0;
  EXPECT_NEAR(std::fabs(signed_area(rings[0])) - std::fabs(signed_area(rings[1])), area(disc), tolerance * perimeter);
}

TEST(DisplaySimplify, DropsRingsTooSmallToSee) {
  const MultiPolygon region = {Polygon{circle(0, 0, 1.0, 64, true), {}}, Polygon{circle(5, 5, 0.001, 16, true), {}}};
  const std::vector<Ring> rings = display_rings(region, 0.01);
  ASSERT_EQ(rings.size(), 1u);
  EXPECT_NEAR(rings[0].front().x(), 1.0, 1e-12);
  EXPECT_TRUE(display_rings({}, 0.01).empty());
}

}  // namespace
}  // namespace surecover::reports
