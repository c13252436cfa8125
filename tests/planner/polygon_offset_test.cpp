// Purpose: offset_polygon (planner/geometry/polygon_offset.h): areas of known offsets,
// orientation, holes, falling apart, vanishing, degenerate rings, and every point's
// distance from the input against its side of the result on a grid of samples.
#include "planner/geometry/polygon_offset.h"

#include <boost/geometry/algorithms/covered_by.hpp>
#include <boost/geometry/algorithms/is_valid.hpp>

#include "planner/geometry/boost_geometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace surecover {
namespace {

Ring rectangle(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

bool valid(const MultiPolygon& m) { return boost::geometry::is_valid(bgx::to_boost(m)); }

// Distance from x to the boundary of p, signed: < 0 inside.
double signed_distance(const Polygon& p, const Vec2& x) {
  double d = INFINITY;
  const auto ring_distance = [&](const Ring& r) {
    for (std::size_t i = 0; i < r.size(); ++i) d = std::min(d, distance_to_segment(x, r[i], r[(i + 1) % r.size()]));
  };
  ring_distance(p.outer);
  for (const Ring& h : p.holes) ring_distance(h);
  const bool inside = boost::geometry::covered_by(bgx::to_point(x), bgx::to_boost(p));
  return inside ? -d : d;
}

TEST(PolygonOffset, ShrinksAndGrowsASquareByTheExactAmounts) {
  const Polygon square{rectangle(0, 0, 10, 10), {}};
  const MultiPolygon shrunk = offset_polygon(square, -1.0, 1e-3);
  ASSERT_EQ(shrunk.size(), 1u);
  EXPECT_NEAR(area(shrunk), 64.0, 1e-9);  // convex corners: the offset sides simply meet
  EXPECT_GT(signed_area(shrunk[0].outer), 0.0);
  const MultiPolygon grown = offset_polygon(square, 1.0, 1e-3);
  ASSERT_EQ(grown.size(), 1u);
  // Four quarter circles of radius 1 as chords inside the circle by at most 1e-3.
  EXPECT_LE(area(grown), 100.0 + 40.0 + std::numbers::pi + 1e-9);
  EXPECT_GE(area(grown), 100.0 + 40.0 + std::numbers::pi - 2 * std::numbers::pi * 1e-3);
  EXPECT_TRUE(valid(grown));
}

TEST(PolygonOffset, OrientationOfTheInputDoesNotMatter) {
  Polygon clockwise{rectangle(0, 0, 4, 3), {}};
  std::reverse(clockwise.outer.begin(), clockwise.outer.end());
  const MultiPolygon shrunk = offset_polygon(clockwise, -0.5, 1e-3);
  ASSERT_EQ(shrunk.size(), 1u);
  EXPECT_NEAR(area(shrunk), 3.0 * 2.0, 1e-9);
  EXPECT_GT(signed_area(shrunk[0].outer), 0.0);
}

TEST(PolygonOffset, AHoleGrowsWhenThePolygonShrinks) {
  Ring hole = rectangle(4, 4, 6, 6);
  const Polygon p{rectangle(0, 0, 10, 10), {hole}};
  const MultiPolygon shrunk = offset_polygon(p, -0.5, 1e-4);
  ASSERT_EQ(shrunk.size(), 1u);
  ASSERT_EQ(shrunk[0].holes.size(), 1u);
  EXPECT_LT(signed_area(shrunk[0].holes[0]), 0.0);
  // The hole grows into a 3 x 3 square with rounded corners: 4 + 4 x 2 x 0.5 + pi 0.25.
  const double hole_area = 4.0 + 4.0 + std::numbers::pi * 0.25;
  EXPECT_NEAR(area(shrunk), 81.0 - hole_area, 2 * std::numbers::pi * 0.5 * 1e-4);
  EXPECT_TRUE(valid(shrunk));
}

TEST(PolygonOffset, FallsApartAtANarrowPassageAndVanishesWhenTooThin) {
  // Two 3 x 3 rooms joined by a passage 0.4 wide: shrinking by 0.3 cuts the passage.
  const Polygon dumbbell{{{0, 0}, {3, 0}, {3, 1.3}, {5, 1.3}, {5, 0}, {8, 0}, {8, 3}, {5, 3}, {5, 1.7}, {3, 1.7}, {3, 3}, {0, 3}}, {}};
  const MultiPolygon pieces = offset_polygon(dumbbell, -0.3, 1e-3);
  EXPECT_EQ(pieces.size(), 2u);
  EXPECT_TRUE(valid(pieces));
  EXPECT_TRUE(offset_polygon(Polygon{rectangle(0, 0, 1, 1), {}}, -0.6, 1e-3).empty());
  EXPECT_TRUE(offset_polygon(Polygon{{{0, 0}, {1, 0}}, {}}, 1.0, 1e-3).empty());
}

TEST(PolygonOffset, CollinearVerticesAndAHoleTouchingTheOuterRingChangeNothing) {
  // Extra vertices in the middle of the square's sides.
  const Polygon square{{{0, 0}, {5, 0}, {10, 0}, {10, 5}, {10, 10}, {5, 10}, {0, 10}, {0, 5}}, {}};
  EXPECT_NEAR(area(offset_polygon(square, -1.0, 1e-3)), 64.0, 1e-9);
  // A hole touching the outer ring at one point: shrinking opens it into a notch.
  const Polygon touching{rectangle(0, 0, 10, 10), {{{0, 5}, {2, 4}, {2, 6}}}};
  const MultiPolygon shrunk = offset_polygon(touching, -0.2, 1e-4);
  EXPECT_TRUE(valid(shrunk));
  EXPECT_LT(area(shrunk), 9.6 * 9.6 - 1.0);
}

// Every sample farther than `distance` from the input's outside is inside the shrunk
// result, and every sample inside it is at least `distance` - rounding away; the grown
// result holds every point within `distance` - chord error and nothing beyond `distance`.
TEST(PolygonOffset, PointsLieOnTheSideTheirDistanceSays) {
  const Polygon room{{{0, 0}, {6, 0}, {6, 4}, {3.5, 4}, {3.5, 1.5}, {2.5, 1.5}, {2.5, 4}, {0, 4}},
                     {{{4.5, 2}, {5, 2}, {5, 3}, {4.5, 3}}}};
  const double d = 0.4, chord = 1e-3;
  const MultiPolygon shrunk = offset_polygon(room, -d, chord);
  const MultiPolygon grown = offset_polygon(room, d, chord);
  ASSERT_TRUE(valid(shrunk));
  ASSERT_TRUE(valid(grown));
  const auto inside = [](const MultiPolygon& m, const Vec2& x) {
    return boost::geometry::covered_by(bgx::to_point(x), bgx::to_boost(m));
  };
  int checked = 0;
  for (double x = -1.0; x <= 7.0; x += 0.037)
    for (double y = -1.0; y <= 5.0; y += 0.041) {
      const Vec2 v(x, y);
      const double s = signed_distance(room, v);
      if (s < -d - 1e-9) {
        EXPECT_TRUE(inside(shrunk, v)) << x << "," << y;
      }
      if (s > -d + chord) {
        EXPECT_FALSE(inside(shrunk, v)) << x << "," << y;
      }
      if (s < d - chord) {
        EXPECT_TRUE(inside(grown, v)) << x << "," << y;
      }
      if (s > d + 1e-9) {
        EXPECT_FALSE(inside(grown, v)) << x << "," << y;
      }
      ++checked;
    }
  EXPECT_GT(checked, 20000);
}

}  // namespace
}  // namespace surecover
