// Purpose: intersect_polygons (planner/geometry/polygon_intersection.h): exact areas, walls
// kept on their lines, holes, orientation, disjoint and touching inputs.
#include "planner/geometry/polygon_intersection.h"

#include <boost/geometry/algorithms/is_valid.hpp>

#include "planner/geometry/boost_geometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace surecover {
namespace {

Ring rectangle(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

bool valid(const MultiPolygon& m) { return boost::geometry::is_valid(bgx::to_boost(m)); }

TEST(PolygonIntersection, KeepsWallsOnTheirLines) {
  // A long wall at y = 15.5 cut by a slanted polygon: every vertex on it stays at 15.5 to
  // within 1e-12 m (the reachable-region cut must not move the walls the robot touches).
  const Polygon room{rectangle(0.5, 13.5, 15.5, 15.5), {}};
  const MultiPolygon cut{{{{0.76, 12.0}, {9.74, 12.0}, {9.9, 16.1}, {0.6, 16.3}}, {}}};
  const MultiPolygon out = intersect_polygons(room, cut);
  ASSERT_EQ(out.size(), 1u);
  ASSERT_TRUE(valid(out));
  int on_wall = 0;
  for (const Vec2& v : out[0].outer)
    if (std::abs(v.y() - 15.5) < 1e-3) {
      EXPECT_NEAR(v.y(), 15.5, 1e-12);
      ++on_wall;
    }
  EXPECT_EQ(on_wall, 2);
  EXPECT_GT(signed_area(out[0].outer), 0.0);
}

TEST(PolygonIntersection, AreasAndHolesOfKnownCases) {
  // A 10 x 10 room with a 2 x 2 pillar, cut to its left half: the pillar straddles the cut.
  const Polygon room{rectangle(0, 0, 10, 10), {rectangle(4, 4, 6, 6)}};
  const MultiPolygon left{{rectangle(-1, -1, 5, 11), {}}};
  const MultiPolygon out = intersect_polygons(room, left);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(area(out), 50.0 - 2.0, 1e-12);
  EXPECT_TRUE(out[0].holes.empty());  // the pillar's half is a notch of the outer ring now
  // A clip holding the pillar whole keeps it as a hole, clockwise.
  const MultiPolygon middle{{rectangle(3, 3, 7, 7), {}}};
  const MultiPolygon inner = intersect_polygons(room, middle);
  ASSERT_EQ(inner.size(), 1u);
  ASSERT_EQ(inner[0].holes.size(), 1u);
  EXPECT_LT(signed_area(inner[0].holes[0]), 0.0);
  EXPECT_NEAR(area(inner), 16.0 - 4.0, 1e-12);
  EXPECT_TRUE(valid(inner));
}

TEST(PolygonIntersection, DisjointIsEmptyAndTouchingStaysValid) {
  const Polygon a{rectangle(0, 0, 1, 1), {}};
  EXPECT_TRUE(intersect_polygons(a, {{rectangle(2, 2, 3, 3), {}}}).empty());
  // Two clip squares meeting at one corner inside a: two pieces, valid.
  const Polygon big{rectangle(0, 0, 4, 4), {}};
  const MultiPolygon corners{{rectangle(1, 1, 2, 2), {}}, {rectangle(2, 2, 3, 3), {}}};
  const MultiPolygon out = intersect_polygons(big, corners);
  EXPECT_NEAR(area(out), 2.0, 1e-12);
  EXPECT_TRUE(valid(out));
  // Clockwise input rings give the same result.
  Polygon clockwise = big;
  std::reverse(clockwise.outer.begin(), clockwise.outer.end());
  EXPECT_NEAR(area(intersect_polygons(clockwise, corners)), 2.0, 1e-12);
}

}  // namespace
}  // namespace surecover
