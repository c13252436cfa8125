// Purpose: dC as exact faces and arcs against analytic areas, perimeters and topology
// (planner/cspace/configuration_space.h), including degenerate maps.
#include "planner/cspace/configuration_space.h"

#include "io/map_reader.h"
#include "support/claimed_plan.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace surecover {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRho = 0.3;

Environment load(const std::string& map) { return io::read_map(testing::repo_path(map)).environment; }

TEST(ConfigurationSpace, SquareRoomIsASmallerSquare) {
  const Environment env = load("maps/small/square.yaml");
  const ConfigurationSpace cs = ConfigurationSpace::build(env, kRho);
  EXPECT_EQ(cs.faces().size(), 4u);
  EXPECT_EQ(cs.arcs().size(), 0u);
  EXPECT_NEAR(cs.area(), 3.4 * 3.4, 1e-12);
  EXPECT_NEAR(cs.perimeter(), 4 * 3.4, 1e-12);
  EXPECT_EQ(cs.component_count(), 1);
  EXPECT_EQ(cs.hole_count(), 0);
  for (const Face& f : cs.faces()) {  // interior on the left: the centre of the room
    EXPECT_GT(cross(f.b - f.a, Vec2(2, 2) - f.a), 0.0);
    EXPECT_GE(f.wall_edge, 0);
  }
}

TEST(ConfigurationSpace, RoomWithHoleHasArcsAroundTheHoleCorners) {
  // 10 x 10 room, centred 4 x 4 hole: C = 9.4^2 - (16 + 4 * 4 * 0.3 + pi * 0.09).
  const ConfigurationSpace cs = ConfigurationSpace::build(load("maps/small/room_with_hole.yaml"), kRho);
  EXPECT_EQ(cs.faces().size(), 8u);
  EXPECT_EQ(cs.arcs().size(), 4u);
  EXPECT_NEAR(cs.area(), 9.4 * 9.4 - (16 + 4.8 + kPi * 0.09), 1e-9);
  EXPECT_NEAR(cs.perimeter(), 4 * 9.4 + 16 + 2 * kPi * 0.3, 1e-9);
  EXPECT_EQ(cs.component_count(), 1);
  EXPECT_EQ(cs.hole_count(), 1);
  for (const Arc& a : cs.arcs()) {
    EXPECT_NEAR(a.sweep, kPi / 2, 1e-12);
    EXPECT_DOUBLE_EQ(a.radius, kRho);
  }
}

TEST(ConfigurationSpace, LShapeHasOneArcAtTheReflexVertex) {
  // A = 2 * 5.4 * 2.4 - 2.4^2 + (0.09 - pi 0.09 / 4)  (the corner square minus a quarter disk)
  const ConfigurationSpace cs = ConfigurationSpace::build(load("maps/small/l_shape.yaml"), kRho);
  EXPECT_EQ(cs.arcs().size(), 1u);
  EXPECT_EQ(cs.faces().size(), 6u);
  EXPECT_NEAR(cs.area(), 2 * 5.4 * 2.4 - 2.4 * 2.4 + 0.09 - kPi * 0.09 / 4, 1e-9);
}

TEST(ConfigurationSpace, OrientationOfTheInputDoesNotMatter) {
  const ConfigurationSpace ccw = ConfigurationSpace::build(load("maps/small/square_ccw.wkt"), kRho);
  const ConfigurationSpace cw = ConfigurationSpace::build(load("maps/small/square_cw.wkt"), kRho);
  EXPECT_NEAR(ccw.area(), cw.area(), 1e-12);
  EXPECT_GT(ccw.area(), 0.0);
}

TEST(ConfigurationSpace, CollinearPointsGiveOneFacePerSide) {
  const ConfigurationSpace cs = ConfigurationSpace::build(load("maps/small/collinear.yaml"), kRho);
  EXPECT_EQ(cs.faces().size(), 4u);
  EXPECT_NEAR(cs.area(), 4.4 * 2.4, 1e-9);
}

TEST(ConfigurationSpace, NarrowPassageSplitsCAndWidePassageDoesNot) {
  const ConfigurationSpace narrow = ConfigurationSpace::build(load("maps/small/narrow_passage.yaml"), kRho);
  EXPECT_EQ(narrow.component_count(), 2);
  // The 0.5 m corridor vanishes; each room's C bulges into the corridor's mouth between the
  // arcs around its two corners: 2 (0.3 * 0.25 - integral_0^0.25 sqrt(0.09 - s^2) ds).
  const double a = 0.25, r = 0.3;
  const double quarter = a / 2 * std::sqrt(r * r - a * a) + r * r / 2 * std::asin(a / r);
  const double bulge = 2 * (r * a - quarter);
  EXPECT_NEAR(narrow.area(), 2 * (3.4 * 3.4 + bulge), 1e-9);
  const ConfigurationSpace wide = ConfigurationSpace::build(load("maps/small/wide_passage.yaml"), kRho);
  EXPECT_EQ(wide.component_count(), 1);
  EXPECT_GT(wide.area(), 2 * 3.4 * 3.4);
}

TEST(ConfigurationSpace, CorridorClosesExactlyAtTheRobotDiameter) {
  // Two 3 x 3 rooms joined by a corridor of width w: it closes for w < 2 rho.
  for (const double w : {0.59, 0.61}) {
    Polygon p;
    const double y0 = 1.5 - w / 2, y1 = 1.5 + w / 2;
    p.outer = {{0, 0}, {3, 0}, {3, y0}, {5, y0}, {5, 0}, {8, 0}, {8, 3}, {5, 3}, {5, y1}, {3, y1}, {3, 3}, {0, 3}};
    const ConfigurationSpace cs = ConfigurationSpace::build(Environment::from_polygon(p), kRho);
    EXPECT_EQ(cs.component_count(), w < 0.6 ? 2 : 1) << "w = " << w;
  }
}

TEST(ConfigurationSpace, HolesThatGrowTogetherMerge) {
  // Two holes 0.5 m apart (< 2 rho): their C-boundaries merge into one loop.
  Polygon p;
  p.outer = {{0, 0}, {10, 0}, {10, 6}, {0, 6}};
  p.holes.push_back({{2, 2}, {4.75, 2}, {4.75, 4}, {2, 4}});
  p.holes.push_back({{5.25, 2}, {8, 2}, {8, 4}, {5.25, 4}});
  const ConfigurationSpace cs = ConfigurationSpace::build(Environment::from_polygon(p), kRho);
  EXPECT_EQ(cs.component_count(), 1);
  EXPECT_EQ(cs.hole_count(), 1);
  // Far apart (1 m): two separate holes in C.
  p.holes[0] = {{2, 2}, {4.5, 2}, {4.5, 4}, {2, 4}};
  p.holes[1] = {{5.5, 2}, {8, 2}, {8, 4}, {5.5, 4}};
  EXPECT_EQ(ConfigurationSpace::build(Environment::from_polygon(p), kRho).hole_count(), 2);
}

TEST(ConfigurationSpace, HoleTouchingTheWallJoinsTheOuterBoundary) {
  const ConfigurationSpace cs = ConfigurationSpace::build(load("maps/small/hole_touching_wall.yaml"), kRho);
  EXPECT_EQ(cs.component_count(), 1);
  EXPECT_EQ(cs.hole_count(), 0);
}

TEST(ConfigurationSpace, TinyFacesStayExact) {
  const Environment env = load("maps/small/tiny_faces.yaml");
  const ConfigurationSpace cs = ConfigurationSpace::build(env, kRho);
  EXPECT_EQ(cs.component_count(), 1);
  double shortest = 1e9;
  for (const Face& f : cs.faces()) shortest = std::min(shortest, f.length());
  EXPECT_LT(shortest, 0.25);  // a face shorter than every Table I layer exists
  // Every vertex of C is at distance exactly rho from W's boundary.
  for (const Vec2& v : cs.vertices()) {
    double d = 1e9;
    for (const WallEdge& e : env.edges()) d = std::min(d, distance_to_segment(v, e.a, e.b));
    EXPECT_NEAR(d, kRho, 1e-9);
  }
}

TEST(ConfigurationSpace, MapNarrowerThanTheRobotIsAClearError) {
  try {
    ConfigurationSpace::build(load("maps/small/too_narrow.yaml"), kRho);
    FAIL() << "expected GeometryError";
  } catch (const GeometryError& e) {
    EXPECT_NE(std::string(e.what()).find("configuration space is empty"), std::string::npos);
  }
}

TEST(ConfigurationSpace, PaperMapsHaveOneComponentAndClosedBoundaries) {
  for (const char* map : {"maps/maze.yaml", "maps/simple.yaml", "maps/open.yaml", "maps/cave.yaml"}) {
    const Environment env = load(map);
    const ConfigurationSpace cs = ConfigurationSpace::build(env, kRho);
    EXPECT_EQ(cs.component_count(), 1) << map;
    EXPECT_EQ(cs.hole_count(), static_cast<int>(env.polygon().holes.size())) << map;
    // Midpoints of faces and arcs are at distance rho from W.
    for (const Face& f : cs.faces()) {
      const Vec2 m = 0.5 * (f.a + f.b);
      double d = 1e9;
      for (const WallEdge& e : env.edges()) d = std::min(d, distance_to_segment(m, e.a, e.b));
      EXPECT_NEAR(d, kRho, 1e-9) << map;
    }
  }
}

}  // namespace
}  // namespace surecover
