// Purpose: tests of drive_until_contact against hand-computed contacts and an independent swept-distance check.
#include "sim/disk_simulator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

namespace surecover::sim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRadius = 0.3;
constexpr double kExact = 1e-12;  // metres: agreement expected of analytic contacts

using Ring = std::vector<Point>;

Ring reversed(Ring ring) {
  std::reverse(ring.begin(), ring.end());
  return ring;
}

Ring closed(Ring ring) {
  ring.push_back(ring.front());
  return ring;
}

// 10 x 10 room, counter-clockwise.
Ring square_room() { return {{0, 0}, {10, 0}, {10, 10}, {0, 10}}; }

// L-shaped room (counter-clockwise) with its only reflex vertex at (4, 4).
Ring l_room() { return {{0, 0}, {10, 0}, {10, 4}, {4, 4}, {4, 10}, {0, 10}}; }

// 2 x 2 hole centred in the square room, clockwise.
Ring centre_hole() { return {{4, 4}, {4, 6}, {6, 6}, {6, 4}}; }

void expect_point_near(Point actual, Point expected, double tolerance) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
}

double distance(Point a, Point b) { return std::hypot(a.x - b.x, a.y - b.y); }

double distance_to_segment(Point x, Point a, Point b) {
  const double ex = b.x - a.x, ey = b.y - a.y;
  const double length_sq = ex * ex + ey * ey;
  const double s =
      length_sq > 0 ? std::clamp(((x.x - a.x) * ex + (x.y - a.y) * ey) / length_sq, 0.0, 1.0) : 0.0;
  return std::hypot(x.x - a.x - s * ex, x.y - a.y - s * ey);
}

double orientation(Point a, Point b, Point c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// Distance between closed segments ab and cd (0 if they cross).
double segment_distance(Point a, Point b, Point c, Point d) {
  const double o1 = orientation(a, b, c), o2 = orientation(a, b, d);
  const double o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) {
    return 0.0;
  }
  return std::min({distance_to_segment(a, c, d), distance_to_segment(b, c, d),
                   distance_to_segment(c, a, b), distance_to_segment(d, a, b)});
}

// Smallest distance from the swept centre segment [from, to] to any edge of W.
double clearance(const World& world, Point from, Point to) {
  double best = std::numeric_limits<double>::infinity();
  for (const Ring& ring : world.rings) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      best = std::min(best, segment_distance(from, to, ring[i], ring[(i + 1) % ring.size()]));
    }
  }
  return best;
}

TEST(DiskSimulator, DrivesAcrossSquareRoomFromWallTouchingStart) {
  const World world{{square_room()}};
  expect_point_near(drive_until_contact(world, kRadius, {5, 0.3}, kPi / 2), {5, 9.7}, kExact);
  expect_point_near(drive_until_contact(world, kRadius, {0.3, 2}, 0.0), {9.7, 2}, kExact);
}

TEST(DiskSimulator, SlantedDriveHitsTheSideWallAtTheTrigonometricPoint) {
  const World world{{square_room()}};
  const double heading = kPi / 3;  // 60 degrees: reaches x = 9.7 before y = 9.7
  const Point contact = drive_until_contact(world, kRadius, {5, 0.3}, heading);
  expect_point_near(contact, {9.7, 0.3 + 4.7 * std::tan(heading)}, kExact);
}

TEST(DiskSimulator, DiagonalIntoConvexCornerTouchesBothWalls) {
  const World world{{square_room()}};
  const Point contact = drive_until_contact(world, kRadius, {5, 5}, kPi / 4);
  expect_point_near(contact, {9.7, 9.7}, kExact);
  EXPECT_NEAR(10 - contact.x, kRadius, kExact);
  EXPECT_NEAR(10 - contact.y, kRadius, kExact);
}

TEST(DiskSimulator, StopsOnTheReflexVertexCircle) {
  const World world{{l_room()}};
  // Centre moves up along x = 3.8, 0.2 left of the reflex vertex (4, 4): the body touches the
  // vertex when (0.2)^2 + (4 - y)^2 = 0.3^2, i.e. y = 4 - sqrt(0.05).
  const Point contact = drive_until_contact(world, kRadius, {3.8, 0.3}, kPi / 2);
  expect_point_near(contact, {3.8, 4 - std::sqrt(0.05)}, kExact);
  EXPECT_NEAR(distance(contact, {4, 4}), kRadius, kExact);
}

TEST(DiskSimulator, StopsOnTheReflexVertexCircleAtAnAngle) {
  const World world{{l_room()}};
  // From (1, 1) at 45 degrees the centre line y = x passes through the vertex (4, 4): the
  // contact is one radius before it along the line.
  const Point contact = drive_until_contact(world, kRadius, {1, 1}, kPi / 4);
  const double back = kRadius / std::sqrt(2.0);
  expect_point_near(contact, {4 - back, 4 - back}, kExact);
}

TEST(DiskSimulator, HoleInTheMiddleStopsTheDisk) {
  const World world{{square_room(), centre_hole()}};
  expect_point_near(drive_until_contact(world, kRadius, {5, 0.3}, kPi / 2), {5, 3.7}, kExact);
  expect_point_near(drive_until_contact(world, kRadius, {0.3, 5}, 0.0), {3.7, 5}, kExact);
  expect_point_near(drive_until_contact(world, kRadius, {9.7, 5}, kPi), {6.3, 5}, kExact);
  // Off-centre: past the hole's left edge but within the radius of its corner (4, 6).
  const Point contact = drive_until_contact(world, kRadius, {3.9, 9.7}, -kPi / 2);
  expect_point_near(contact, {3.9, 6 + std::sqrt(0.09 - 0.01)}, kExact);
}

TEST(DiskSimulator, MovingAwayFromTheTouchedWallIsFree) {
  const World world{{square_room()}};
  expect_point_near(drive_until_contact(world, kRadius, {5, 0.3}, kPi / 2 + 0.4),
                    {5 - 9.4 * std::tan(0.4), 9.7}, kExact);
  expect_point_near(drive_until_contact(world, kRadius, {5, 0.3}, 1e-9),
                    {9.7, 0.3 + 4.7 * std::tan(1e-9)}, kExact);
}

TEST(DiskSimulator, SlidingAlongTheTouchedWallIsFree) {
  const World world{{square_room()}};
  expect_point_near(drive_until_contact(world, kRadius, {5, 0.3}, 0.0), {9.7, 0.3}, kExact);
  expect_point_near(drive_until_contact(world, kRadius, {5, 0.3}, kPi), {0.3, 0.3}, kExact);
  // Start off by rounding on either side of the touching distance.
  expect_point_near(drive_until_contact(world, kRadius, {5, 0.3 - 1e-13}, 0.0), {9.7, 0.3}, 1e-12);
  expect_point_near(drive_until_contact(world, kRadius, {5, 0.3 + 1e-13}, kPi), {0.3, 0.3}, 1e-12);
}

TEST(DiskSimulator, SlidingAlongASlantedWallIsFree) {
  // Triangle with a hypotenuse of direction (3, 4) / 5; slide along it from the middle.
  const World world{{{{0, 0}, {6, 0}, {6, 8}}}};
  const double heading = std::atan2(4.0, 3.0);
  const Point on_wall{3 + 0.8 * kRadius, 4 - 0.6 * kRadius};  // touches the hypotenuse
  const Point contact = drive_until_contact(world, kRadius, on_wall, heading);
  EXPECT_GT(contact.y, 6.0);  // it slid far, it did not stop at the start
  EXPECT_NEAR(6 - contact.x, kRadius, 1e-9);
}

TEST(DiskSimulator, MovingIntoTheTouchedWallReturnsTheStart) {
  const World world{{square_room()}};
  expect_point_near(drive_until_contact(world, kRadius, {5, 0.3}, -kPi / 2), {5, 0.3}, kExact);
  expect_point_near(drive_until_contact(world, kRadius, {5, 0.3}, -0.01), {5, 0.3}, kExact);
  // A start slightly outside the touching distance stops after the tiny remaining gap.
  const Point near_start = drive_until_contact(world, kRadius, {5, 0.3 + 1e-12}, -kPi / 2);
  expect_point_near(near_start, {5, 0.3}, 1e-14);
  // In the corner, away from one wall but into the other: no motion.
  expect_point_near(drive_until_contact(world, kRadius, {0.3, 0.3}, -kPi / 4), {0.3, 0.3}, kExact);
}

TEST(DiskSimulator, MovingIntoTheTouchedVertexReturnsTheStart) {
  const World world{{l_room()}};
  const Point on_vertex{4 - 0.6 * kRadius, 4 - 0.8 * kRadius};  // touches the vertex (4, 4)
  expect_point_near(drive_until_contact(world, kRadius, on_vertex, std::atan2(0.8, 0.6)), on_vertex,
                    kExact);
}

TEST(DiskSimulator, NearMissOfAVertexPassesAndNearHitStops) {
  const World world{{l_room()}};
  // The vertical line x = 3.7 is exactly one radius left of the reflex vertex (4, 4).
  const double offset = 1e-6;
  const Point missed = drive_until_contact(world, kRadius, {3.7 - offset, 0.3}, kPi / 2);
  expect_point_near(missed, {3.7 - offset, 9.7}, kExact);
  const Point hit = drive_until_contact(world, kRadius, {3.7 + offset, 0.3}, kPi / 2);
  const double dx = kRadius - offset;
  expect_point_near(hit, {3.7 + offset, 4 - std::sqrt(kRadius * kRadius - dx * dx)}, 1e-9);
}

TEST(DiskSimulator, SlidingPastTheEndVertexOfTheTouchedWallIsFree) {
  const World world{{l_room()}};
  // Touching the wall x = 4 (y in [4, 10]) and sliding down past its end vertex (4, 4): the
  // disk grazes the vertex and must not stop there (3.7 is not exact in binary).
  expect_point_near(drive_until_contact(world, kRadius, {3.7, 8}, -kPi / 2), {3.7, 0.3}, kExact);
  expect_point_near(drive_until_contact(world, kRadius, {3.7, 0.3}, kPi / 2), {3.7, 9.7}, kExact);
  // Same along the wall y = 4 (x in [4, 10]) towards and past the vertex.
  expect_point_near(drive_until_contact(world, kRadius, {8, 3.7}, kPi), {0.3, 3.7}, kExact);
}

TEST(DiskSimulator, RingOrientationAndClosingPointDoNotMatter) {
  const std::vector<World> worlds = {
      {{l_room(), centre_hole()}},
      {{reversed(l_room()), reversed(centre_hole())}},
      {{closed(l_room()), closed(centre_hole())}},
      {{closed(reversed(l_room())), closed(reversed(centre_hole()))}},
  };
  // The hole overlaps the L-room's missing square; fine for a ray-casting world.
  const std::vector<std::pair<Point, double>> rays = {
      {{3.8, 0.3}, kPi / 2}, {{1, 1}, kPi / 4}, {{9, 0.3}, 2.5}, {{0.3, 9}, -0.7}, {{2, 2}, 0.2}};
  for (const auto& [from, heading] : rays) {
    const Point reference = drive_until_contact(worlds[0], kRadius, from, heading);
    for (std::size_t w = 1; w < worlds.size(); ++w) {
      SCOPED_TRACE(w);
      expect_point_near(drive_until_contact(worlds[w], kRadius, from, heading), reference, kExact);
    }
  }
}

TEST(DiskSimulator, RandomWalkNeverPenetratesAndAlwaysEndsTouching) {
  // Checked with independent geometry: segment-to-segment distances from the swept centre path.
  const World world{{l_room(), {{1, 1}, {2.5, 1}, {2.5, 1.5}, {1, 2}}, {{6, 1}, {8, 2.5}, {7, 3}}}};
  std::mt19937_64 rng(7);
  Point position{0.3, 0.3};
  int stationary = 0;
  for (int step = 0; step < 2000; ++step) {
    const double heading = static_cast<double>(rng() >> 11) * 0x1.0p-53 * 2 * kPi;
    const Point next = drive_until_contact(world, kRadius, position, heading);
    SCOPED_TRACE(step);
    // Grazes may sink up to the documented 1e-9 x 10 m into a vertex.
    EXPECT_GE(clearance(world, position, next), kRadius - 1e-8);
    EXPECT_NEAR(clearance(world, next, next), kRadius, 1e-9);
    if (distance(position, next) < 1e-12) ++stationary;
    position = next;
  }
  EXPECT_LT(stationary, 1500);  // most random headings from a wall lead away from it
}

TEST(DiskSimulator, ThrowsWhenTheRayNeverHits) {
  const World open_world{{{{0, 0}, {10, 0}}}};  // one wall (a degenerate ring)
  EXPECT_THROW(drive_until_contact(open_world, kRadius, {5, 0.3}, kPi / 2), std::runtime_error);
  EXPECT_NO_THROW(drive_until_contact(open_world, kRadius, {5, 2}, -kPi / 2));
  EXPECT_THROW(drive_until_contact(World{}, kRadius, {0, 0}, 0.0), std::runtime_error);
}

TEST(DiskSimulator, RejectsInvalidArguments) {
  const World world{{square_room()}};
  EXPECT_THROW(drive_until_contact(world, -0.1, {5, 5}, 0.0), std::invalid_argument);
  EXPECT_THROW(drive_until_contact(world, kRadius, {5, 5}, std::nan("")), std::invalid_argument);
}

TEST(ContactIndex, GivesExactlyTheBruteForceContacts) {
  // A room with holes of varied size and a long thin wall, random rays from random
  // wall-touching starts (found with the brute-force query itself).
  const World world{{{{0, 0}, {30, 0}, {30, 20}, {12, 20}, {12, 14}, {11.5, 14}, {11.5, 20}, {0, 20}},
                     {{5, 5}, {5, 6}, {6, 6}, {6, 5}},
                     {{20, 3}, {20, 3.2}, {27, 3.2}, {27, 3}},
                     {{15, 10}, {14, 12}, {17, 13}, {18, 11}}}};
  const ContactIndex index(world, 0.3);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> angle(-3.2, 3.2);
  Point x{1, 0.3};
  int compared = 0;
  for (int k = 0; k < 3000; ++k) {
    const double heading = angle(rng);
    const Point brute = drive_until_contact(world, 0.3, x, heading);
    const Point fast = index.drive_until_contact(x, heading);
    ASSERT_EQ(brute.x, fast.x) << k;
    ASSERT_EQ(brute.y, fast.y) << k;
    x = brute;
    ++compared;
  }
  EXPECT_EQ(compared, 3000);
}

}  // namespace
}  // namespace surecover::sim
