// Purpose: plan_coverage end to end: the reference variant gives the same plan, results
// do not depend on threads, start handling, option errors (planner/plan/planner.h).
#include "planner/plan/planner.h"

#include "io/map_reader.h"
#include "support/claimed_plan.h"

#include <gtest/gtest.h>

#include <numbers>

namespace surecover {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

Environment load(const std::string& map) { return io::read_map(testing::repo_path(map)).environment; }

void expect_same_plan(const PlanResult& a, const PlanResult& b) {
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for (std::size_t i = 0; i < a.steps.size(); ++i) {
    ASSERT_EQ(a.steps[i].u, b.steps[i].u) << "step " << i;
    ASSERT_EQ(a.steps[i].to_p, b.steps[i].to_p) << "step " << i;
  }
  EXPECT_EQ(a.start, b.start);
  // Merge-tree and accumulated unions round differently: equal to 1e-6 of the map.
  EXPECT_NEAR(a.ccr_area, b.ccr_area, 1e-6 * a.free_area);
}

TEST(Planner, ReferenceVariantGivesThePaperPipelinesPlanAndRegion) {
  for (const auto& [map, theta] : {std::pair{"maps/small/square.yaml", 1.0},
                                   std::pair{"maps/small/l_shape.yaml", 2.0},
                                   std::pair{"maps/small/two_rooms_door.yaml", 1.5}}) {
    PlannerOptions options;
    options.theta_max = theta * kDeg;
    options.graph.kind = GraphKind::kPaper;
    options.route.router = RouterKind::kPaper;
    const Environment env = load(map);
    const PlanResult fast = plan_coverage(env, options);
    EXPECT_EQ(fast.graph, GraphKind::kPaper);
    EXPECT_EQ(fast.router, RouterKind::kPaper);
    options.graph.kind = GraphKind::kAdaptive;  // --reference overrides both
    options.route.router = RouterKind::kTour;
    options.reference = true;
    const PlanResult reference = plan_coverage(env, options);
    SCOPED_TRACE(map);
    expect_same_plan(fast, reference);
    EXPECT_GT(fast.coverage_ratio, 0.5);
  }
}

TEST(Planner, ResultsDoNotDependOnTheThreadCount) {
  const Environment env = load("maps/small/room_with_hole.yaml");
  PlannerOptions options;
  options.theta_max = 1.5 * kDeg;
  options.threads = 1;
  const PlanResult one = plan_coverage(env, options);
  // 2 and 4 threads: one and three helpers run the foray loop's coverage tests ahead.
  for (const int threads : {2, 4}) {
    options.threads = threads;
    const PlanResult other = plan_coverage(env, options);
    expect_same_plan(one, other);
    EXPECT_EQ(one.ccr_area, other.ccr_area);
    EXPECT_EQ(one.edges, other.edges);
    ASSERT_EQ(one.ccr.size(), other.ccr.size());
    for (std::size_t i = 0; i < one.ccr.size(); ++i) EXPECT_EQ(one.ccr[i].outer, other.ccr[i].outer);
  }
}

TEST(Planner, CoverageFallsAsTheErrorGrows) {
  const Environment env = load("maps/small/room_with_hole.yaml");
  double previous = 1.0;
  for (const double theta : {0.5, 2.0, 4.5}) {
    PlannerOptions options;
    options.theta_max = theta * kDeg;
    const PlanResult r = plan_coverage(env, options);
    EXPECT_LE(r.coverage_ratio, previous + 1e-3) << theta;
    EXPECT_LE(r.ccr_area, r.envelope_area + 1e-9);
    EXPECT_NEAR(r.coverage_ratio, r.ccr_area / r.free_area, 1e-15);
    previous = r.coverage_ratio;
  }
  EXPECT_LT(previous, 0.9);
}

TEST(Planner, GivenStartIsSnappedOrRejected) {
  const Environment env = load("maps/small/square.yaml");
  PlannerOptions options;
  options.start = Vec2(2.0, 0.3 + 5e-7);  // within 1e-6 of dC: snapped
  const PlanResult r = plan_coverage(env, options);
  EXPECT_NEAR(r.start.y(), 0.3, 1e-12);
  ASSERT_FALSE(r.steps.empty());
  EXPECT_NEAR(r.steps.front().from_p.y(), 0.3, 1e-12);
  options.start = Vec2(2.0, 2.0);  // the middle of the room
  EXPECT_THROW(plan_coverage(env, options), GeometryError);
  options.start = Vec2(2.0, 0.1);  // outside C
  EXPECT_THROW(plan_coverage(env, options), GeometryError);
}

TEST(Planner, StartOnNoNodeTakesAFirstStepIntoTheGraph) {
  // A start on the arc around the reflex corner of the L: no node lies there.
  const Environment env = load("maps/small/l_shape.yaml");
  const ConfigurationSpace cs = ConfigurationSpace::build(env, 0.3);
  ASSERT_EQ(cs.arcs().size(), 1u);
  const Arc& arc = cs.arcs()[0];
  PlannerOptions options;
  options.start = arc.point_at(arc.start - arc.sweep / 2);
  const PlanResult r = plan_coverage(env, options);
  ASSERT_FALSE(r.steps.empty());
  EXPECT_EQ(r.steps.front().from_p, r.steps.front().from_q);  // a known state
  EXPECT_NE(r.start_rule.find("first step"), std::string::npos);
  EXPECT_GT(r.coverage_ratio, 0.5);
}

TEST(Planner, RejectsBadOptionsAndEmptyC) {
  const Environment env = load("maps/small/square.yaml");
  PlannerOptions bad;
  bad.theta_max = 0.0;
  EXPECT_THROW(plan_coverage(env, bad), std::invalid_argument);
  bad.theta_max = std::numbers::pi / 2;
  EXPECT_THROW(plan_coverage(env, bad), std::invalid_argument);
  PlannerOptions radius;
  radius.robot_radius = -1;
  EXPECT_THROW(plan_coverage(env, radius), std::invalid_argument);
  PlannerOptions layers;
  layers.graph.layers = {{0.0, 1.0}};
  EXPECT_THROW(plan_coverage(env, layers), std::invalid_argument);
  EXPECT_THROW(plan_coverage(load("maps/small/too_narrow.yaml"), PlannerOptions{}), GeometryError);
}

TEST(Planner, ThePlanCoversAKnownShareOfTheSquare) {
  // Golden figure for the 4 x 4 square at 1 degree (guards regressions in any phase):
  // the disk cannot reach the four corners, everything else is certainly covered.
  PlannerOptions options;
  const PlanResult r = plan_coverage(load("maps/small/square.yaml"), options);
  const double corners = 4 * (0.09 - std::numbers::pi * 0.09 / 4);  // unreachable
  EXPECT_LT(r.ccr_area, 16.0 - corners);
  EXPECT_GT(r.coverage_ratio, 0.97);
}

}  // namespace
}  // namespace surecover
