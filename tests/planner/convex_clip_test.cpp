// Purpose: clip_convex (planner/geometry/convex_clip.h) against hand-made cases, degenerate
// input and Boost.Geometry's general intersection on random convex polygons.
#include "planner/geometry/convex_clip.h"

#include <boost/geometry/algorithms/area.hpp>
#include <boost/geometry/algorithms/intersection.hpp>
#include <boost/geometry/geometries/multi_polygon.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace surecover {
namespace {

Ring square(double x0, double y0, double side) {
  return {{x0, y0}, {x0 + side, y0}, {x0 + side, y0 + side}, {x0, y0 + side}};
}

// Signed distance of x from the line of a -> b (> 0 on the left).
double left_of(const Vec2& a, const Vec2& b, const Vec2& x) { return cross(b - a, x - a) / (b - a).norm(); }

// A convex counter-clockwise polygon: n points on an ellipse at sorted random angles.
Ring random_convex(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> angles;
  for (int i = 0; i < n; ++i) angles.push_back(2 * std::numbers::pi * u(rng));
  std::sort(angles.begin(), angles.end());
  const Vec2 c(u(rng), u(rng));
  const double rx = 0.3 + u(rng), ry = 0.3 + u(rng);
  Ring ring;
  for (const double a : angles) ring.push_back(c + Vec2(rx * std::cos(a), ry * std::sin(a)));
  return ring;
}

double boost_intersection_area(const Ring& a, const Ring& b) {
  namespace bg = boost::geometry;
  using P = bg::model::d2::point_xy<double>;
  using Poly = bg::model::polygon<P, false, true>;
  const auto to = [](const Ring& r) {
    Poly p;
    for (const Vec2& v : r) p.outer().push_back({v.x(), v.y()});
    p.outer().push_back({r.front().x(), r.front().y()});
    return p;
  };
  bg::model::multi_polygon<Poly> out;
  bg::intersection(to(a), to(b), out);
  return bg::area(out);
}

TEST(ConvexClip, OverlappingSquaresGiveTheirCommonSquare) {
  const Ring r = clip_convex(square(0, 0, 2), square(1, 1, 2));
  EXPECT_NEAR(signed_area(r), 1.0, 1e-15);
  EXPECT_EQ(r.size(), 4u);  // no repeated vertex where corners meet the clip lines
}

TEST(ConvexClip, ContainedSubjectIsUnchangedAndContainerIsClippedToIt) {
  EXPECT_NEAR(signed_area(clip_convex(square(1, 1, 1), square(0, 0, 4))), 1.0, 1e-15);
  EXPECT_NEAR(signed_area(clip_convex(square(0, 0, 4), square(1, 1, 1))), 1.0, 1e-15);
  EXPECT_NEAR(signed_area(clip_convex(square(0, 0, 1), square(0, 0, 1))), 1.0, 1e-15);
}

TEST(ConvexClip, DisjointOrTouchingPolygonsGiveNothing) {
  EXPECT_TRUE(clip_convex(square(0, 0, 1), square(3, 3, 1)).empty());
  EXPECT_TRUE(clip_convex(square(0, 0, 1), square(1, 0, 1)).empty());  // common side only
  EXPECT_TRUE(clip_convex(square(0, 0, 1), square(1, 1, 1)).empty());  // common corner only
}

TEST(ConvexClip, DegenerateInputIsHandled) {
  EXPECT_TRUE(clip_convex({}, square(0, 0, 1)).empty());
  EXPECT_TRUE(clip_convex({{0, 0}, {1, 1}}, square(0, 0, 2)).empty());  // no area
  // A clip ring with a repeated vertex: the zero-length side bounds nothing.
  const Ring repeated = {{0, 0}, {2, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_NEAR(signed_area(clip_convex(square(1, 1, 2), repeated)), 1.0, 1e-15);
  // An empty clip ring clips nothing.
  EXPECT_NEAR(signed_area(clip_convex(square(0, 0, 1), {})), 1.0, 1e-15);
}

TEST(ConvexClip, RotatedSquaresGiveTheRegularOctagon) {
  // A unit square and the same square rotated by 45 degrees about its centre: their
  // intersection is the regular octagon of inradius 1/2, area 2 (sqrt 2 - 1).
  const double h = std::sqrt(0.5);
  const Ring diamond = {{0.5, 0.5 - h}, {0.5 + h, 0.5}, {0.5, 0.5 + h}, {0.5 - h, 0.5}};
  const Ring r = clip_convex(square(0, 0, 1), diamond);
  EXPECT_EQ(r.size(), 8u);
  EXPECT_NEAR(signed_area(r), 2.0 * (std::sqrt(2.0) - 1.0), 1e-15);
}

// Boost.Geometry 1.74 rescales coordinates to integers for its overlay, so its areas differ
// from the exact intersection by up to ~1e-7 relative; clip_convex is exact to rounding (the
// octagon above), hence the tolerance.
TEST(ConvexClip, AgreesWithBoostAndStaysInsideBothPolygons) {
  std::mt19937 rng(8);
  for (int trial = 0; trial < 500; ++trial) {
    const Ring a = random_convex(rng, 3 + trial % 40);
    const Ring b = random_convex(rng, 3 + (trial * 7) % 40);
    const Ring r = clip_convex(a, b);
    EXPECT_NEAR(r.empty() ? 0.0 : signed_area(r), boost_intersection_area(a, b), 1e-6 * signed_area(a)) << trial;
    // Soundness: no vertex of the result lies outside either polygon (beyond rounding).
    for (const Vec2& v : r)
      for (const Ring* ring : {&a, &b})
        for (std::size_t i = 0; i < ring->size(); ++i)
          ASSERT_GE(left_of((*ring)[i], (*ring)[(i + 1) % ring->size()], v), -1e-14) << trial;
  }
}

}  // namespace
}  // namespace surecover
