// Purpose: safe and unsafe actions as in Fig. 3 (planner/motion/safe_action.h).
#include "planner/motion/safe_action.h"

#include "planner/geometry/environment.h"

#include <gtest/gtest.h>

#include <numbers>
#include <stdexcept>

namespace surecover {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

struct World {
  explicit World(const Polygon& p) : env(Environment::from_polygon(p)), cs(ConfigurationSpace::build(env, 0.3)), rays(cs) {}
  Environment env;
  ConfigurationSpace cs;
  RayShooter rays;
  // The face of C lying on the line y = `y` (bottom face: y = 0.3).
  int face_at_y(double y) const {
    for (std::size_t i = 0; i < cs.faces().size(); ++i)
      if (std::abs(cs.faces()[i].a.y() - y) < 1e-9 && std::abs(cs.faces()[i].b.y() - y) < 1e-9) return static_cast<int>(i);
    return -1;
  }
  StateSegment bottom(double x0, double x1) const {
    const int f = face_at_y(0.3);
    return {{x0, 0.3}, {x1, 0.3}, cs.faces()[static_cast<std::size_t>(f)].inward_normal(), f};
  }
};

Polygon room(double w, double h) {
  Polygon p;
  p.outer = {{0, 0}, {w, 0}, {w, h}, {0, h}};
  return p;
}

TEST(SafeAction, StraightAcrossARoomIsSafeAndWidensByTheError) {
  const World w(room(10, 5));
  const double theta = 1 * kDeg;
  const auto t = next_possible_states(w.rays, w.bottom(4.0, 5.0), std::numbers::pi / 2, theta);
  ASSERT_TRUE(t);
  EXPECT_EQ(t->face, w.face_at_y(4.7));
  const double spread = 4.4 * std::tan(theta);
  EXPECT_NEAR(t->p.x(), 5.0 + spread, 1e-9);  // p' = ShootRay(q, u - theta)
  EXPECT_NEAR(t->q.x(), 4.0 - spread, 1e-9);  // q' = ShootRay(p, u + theta)
  // Convention: q' - p' rotated counter-clockwise points into C (downwards here).
  EXPECT_LT(left_normal(t->q - t->p).y(), 0.0);
}

TEST(SafeAction, LandingOnTwoFacesIsUnsafe) {
  // Fig. 3 right: the extremal rays end on different faces (around a corner).
  const World w(room(10, 5));
  const double theta = 2 * kDeg;
  // Aimed at the top-right corner region: one ray hits the right wall, the other the top.
  const Vec2 corner(9.7, 4.7);
  const StateSegment from = w.bottom(6.0, 6.5);
  const double u = angle_of(corner - Vec2(6.25, 0.3));
  EXPECT_FALSE(next_possible_states(w.rays, from, u, theta));
  // The same direction from a known point lands safely on one face when aimed well away.
  EXPECT_TRUE(next_possible_states(w.rays, w.bottom(6.0, 6.5), std::numbers::pi / 2, theta));
}

TEST(SafeAction, AnObstacleInsideTheSweptQuadrilateralIsUnsafe) {
  // A small pillar between the extremal rays: both rays reach the top face, but robots in
  // between would stop at the pillar.
  Polygon p = room(10, 10);
  p.holes.push_back({{4.9, 5}, {5.1, 5}, {5.1, 5.2}, {4.9, 5.2}});
  const World w(p);
  const StateSegment from = w.bottom(3.0, 7.0);
  EXPECT_FALSE(next_possible_states(w.rays, from, std::numbers::pi / 2, 0.5 * kDeg));
  // Without the pillar the same step is safe.
  const World open(room(10, 10));
  EXPECT_TRUE(next_possible_states(open.rays, open.bottom(3.0, 7.0), std::numbers::pi / 2, 0.5 * kDeg));
}

TEST(SafeAction, ClearRegionsAreTrianglesOrQuadrilaterals) {
  Polygon p = room(10, 10);
  p.holes.push_back({{4.9, 5}, {5.1, 5}, {5.1, 5.2}, {4.9, 5.2}});
  const World w(p);
  const Vec2 around[] = {{1, 1}, {9, 1}, {9, 9}, {1, 9}, {0.5, 5}};  // counter-clockwise, the pillar inside
  const Vec2 beside[] = {{1, 1}, {3, 1}, {3, 3}, {1, 3}};
  EXPECT_FALSE(region_is_clear(w.rays, around, 4, 1e-9, -1, -1));
  EXPECT_TRUE(region_is_clear(w.rays, beside, 4, 1e-9, -1, -1));
  EXPECT_TRUE(region_is_clear(w.rays, beside, 3, 1e-9, -1, -1));
  EXPECT_THROW(region_is_clear(w.rays, around, 5, 1e-9, -1, -1), std::invalid_argument);
  EXPECT_THROW(region_is_clear(w.rays, around, 2, 1e-9, -1, -1), std::invalid_argument);
}

TEST(SafeAction, HeadingsOutOfCAreUnsafe) {
  const World w(room(10, 5));
  const StateSegment from = w.bottom(4.0, 5.0);
  EXPECT_FALSE(next_possible_states(w.rays, from, -std::numbers::pi / 2, 1 * kDeg));
  EXPECT_FALSE(next_possible_states(w.rays, from, 0.5 * kDeg, 1 * kDeg));  // grazing the face
}

TEST(SafeAction, KnownStartIsASegmentOfLengthZero) {
  const World w(room(10, 5));
  const StateSegment from = w.bottom(5.0, 5.0);
  const auto t = next_possible_states(w.rays, from, std::numbers::pi / 2, 1 * kDeg);
  ASSERT_TRUE(t);
  EXPECT_NEAR((t->q - t->p).norm(), 2 * 4.4 * std::tan(1 * kDeg), 1e-9);
}

TEST(SafeAction, ExtremalRaysSplitByAReflexCornerAreUnsafe) {
  // An L-shaped room: from the bottom, aim past the inner corner so that the extremal
  // rays pass on both sides of it.
  Polygon p;
  p.outer = {{0, 0}, {6, 0}, {6, 3}, {3, 3}, {3, 6}, {0, 6}};
  const World w(p);
  const StateSegment from = w.bottom(1.0, 5.0);
  EXPECT_FALSE(next_possible_states(w.rays, from, std::numbers::pi / 2, 1 * kDeg));
}

// A pillar [4.5, 5.5] x [6, 7] in a 10 x 10 room: its lower left corner (4.5, 6) is a reflex
// vertex of W, so dC has an arc of radius 0.3 about it, from angle 180 to 270 degrees.
struct PillarCorner {
  PillarCorner() : w(with_pillar()) {
    for (std::size_t k = 0; k < w.cs.arcs().size(); ++k)
      if ((w.cs.arcs()[k].centre - Vec2(4.5, 6)).norm() < 1e-9) arc = static_cast<int>(w.cs.faces().size() + k);
  }
  static Polygon with_pillar() {
    Polygon p = room(10, 10);
    p.holes.push_back({{4.5, 6}, {4.5, 7}, {5.5, 7}, {5.5, 6}});
    return p;
  }
  World w;
  int arc = -1;  // its primitive id
};

TEST(SafeAction, RaysIntoAConvexCornerLandOnItsArcBetweenTheExtremalRays) {
  const PillarCorner c;
  ASSERT_GE(c.arc, 0);
  ASSERT_TRUE(c.w.cs.is_arc(c.arc));
  const Arc& arc = c.w.cs.arc_of(c.arc);
  const double theta = 0.5 * kDeg;
  const StateSegment from = c.w.bottom(4.34, 4.36);
  const auto t = next_possible_states(c.w.rays, from, std::numbers::pi / 2, theta);
  ASSERT_TRUE(t);
  EXPECT_EQ(t->face, c.arc);
  EXPECT_NEAR((t->p - arc.centre).norm(), 0.3, 1e-9);
  EXPECT_NEAR((t->q - arc.centre).norm(), 0.3, 1e-9);
  // p' comes first along the arc (clockwise about the corner).
  const double sp = arc.arc_length_of(t->p);
  const double sq = arc.arc_length_of(t->q);
  EXPECT_LT(sp, sq);
  // Every ray of the step, from any start and with any admissible heading, first meets dC
  // on the sub-arc from p' to q'.
  for (int i = 0; i <= 10; ++i) {
    for (int k = 0; k <= 10; ++k) {
      const Vec2 x = from.p + 0.1 * i * (from.q - from.p);
      const auto hit = c.w.rays.shoot(x, std::numbers::pi / 2 + theta * (0.2 * k - 1.0));
      ASSERT_TRUE(hit);
      ASSERT_EQ(c.w.cs.primitive_id(hit->primitive), c.arc);
      const double s = arc.arc_length_of(hit->point);
      EXPECT_GE(s, sp - 1e-9);
      EXPECT_LE(s, sq + 1e-9);
    }
  }
}

TEST(SafeAction, FromASubArcOnlyHeadingsAwayFromTheCornerAreSafe) {
  const PillarCorner c;
  const Arc& arc = c.w.cs.arc_of(c.arc);
  const double theta = 0.5 * kDeg;
  const auto landed = next_possible_states(c.w.rays, c.w.bottom(4.34, 4.36), std::numbers::pi / 2, theta);
  ASSERT_TRUE(landed);
  const Vec2 middle = arc.point_at_length(0.5 * (arc.arc_length_of(landed->p) + arc.arc_length_of(landed->q)));
  const StateSegment on_arc{landed->p, landed->q, (middle - arc.centre) / 0.3, c.arc};
  // Straight down, back to the bottom face: away from the corner at every state.
  const auto back = next_possible_states(c.w.rays, on_arc, -std::numbers::pi / 2, theta);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->face, c.w.face_at_y(0.3));
  // Towards the pillar (up and right): into the corner's circle, refused.
  EXPECT_FALSE(next_possible_states(c.w.rays, on_arc, std::numbers::pi / 4, theta));
  // Along the tangent at one end of the sub-arc: the other end's radial is against it.
  const double along = angle_of(left_normal(landed->p - arc.centre));
  EXPECT_FALSE(next_possible_states(c.w.rays, on_arc, along, theta));
}

}  // namespace
}  // namespace surecover
