// Purpose: ShootRay against brute force: the independent simulator's exact disk contact
// (planner/cspace/ray_shooter.h).
#include "planner/cspace/ray_shooter.h"

#include "io/map_reader.h"
#include "planner/graph/layers.h"
#include "sim/disk_simulator.h"
#include "support/claimed_plan.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace surecover {
namespace {

sim::World world_of(const Environment& env) {
  sim::World w;
  w.rings.push_back(testing::to_sim(env.polygon().outer));
  for (const Ring& h : env.polygon().holes) w.rings.push_back(testing::to_sim(h));
  return w;
}

TEST(RayShooter, SquareRoomHitsTheOppositeFace) {
  const Environment env = io::read_map(testing::repo_path("maps/small/square.yaml")).environment;
  const ConfigurationSpace cs = ConfigurationSpace::build(env, 0.3);
  const RayShooter rays(cs);
  const auto hit = rays.shoot({2.0, 0.3}, std::numbers::pi / 2);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->point.y(), 3.7, 1e-12);
  EXPECT_NEAR(hit->distance, 3.4, 1e-12);
  EXPECT_TRUE(hit->primitive.is_face());
  // Into the wall it stands on: blocked at once.
  const auto blocked = rays.shoot({2.0, 0.3}, -std::numbers::pi / 2);
  ASSERT_TRUE(blocked);
  EXPECT_NEAR(blocked->distance, 0.0, 1e-12);
  // Along the wall: slides to the corner.
  const auto along = rays.shoot({2.0, 0.3}, 0.0);
  ASSERT_TRUE(along);
  EXPECT_NEAR(along->point.x(), 3.7, 1e-12);
}

TEST(RayShooter, TieAtASharedCornerGoesToTheLowerFaceAndOutsideRaysMayMiss) {
  // C of the 4 m square room is [0.3, 3.7]^2: a ray from its centre through a corner
  // meets both faces there at the same distance; the lower face index wins (the grid walk
  // visits primitives in no particular order, the choice must not depend on it).
  const Environment env = io::read_map(testing::repo_path("maps/small/square.yaml")).environment;
  const ConfigurationSpace cs = ConfigurationSpace::build(env, 0.3);
  const RayShooter rays(cs);
  for (const double angle : {0.25, 0.75, -0.25, -0.75}) {
    const auto hit = rays.shoot({2.0, 2.0}, angle * std::numbers::pi);
    ASSERT_TRUE(hit) << angle;
    EXPECT_NEAR(hit->distance, 1.7 * std::sqrt(2.0), 1e-9) << angle;
    ASSERT_TRUE(hit->primitive.is_face());
    int lowest = -1;  // the lowest index among faces ending within 1e-9 of the hit
    for (std::size_t i = 0; i < cs.faces().size() && lowest < 0; ++i) {
      const Face& f = cs.faces()[i];
      if ((f.a - hit->point).norm() < 1e-9 || (f.b - hit->point).norm() < 1e-9) lowest = static_cast<int>(i);
    }
    EXPECT_EQ(hit->primitive.index, lowest) << angle;
  }
  // From outside C and pointing away from it: nothing is hit (the walk starts nowhere).
  EXPECT_FALSE(rays.shoot({-10.0, 2.0}, std::numbers::pi));
  // From outside, pointing at it: the first outward crossing is on the far side.
  const auto through = rays.shoot({-10.0, 2.0}, 0.0);
  ASSERT_TRUE(through);
  EXPECT_NEAR(through->point.x(), 3.7, 1e-9);
}

TEST(RayShooter, ReflexCornerIsHitOnItsArc) {
  const Environment env = io::read_map(testing::repo_path("maps/small/l_shape.yaml")).environment;
  const ConfigurationSpace cs = ConfigurationSpace::build(env, 0.3);
  const RayShooter rays(cs);
  ASSERT_EQ(cs.arcs().size(), 1u);
  const Vec2 c = cs.arcs()[0].centre;
  // Aim from the far wall straight at the reflex vertex: stops rho before it, on the arc.
  const Vec2 from(0.3, 0.3);
  const auto hit = rays.shoot(from, angle_of(c - from));
  ASSERT_TRUE(hit);
  EXPECT_FALSE(hit->primitive.is_face());
  EXPECT_NEAR((hit->point - c).norm(), 0.3, 1e-9);
}

// Random rays from random points of dC into C, on every test map and paper map.
TEST(RayShooter, AgreesWithTheSimulatorsExactContact) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int checked = 0;
  for (const char* map : {"maps/small/l_shape.yaml", "maps/small/room_with_hole.yaml",
                          "maps/small/tiny_faces.yaml", "maps/small/hole_touching_wall.yaml",
                          "maps/maze.yaml", "maps/cave.yaml", "maps/simple.yaml"}) {
    const Environment env = io::read_map(testing::repo_path(map)).environment;
    const ConfigurationSpace cs = ConfigurationSpace::build(env, 0.3);
    const RayShooter rays(cs);
    const sim::World world = world_of(env);
    for (int k = 0; k < 400; ++k) {
      const Face& f = cs.faces()[static_cast<std::size_t>(unit(rng) * static_cast<double>(cs.faces().size()))];
      const Vec2 x = f.a + (0.02 + 0.96 * unit(rng)) * (f.b - f.a);
      // A heading strictly into C: within 85 degrees of the inward normal.
      const double u = angle_of(f.inward_normal()) + (unit(rng) - 0.5) * 2 * 85 * std::numbers::pi / 180;
      const auto hit = rays.shoot(x, u);
      ASSERT_TRUE(hit) << map;
      const sim::Point contact = sim::drive_until_contact(world, 0.3, testing::to_sim(x), u);
      const double error = std::hypot(contact.x - hit->point.x(), contact.y - hit->point.y());
      EXPECT_LT(error, 1e-7) << map << " from (" << x.x() << ", " << x.y() << ") heading " << u;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 7 * 400);
}

}  // namespace
}  // namespace surecover
