// Purpose: grid to polygon: component labelling (4-connectivity), tracing along cell edges
// (a room with a pillar, diagonal pinches, specks), the component choice and its errors,
// and the one-sided simplification (never adds free space, stays valid), also on random
// grids, whose pinches and specks are where tracing goes wrong if anywhere.
#include "io/grid_art.h"
#include "io/grid_components.h"
#include "io/grid_import.h"
#include "io/grid_trace.h"
#include "io/inside_simplify.h"
#include "planner/geometry/boost_geometry.h"
#include "planner/geometry/environment.h"

#include <boost/geometry/algorithms/area.hpp>
#include <boost/geometry/algorithms/difference.hpp>
#include <boost/geometry/algorithms/is_valid.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

namespace surecover {
namespace {

using testing::grid_from_art;

std::string validity(const Polygon& p) {
  std::string reason;
  boost::geometry::is_valid(bgx::to_boost(p), reason);
  return reason;
}
bool valid(const Polygon& p) { return boost::geometry::is_valid(bgx::to_boost(p)); }

// Area of `a` outside `b` (0 when a lies inside b).
double area_outside(const Polygon& a, const Polygon& b) {
  bgx::MultiPolygon out;
  boost::geometry::difference(bgx::to_boost(a), bgx::to_boost(b), out);
  return boost::geometry::area(out);
}

Polygon trace_largest(const io::OccupancyGrid& g) {
  const io::GridComponents c = io::label_components(g);
  int best = 0;
  for (std::size_t i = 0; i < c.components.size(); ++i)
    if (c.components[i].cells > c.components[best].cells) best = static_cast<int>(i);
  return io::trace_component(c, g.width, g.height, best);
}

io::GridImportOptions options(double simplify, double radius) {
  io::GridImportOptions o;
  o.simplify = simplify;
  o.robot_radius = radius;
  return o;
}

TEST(GridComponents, CellsTouchingAtACornerAreNotConnected) {
  const auto g = grid_from_art({
      ".#..",
      "#.#.",
      "....",
  });
  const io::GridComponents c = io::label_components(g);
  ASSERT_EQ(c.components.size(), 2u);  // the top-left cell is alone; the rest is one piece
  EXPECT_EQ(c.components[0].cells + c.components[1].cells, 9u);
  EXPECT_EQ(c.label[2 * 4 + 0], c.components[0].cells == 1 ? 0 : 1);  // top-left cell (row 2)
}

TEST(GridComponents, LargestSquareIsTheLargestAllFreeBlock) {
  const auto g = grid_from_art({
      "......",
      "...#..",
      "......",
      "......",
  });
  const io::GridComponents c = io::label_components(g);
  ASSERT_EQ(c.components.size(), 1u);
  EXPECT_EQ(c.components[0].largest_square, 3);
  EXPECT_EQ(c.components[0].min_col, 0);
  EXPECT_EQ(c.components[0].max_col, 5);
  EXPECT_EQ(c.components[0].max_row, 3);
}

// A 6 x 5 room (inside a wall) with a 2 x 1 pillar: one hole, exact area, rings oriented
// with free space on the left, only corner vertices.
TEST(GridTrace, RoomWithAPillar) {
  const auto g = grid_from_art({
      "########",
      "#......#",
      "#......#",
      "#..##..#",
      "#......#",
      "#......#",
      "########",
  });
  const Polygon p = trace_largest(g);
  EXPECT_EQ(validity(p), "Geometry is valid");
  EXPECT_EQ(p.outer.size(), 4u);
  ASSERT_EQ(p.holes.size(), 1u);
  EXPECT_EQ(p.holes[0].size(), 4u);
  EXPECT_GT(signed_area(p.outer), 0.0);
  EXPECT_LT(signed_area(p.holes[0]), 0.0);
  EXPECT_DOUBLE_EQ(area(p), 28.0);
  EXPECT_DOUBLE_EQ(signed_area(p.holes[0]), -2.0);
}

// The free cells (1,1) and (2,2) of the loop touch only at a corner: the boundary turns
// towards the obstacle there, so the pinch is a point where the outer ring and the hole
// touch (valid), not a ring touching itself (invalid).
TEST(GridTrace, DiagonalPinchGivesTouchingRingsAndAValidPolygon) {
  const auto g = grid_from_art({
      ".....",
      ".#...",
      "..#..",
      "...#.",
      "....#",
  });
  // Row 0 is the bottom: the obstacle diagonal runs from (4, 0) to (1, 3). The free
  // region is connected around it, and it touches itself diagonally along it.
  const Polygon p = trace_largest(g);
  EXPECT_EQ(validity(p), "Geometry is valid");
  EXPECT_DOUBLE_EQ(area(p), 21.0);
  EXPECT_NO_THROW(Environment::from_polygon(p));
  EXPECT_EQ(testing::obstacle_centres_inside(g, p), 0u);
}

TEST(GridTrace, PinchInsideARoomMakesTwoHolesTouchAtAPoint) {
  const auto g = grid_from_art({
      "######",
      "#....#",
      "#.#..#",
      "#..#.#",
      "#....#",
      "######",
  });
  const Polygon p = trace_largest(g);
  EXPECT_EQ(validity(p), "Geometry is valid");
  EXPECT_EQ(p.holes.size(), 2u);  // the two diagonal obstacle cells are separate holes
  EXPECT_DOUBLE_EQ(area(p), 14.0);
}

TEST(GridImport, ChoosesTheLargestComponentTheRobotFitsInAndSkipsSpecks) {
  // An 11-cell corridor one cell wide, a 3 x 3 room and a one-cell speck; cells of 0.5 m,
  // robot radius 0.3 m: the corridor (0.5 m) is narrower than the robot (0.6 m).
  const auto g = grid_from_art({
      "...........#",
      "############",
      "#...########",
      "#...####.###",
      "#...########",
  }, 0.5);
  const io::GridImport r = io::import_grid(g, options(0.0, 0.3));
  EXPECT_EQ(r.report.components, 3u);
  EXPECT_EQ(r.report.chosen_cells, 9u);  // the room, not the 11-cell corridor
  EXPECT_EQ(r.report.too_small, 1u);
  EXPECT_DOUBLE_EQ(r.report.free_area, 9 * 0.25);
  EXPECT_DOUBLE_EQ(area(r.polygon), 9 * 0.25);
  // Without a robot the corridor is the largest.
  EXPECT_EQ(io::import_grid(g, options(0.0, 0.0)).report.chosen_cells, 11u);
}

TEST(GridImport, ContainingPointChoosesItsComponent) {
  const auto g = grid_from_art({
      "....#....",
      "....#....",
      "....#....",
  }, 1.0, Vec2(10.0, 20.0));
  io::GridImportOptions o = options(0.0, 0.3);
  o.containing = Vec2(16.5, 21.0);  // column 6, right room
  const io::GridImport r = io::import_grid(g, o);
  EXPECT_DOUBLE_EQ(area(r.polygon), 12.0);
  for (const Vec2& v : r.polygon.outer) EXPECT_GE(v.x(), 15.0);
}

std::string import_error(const io::OccupancyGrid& g, const io::GridImportOptions& o) {
  try {
    io::import_grid(g, o);
  } catch (const GeometryError& e) {
    return e.what();
  }
  return "no error";
}

TEST(GridImport, ErrorsSayWhatIsWrong) {
  const auto room = grid_from_art({"...#", "...#", "...#"}, 0.5);
  const auto walls = grid_from_art({"###", "###"});
  EXPECT_NE(import_error(walls, options(0, 0.3)).find("no free cell"), std::string::npos);
  // 1.5 x 1.5 m room, robot of radius 1 m.
  EXPECT_NE(import_error(room, options(0, 1.0)).find("no free component large enough for the robot"), std::string::npos);
  io::GridImportOptions o = options(0, 0.3);
  o.containing = Vec2(1.75, 0.5);
  EXPECT_NE(import_error(room, o).find("obstacle or unknown cell"), std::string::npos);
  o.containing = Vec2(-1, 0.5);
  EXPECT_NE(import_error(room, o).find("outside the map"), std::string::npos);
  EXPECT_NE(import_error(room, options(0.3, 0.3)).find("smaller than the robot radius"), std::string::npos);
  EXPECT_NE(import_error(room, options(-1, 0.3)).find("non-negative"), std::string::npos);
  o = options(0, 1.0);
  o.containing = Vec2(0.2, 0.2);
  EXPECT_NE(import_error(room, o).find("too small for the robot"), std::string::npos);
}

// A free speck (one cell) inside the room stays out, a one-cell obstacle speck stays a hole.
TEST(GridImport, ObstaclesAreNeverDroppedEvenWhenSimplifying) {
  const auto g = grid_from_art({
      "############",
      "#..........#",
      "#..#.......#",
      "#.......##.#",
      "#....#.#.#.#",
      "#.......##.#",
      "#..........#",
      "############",
  }, 0.05);
  for (const double tolerance : {0.0, 0.025, 0.05}) {
    const io::GridImport r = io::import_grid(g, options(tolerance, 0.06));
    EXPECT_EQ(testing::obstacle_centres_inside(g, r.polygon), 0u) << tolerance;
    EXPECT_EQ(validity(r.polygon), "Geometry is valid") << tolerance;
  }
  // Exact cells and a robot small enough to pass between every speck and the walls: each
  // obstacle speck is its own hole (with 0.06 m they join the wall they cannot be passed by).
  EXPECT_EQ(io::import_grid(g, options(0.0, 0.02)).polygon.holes.size(), 3u);
}

// A staircase (a wall at 45 degrees) is straightened by cutting free space only.
TEST(InsideSimplify, StaircaseLosesAtMostTheToleranceBandAndAddsNothing) {
  std::vector<std::string> art;
  for (int r = 0; r < 30; ++r) {
    std::string row(30, '.');
    for (int c = 0; c < 30; ++c)
      if (c + r < 10) row[c] = '#';  // the top-left triangle is obstacle
    art.push_back(row);
  }
  const Polygon exact = trace_largest(grid_from_art(art));
  ASSERT_EQ(exact.outer.size(), 24u);
  const double perimeter = 4 * 30.0;
  for (const double tolerance : {0.5, 1.0, 1.5, 3.0}) {
    const io::InsideSimplification s = io::simplify_inside(exact, tolerance);
    EXPECT_TRUE(valid(s.polygon)) << tolerance;
    EXPECT_LE(area_outside(s.polygon, exact), 1e-9) << tolerance;
    EXPECT_LE(area(s.polygon), area(exact)) << tolerance;
    EXPECT_GE(area(s.polygon), area(exact) - tolerance * perimeter) << tolerance;
    EXPECT_NEAR(s.area_removed, area(exact) - area(s.polygon), 1e-9);
    if (tolerance >= 1.0) {
      EXPECT_LE(s.polygon.outer.size(), 8u) << tolerance;  // of 24: the stairs became about one edge
    }
  }
  EXPECT_EQ(io::simplify_inside(exact, 0.0).polygon.outer.size(), exact.outer.size());
}

// Property test on random grids: every component traces to a valid polygon of exactly its
// cells' area containing no obstacle centre; its simplification stays valid and
// inside (no point of an obstacle cell's 8 x 8 lattice in it).
TEST(GridTrace, RandomGridsTraceToValidPolygons) {
  std::uint32_t state = 12345;
  const auto next = [&] {
    state = state * 1664525u + 1013904223u;
    return state >> 8;
  };
  int polygons = 0;
  for (int trial = 0; trial < 60; ++trial) {
    io::OccupancyGrid g;
    g.width = 12 + static_cast<int>(next() % 10);
    g.height = 12 + static_cast<int>(next() % 10);
    const unsigned obstacle_percent = 25 + next() % 30;
    g.free.resize(static_cast<std::size_t>(g.width) * g.height);
    for (auto& f : g.free) f = next() % 100 >= obstacle_percent ? 1 : 0;
    const io::GridComponents c = io::label_components(g);
    for (std::size_t id = 0; id < c.components.size(); ++id) {
      const Polygon p = io::trace_component(c, g.width, g.height, static_cast<int>(id));
      ASSERT_EQ(validity(p), "Geometry is valid") << "trial " << trial << " component " << id;
      ASSERT_DOUBLE_EQ(area(p), static_cast<double>(c.components[id].cells));
      EXPECT_EQ(testing::obstacle_centres_inside(g, p), 0u);
      ++polygons;
      if (c.components[id].cells < 20) continue;
      const io::InsideSimplification s = io::simplify_inside(p, 1.5);
      ASSERT_TRUE(valid(s.polygon)) << "trial " << trial << " component " << id;
      EXPECT_LE(area(s.polygon), area(p) + 1e-9);
      EXPECT_EQ(testing::obstacle_points_inside(g, s.polygon, 8), 0u) << "trial " << trial << " component " << id;
    }
  }
  EXPECT_GT(polygons, 200);
}

// Grids whose traced boundary used to give invalid or staircase polygons, imported with
// the default tolerance (one cell): each result is valid, has no obstacle point inside
// and no more area than its cells.
void expect_sound_import(const io::OccupancyGrid& g, const io::GridImport& r, const std::string& what) {
  EXPECT_EQ(validity(r.polygon), "Geometry is valid") << what;
  EXPECT_EQ(testing::obstacle_points_inside(g, r.polygon, 8), 0u) << what;
  EXPECT_LE(area(r.polygon), r.report.free_area + 1e-9) << what;
  EXPECT_GT(area(r.polygon), 0.0) << what;
}

TEST(GridImport, CellsTouchingOnlyAtACornerGiveAValidPolygon) {
  const auto g = grid_from_art({
      "##########",
      "#........#",
      "#...#....#",
      "#....#...#",
      "#...#.#..#",
      "#........#",
      "##########",
  }, 0.05);
  for (const double tolerance : {0.0, 0.05})
    expect_sound_import(g, io::import_grid(g, options(tolerance, 0.06)), "tolerance " + std::to_string(tolerance));
}

TEST(GridImport, AHoleTouchingTheOuterRingGivesAValidPolygon) {
  // The obstacle cell at row 2 touches the outer wall's corner cell diagonally only.
  const auto g = grid_from_art({
      "##########",
      "#.........",
      "#.#.......",
      "#.........",
      "#.........",
      "#.........",
      "##########",
  }, 0.05);
  for (const double tolerance : {0.0, 0.05})
    expect_sound_import(g, io::import_grid(g, options(tolerance, 0.06)), "tolerance " + std::to_string(tolerance));
  const auto touching = grid_from_art({
      "##########",
      "##.......#",
      "#.#......#",
      "#........#",
      "#.....#..#",
      "#......#.#",
      "##########",
  }, 0.05);
  for (const double tolerance : {0.0, 0.05})
    expect_sound_import(touching, io::import_grid(touching, options(tolerance, 0.06)),
                        "touching, tolerance " + std::to_string(tolerance));
}

TEST(GridImport, OneCellSpursGiveAValidPolygon) {
  // An obstacle spur into the room (row 3) and a free spur into the wall (top row).
  const auto g = grid_from_art({
      "####.#####",
      "#........#",
      "#........#",
      "#####....#",
      "#........#",
      "#........#",
      "##########",
  }, 0.05);
  for (const double tolerance : {0.0, 0.05}) {
    const io::GridImport r = io::import_grid(g, options(tolerance, 0.06));
    expect_sound_import(g, r, "tolerance " + std::to_string(tolerance));
  }
}

// A 30 x 30 cell room walled all round whose lower-left part is cut off by a wall at 45
// degrees (cells with column + row < 21 are obstacles): one free component below the diagonal.
std::vector<std::string> diagonal_room_art() {
  std::vector<std::string> art;
  const int n = 30;
  for (int r = 0; r < n; ++r) {
    std::string row(n, '.');
    for (int c = 0; c < n; ++c)
      if (r == 0 || c == 0 || r == n - 1 || c == n - 1 || c + r < 21) row[c] = '#';
    art.push_back(row);
  }
  return art;
}

// A wall at 45 degrees is a staircase of 0.05 m faces when traced; straightened with a
// tolerance of one cell it is one face of its full length (about 1.4 m), and the free area
// given up is at most a band one cell wide along it.
TEST(GridImport, ADiagonalWallIsStraightenedIntoOneFace) {
  const std::vector<std::string> art = diagonal_room_art();
  const double cell = 0.05;
  const auto g = grid_from_art(art, cell);  // one free component: the room below the diagonal
  // No robot radius: no reachable-region cut, whose arcs at the room's corners would add faces.
  const io::GridImport exact = io::import_grid(g, options(0.0, 0.0));
  const io::GridImport r = io::import_grid(g, options(cell, 0.0));
  expect_sound_import(g, r, "straightened");
  EXPECT_GT(exact.report.faces, 30u);  // the staircase
  EXPECT_LE(r.report.faces, 6u);       // four walls and the diagonal (and perhaps one short joint)
  EXPECT_EQ(r.report.faces_traced, exact.report.faces_traced);
  const Ring& ring = r.polygon.outer;
  double longest_diagonal = 0.0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Vec2 d = ring[(i + 1) % ring.size()] - ring[i];
    if (std::abs(d.x()) > 0.5 * d.norm() && std::abs(d.y()) > 0.5 * d.norm()) longest_diagonal = std::max(longest_diagonal, d.norm());
  }
  EXPECT_GT(longest_diagonal, 0.9 * (21 - 2) * cell * std::sqrt(2.0));
  EXPECT_GE(area(r.polygon), area(exact.polygon) - cell * 21 * cell * std::sqrt(2.0));
}

// The default tolerance is 0.05 m (or half the radius), except for cells larger than that
// and smaller than the radius: one cell, which is what straightens their staircases.
TEST(GridImport, TheDefaultToleranceIsOneCellWhereCellsAreSmallerThanTheRobot) {
  EXPECT_DOUBLE_EQ(io::default_simplify(0.05, 0.3), 0.05);  // a ROS map
  EXPECT_DOUBLE_EQ(io::default_simplify(0.025, 0.3), 0.05);
  EXPECT_DOUBLE_EQ(io::default_simplify(0.1, 0.3), 0.1);
  EXPECT_DOUBLE_EQ(io::default_simplify(0.25, 0.3), 0.25);
  EXPECT_DOUBLE_EQ(io::default_simplify(0.3, 0.3), 0.05);  // not below the radius: as before
  EXPECT_DOUBLE_EQ(io::default_simplify(0.5, 0.3), 0.05);  // Moving AI cells of 0.5 m
  EXPECT_DOUBLE_EQ(io::default_simplify(0.03, 0.08), 0.04);
  EXPECT_DOUBLE_EQ(io::default_simplify(0.05, 0.08), 0.05);
  EXPECT_DOUBLE_EQ(io::default_simplify(0.07, 0.08), 0.07);
  EXPECT_DOUBLE_EQ(io::default_simplify(0.25, 0.0), 0.05);  // no robot: no cell rule

  // The same diagonal room at cells of 0.2 m for a robot of 0.3 m: by default one face for
  // the diagonal; with 0.05 m (the old default) the staircase stays.
  const std::vector<std::string> art = diagonal_room_art();
  const double cell = 0.2;
  const auto g = grid_from_art(art, cell);
  io::GridImportOptions by_default;
  by_default.robot_radius = 0.3;
  const io::GridImport r = io::import_grid(g, by_default);
  const io::GridImport old = io::import_grid(g, options(0.05, 0.3));
  EXPECT_DOUBLE_EQ(r.report.simplify, cell);
  expect_sound_import(g, r, "default tolerance");
  EXPECT_GT(old.report.faces, 30u);
  EXPECT_LT(r.report.faces, old.report.faces / 3);
}

TEST(OccupancyGrid, PlacementRoundTripsAndFindsCells) {
  io::OccupancyGrid g;
  g.width = 4;
  g.height = 3;
  g.cell_size = 0.5;
  g.origin = {1.0, 2.0};
  g.yaw = std::acos(-1.0) / 2.0;  // 90 degrees: columns run along +y
  g.free.assign(12, 1);
  const Vec2 w = g.to_world(Vec2(2.0, 1.0));
  EXPECT_NEAR(w.x(), 1.0 - 0.5, 1e-12);
  EXPECT_NEAR(w.y(), 2.0 + 1.0, 1e-12);
  const Vec2 back = g.to_grid(w);
  EXPECT_NEAR(back.x(), 2.0, 1e-12);
  EXPECT_NEAR(back.y(), 1.0, 1e-12);
  const auto cell = g.cell_at(g.to_world(Vec2(3.5, 2.5)));
  ASSERT_TRUE(cell.has_value());
  EXPECT_EQ(cell->col, 3);
  EXPECT_EQ(cell->row, 2);
  EXPECT_FALSE(g.cell_at(g.to_world(Vec2(4.5, 0.5))).has_value());
}

}  // namespace
}  // namespace surecover
