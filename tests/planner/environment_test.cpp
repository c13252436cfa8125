// Purpose: tests of W's validation and normalisation (planner/geometry/environment.h), and
// of the angle helpers of planner/geometry/vec2.h.
#include "planner/geometry/environment.h"
#include "planner/geometry/vec2.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

namespace surecover {
namespace {

Polygon square(double s, bool ccw) {
  Polygon p;
  p.outer = {{0, 0}, {s, 0}, {s, s}, {0, s}};
  if (!ccw) std::reverse(p.outer.begin(), p.outer.end());
  return p;
}

TEST(Environment, OrientsOuterCounterClockwiseAndHolesClockwise) {
  for (const bool ccw : {true, false}) {
    Polygon p = square(10, ccw);
    Ring hole = {{4, 4}, {6, 4}, {6, 6}, {4, 6}};  // counter-clockwise: must be flipped
    if (!ccw) std::reverse(hole.begin(), hole.end());
    p.holes.push_back(hole);
    const Environment env = Environment::from_polygon(p);
    EXPECT_GT(signed_area(env.polygon().outer), 0.0);
    EXPECT_LT(signed_area(env.polygon().holes[0]), 0.0);
    EXPECT_DOUBLE_EQ(env.area(), 96.0);
    for (const WallEdge& e : env.edges()) {  // interior on the left of every edge
      const Vec2 mid = 0.5 * (e.a + e.b);
      const Vec2 inside = mid + 1e-3 * left_normal(e.b - e.a).normalized();
      const bool in_hole = inside.x() > 4 && inside.x() < 6 && inside.y() > 4 && inside.y() < 6;
      EXPECT_FALSE(in_hole);
      EXPECT_TRUE(inside.x() > 0 && inside.x() < 10 && inside.y() > 0 && inside.y() < 10);
    }
  }
}

TEST(Environment, DropsRepeatedAndCollinearPoints) {
  Polygon p;
  p.outer = {{0, 0}, {1, 0}, {1, 0}, {2.5, 0}, {5, 0}, {5, 3}, {5, 3}, {2, 3}, {0, 3}, {0, 1.5}, {0, 0}};
  const Environment env = Environment::from_polygon(p);
  EXPECT_EQ(env.polygon().outer.size(), 4u);
  EXPECT_EQ(env.edges().size(), 4u);
  EXPECT_DOUBLE_EQ(env.area(), 15.0);
}

TEST(Environment, KeepsAHoleTouchingTheWallAtOnePoint) {
  Polygon p = square(6, true);
  p.holes.push_back({{3, 0}, {4, 1}, {3, 2}, {2, 1}});  // diamond with its tip on the wall
  const Environment env = Environment::from_polygon(p);
  EXPECT_NEAR(env.area(), 36.0 - 2.0, 1e-12);
}

TEST(Environment, RejectsInvalidGeometryWithAReason) {
  const auto expect_error = [](const Polygon& p, const std::string& fragment) {
    try {
      Environment::from_polygon(p);
      ADD_FAILURE() << "accepted invalid polygon, expected: " << fragment;
    } catch (const GeometryError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    }
  };
  Polygon bow;
  bow.outer = {{0, 0}, {4, 2.4}, {4, 0}, {0, 3}};
  expect_error(bow, "invalid polygon");
  Polygon two;
  two.outer = {{0, 0}, {1, 1}, {0, 0}};
  expect_error(two, "fewer than 3");
  Polygon nan = square(1, true);
  nan.outer[1].x() = std::numeric_limits<double>::quiet_NaN();
  expect_error(nan, "non-finite");
  Polygon outside = square(4, true);
  outside.holes.push_back({{10, 10}, {11, 10}, {11, 11}, {10, 11}});
  expect_error(outside, "hole 1 reaches outside the outer ring");
  // Only the bounding box is tested first: a hole outside the ring but inside its box is
  // still found by is_valid; a hole vertex exactly on the box (touching the wall) is fine.
  Polygon notch;
  notch.outer = {{0, 0}, {10, 0}, {10, 10}, {6, 10}, {6, 2}, {4, 2}, {4, 10}, {0, 10}};
  Polygon in_notch = notch;
  in_notch.holes.push_back({{4.5, 5}, {5.5, 5}, {5.5, 6}, {4.5, 6}});
  expect_error(in_notch, "interior rings defined outside");
  Polygon touching = square(6, true);
  touching.holes.push_back({{3, 0}, {4, 1}, {3, 2}, {2, 1}});
  EXPECT_NO_THROW(Environment::from_polygon(touching));
  // Found by fuzz_wkt: a far hole vertex overflowed is_valid's integer rescaling.
  Polygon far = square(4, true);
  far.holes.push_back({{1, 1}, {77777777, 2}, {1, 3}});
  expect_error(far, "hole 1 reaches outside the outer ring");
  Polygon overlapping = square(10, true);
  overlapping.holes.push_back({{2, 2}, {5, 2}, {5, 5}, {2, 5}});
  overlapping.holes.push_back({{4, 4}, {7, 4}, {7, 7}, {4, 7}});
  expect_error(overlapping, "invalid polygon");
  Polygon crossing = square(4, true);
  crossing.holes.push_back({{3, 1}, {5, 1}, {5, 2}, {3, 2}});
  expect_error(crossing, "invalid polygon");
  Polygon flat;
  flat.outer = {{0, 0}, {1, 0}, {2, 0}};
  expect_error(flat, "fewer than 3");
}

// wrap_angle skips fmod for angles under 2 pi: the same result to the bit as wrapping every
// angle with fmod, on both sides of every boundary and on random angles.
TEST(WrapAngle, IsFmodWrappingToTheBit) {
  const double pi = std::numbers::pi, two_pi = 2.0 * std::numbers::pi;
  const auto reference = [&](double a) {
    a = std::fmod(a, two_pi);
    if (a <= -pi) a += two_pi;
    if (a > pi) a -= two_pi;
    return a;
  };
  std::vector<double> angles = {0.0, -0.0, 1e-300, -1e-300};
  for (const double edge : {pi, two_pi, 3 * pi, 4 * pi, 100 * pi})
    for (const double sign : {1.0, -1.0})
      for (double a = sign * edge, k = 0; k < 3; ++k) {
        angles.push_back(a);
        angles.push_back(std::nextafter(a, 0.0));
        angles.push_back(std::nextafter(a, sign * INFINITY));
        a = std::nextafter(a, sign * INFINITY);
      }
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> spread(-40.0, 40.0);
  for (int i = 0; i < 100000; ++i) angles.push_back(spread(random));
  for (const double a : angles) {
    const double w = wrap_angle(a), r = reference(a);
    EXPECT_EQ(std::signbit(w), std::signbit(r)) << a;
    EXPECT_EQ(w, r) << a;
    EXPECT_GT(w, -pi) << a;
    EXPECT_LE(w, pi) << a;
  }
  EXPECT_TRUE(std::isnan(wrap_angle(NAN)));
  EXPECT_TRUE(std::isnan(wrap_angle(INFINITY)));
}

}  // namespace
}  // namespace surecover
