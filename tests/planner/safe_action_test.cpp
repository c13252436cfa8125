// Purpose: safe and unsafe actions as in Fig. 3 (planner/motion/safe_action.h).
#include "planner/motion/safe_action.h"

#include "planner/geometry/environment.h"

#include <gtest/gtest.h>

#include <numbers>
#include <optional>
#include <stdexcept>
#include <vector>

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

// A room with pillars, a wall stub and a convex corner: fans from several sources meet
// faces, arcs, occluders and corners.
Polygon cluttered_room() {
  Polygon p;
  p.outer = {{0, 0}, {12, 0}, {12, 4}, {9, 4}, {9, 8}, {0, 8}};
  p.holes.push_back({{3, 3}, {3.4, 3}, {3.4, 3.4}, {3, 3.4}});
  p.holes.push_back({{6, 5}, {7.5, 5}, {7.5, 5.2}, {6, 5.2}});
  p.holes.push_back({{1.5, 6}, {1.7, 6}, {1.7, 6.2}, {1.5, 6.2}});
  return p;
}

// The headings of a landing fan (theta/2 apart), every third first, as the graph asks them.
std::vector<double> fan_order(double theta, std::vector<double>* fan) {
  for (double rel = -std::numbers::pi / 2 + theta + 1e-6 + 0.25 * theta; rel < std::numbers::pi / 2 - theta - 1e-6;
       rel += 0.5 * theta)
    fan->push_back(rel);
  std::vector<double> order;
  for (const bool anchors : {true, false})
    for (std::size_t k = 0; k < fan->size(); ++k)
      if ((k % 3 == 0 || k + 1 == fan->size()) == anchors) order.push_back((*fan)[k]);
  return order;
}

// Sources on every face, and on every arc, of dC: short ones and long ones.
std::vector<StateSegment> sources_of(const World& w) {
  std::vector<StateSegment> sources;
  for (std::size_t f = 0; f < w.cs.faces().size(); ++f) {
    const Face& face = w.cs.faces()[f];
    for (const double share : {0.02, 0.3}) {
      const double len = std::min(share * face.length(), 0.5);
      const Vec2 mid = 0.5 * (face.a + face.b);
      sources.push_back({mid - 0.5 * len * face.unit(), mid + 0.5 * len * face.unit(), face.inward_normal(), static_cast<int>(f)});
    }
  }
  for (std::size_t k = 0; k < w.cs.arcs().size(); ++k) {
    const Arc& arc = w.cs.arcs()[k];
    const double s = 0.5 * arc.length();
    const Vec2 middle = arc.point_at_length(s);
    sources.push_back({arc.point_at_length(s - 0.01), arc.point_at_length(s + 0.01), (middle - arc.centre) / arc.radius,
                       static_cast<int>(w.cs.faces().size() + k)});
  }
  return sources;
}

// Asks every source of `w` its landing fan through one SafeActionsFrom each, in the graph's
// order; fn(from, u, answer, bracketed: answered without a ray). Returns the headings asked
// and, in `bracketed`, how many were answered without a ray.
template <typename Fn>
std::size_t ask_fans(const World& w, double theta, std::size_t* bracketed, Fn&& fn) {
  std::size_t asked = 0;
  for (const StateSegment& from : sources_of(w)) {
    SafeActionsFrom actions(w.rays, from, theta);
    std::vector<double> fan;
    for (const double rel : fan_order(theta, &fan)) {
      const double u = angle_of(from.inward) + rel;
      const std::size_t before = actions.bracketed();
      const auto answer = actions(u);
      fn(from, u, answer, actions.bracketed() > before);
    }
    EXPECT_EQ(actions.tested() + actions.bracketed(), fan.size());
    asked += fan.size();
    *bracketed += actions.bracketed();
  }
  return asked;
}

TEST(SafeActionsFrom, AnswersAsNextPossibleStatesToTheBitWithFewerShots) {
  const World w(cluttered_room());
  for (const double theta : {0.5 * kDeg, 2 * kDeg}) {
    std::size_t bracketed = 0;
    const std::size_t asked = ask_fans(w, theta, &bracketed, [&](const StateSegment& from, double u,
                                                                 const std::optional<Transition>& got, bool) {
      const auto want = next_possible_states(w.rays, from, u, theta);
      ASSERT_EQ(got.has_value(), want.has_value()) << "face " << from.face << " heading " << u;
      if (!want) return;
      EXPECT_EQ(got->face, want->face);
      EXPECT_EQ(got->p.x(), want->p.x());
      EXPECT_EQ(got->p.y(), want->p.y());
      EXPECT_EQ(got->q.x(), want->q.x());
      EXPECT_EQ(got->q.y(), want->q.y());
    });
    // Most safe headings of a fan land on the same face as their neighbours.
    EXPECT_GT(bracketed, asked / 4) << "theta " << theta;
  }
}

TEST(SafeActionsFrom, BracketedLandingsHoldEveryExecution) {
  const World w(cluttered_room());
  const double theta = 1.5 * kDeg;
  std::size_t checked = 0, on_arcs = 0, bracketed = 0;
  ask_fans(w, theta, &bracketed, [&](const StateSegment& from, double u, const std::optional<Transition>& t,
                                     bool without_ray) {
    if (!t || !without_ray) return;
    // Executions shot one by one: starts across the segment, headings across the range.
    for (int i = 0; i <= 8; ++i)
      for (int k = 0; k <= 8; ++k) {
        const Vec2 x = from.p + 0.125 * i * (from.q - from.p);
        const auto hit = w.rays.shoot(x, u + theta * (0.25 * k - 1.0));
        ASSERT_TRUE(hit);
        ASSERT_EQ(w.cs.primitive_id(hit->primitive), t->face);
        // Where along the face or arc (metres from its start) the hit and the landing lie.
        const auto along = [&](const Vec2& point) {
          if (w.cs.is_arc(t->face)) return w.cs.arc_of(t->face).arc_length_of(point);
          const Face& g = w.cs.faces()[static_cast<std::size_t>(t->face)];
          return g.unit().dot(point - g.a);
        };
        EXPECT_GE(along(hit->point), along(t->p) - 1e-9);
        EXPECT_LE(along(hit->point), along(t->q) + 1e-9);
        ++checked;
        if (w.cs.is_arc(t->face)) ++on_arcs;
      }
  });
  EXPECT_GT(checked, 0u);
  EXPECT_GT(on_arcs, 0u);  // landings on the arcs of the room's convex corners are bracketed too
}

TEST(SafeActionsFrom, SafeHeadingsFarApartDoNotBracketAnOccluderBetweenThem) {
  // A pillar straight above the source: headings 15 degrees either side pass it and are
  // safe, straight up is not. 30 degrees apart bracket nothing: straight up is shot.
  Polygon p = room(10, 5);
  p.holes.push_back({{4.95, 2.5}, {5.05, 2.5}, {5.05, 2.6}, {4.95, 2.6}});
  const World w(p);
  const double theta = 1 * kDeg;
  const StateSegment from = w.bottom(4.95, 5.05);
  SafeActionsFrom actions(w.rays, from, theta);
  ASSERT_TRUE(actions(std::numbers::pi / 2 - 15 * kDeg));
  ASSERT_TRUE(actions(std::numbers::pi / 2 + 15 * kDeg));
  EXPECT_FALSE(actions(std::numbers::pi / 2));
  EXPECT_EQ(actions.bracketed(), 0u);
  EXPECT_EQ(actions.tested(), 3u);
}

}  // namespace
}  // namespace surecover
