// Purpose: tests of validate_plan on hand-built plans whose possible states and coverage are known by trigonometry.
#include "sim/plan_validator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace surecover::sim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRadius = 0.3;
constexpr double kThetaMax = kPi / 180;  // 1 degree

World square_room() { return World{{{{0, 0}, {10, 0}, {10, 10}, {0, 10}}}}; }

RegionPolygon rectangle(double x0, double y0, double x1, double y1) {
  return RegionPolygon{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, {}};
}

bool inside_rectangle(Point p, double x0, double y0, double x1, double y1) {
  return p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1;
}

// Start touching the bottom wall of the 10 x 10 room at (5, 0.3), drive up, then down.
// Going up 9.4 m with |theta| <= 1 degree the centre lands within 9.4 tan(1 deg) of x = 5 on
// y = 9.7; coming back down the spread doubles. The claimed region is a rectangle above the
// start that the first leg passes within 0.2 + 1.7 tan(1 deg) < 0.3 of, whatever theta is.
ClaimedPlan up_and_down_plan() {
  const double spread = 9.4 * std::tan(kThetaMax);
  ClaimedPlan plan;
  plan.world = square_room();
  plan.radius = kRadius;
  plan.theta_max = kThetaMax;
  plan.start = {5, 0.3};
  const Segment top{{5 + spread, 9.7}, {5 - spread, 9.7}};
  const Segment bottom{{5 - 2 * spread, 0.3}, {5 + 2 * spread, 0.3}};
  plan.steps = {{kPi / 2, {plan.start, plan.start}, top}, {-kPi / 2, top, bottom}};
  plan.region = {rectangle(4.8, 0.3, 5.2, 2.0)};
  return plan;
}

ValidationOptions options_with(int random_trials, int region_points, std::uint64_t seed = 1) {
  ValidationOptions options;
  options.random_trials = random_trials;
  options.region_points = region_points;
  options.seed = seed;
  return options;
}

void expect_identical(const ValidationReport& a, const ValidationReport& b) {
  EXPECT_EQ(a.trials, b.trials);
  EXPECT_EQ(a.steps_simulated, b.steps_simulated);
  EXPECT_EQ(a.points_checked, b.points_checked);
  EXPECT_EQ(a.violation_count, b.violation_count);
  EXPECT_EQ(a.worst_position_error, b.worst_position_error);
  EXPECT_EQ(a.worst_coverage_gap, b.worst_coverage_gap);
  ASSERT_EQ(a.violations.size(), b.violations.size());
  for (std::size_t i = 0; i < a.violations.size(); ++i) {
    EXPECT_EQ(a.violations[i].kind, b.violations[i].kind);
    EXPECT_EQ(a.violations[i].trial, b.violations[i].trial);
    EXPECT_EQ(a.violations[i].step, b.violations[i].step);
    EXPECT_EQ(a.violations[i].where.x, b.violations[i].where.x);
    EXPECT_EQ(a.violations[i].where.y, b.violations[i].where.y);
    EXPECT_EQ(a.violations[i].amount, b.violations[i].amount);
  }
}

TEST(PlanValidator, CorrectHandBuiltPlanHasNoViolations) {
  const ValidationReport report = validate_plan(up_and_down_plan(), options_with(20, 300));
  EXPECT_EQ(report.violation_count, 0);
  EXPECT_TRUE(report.violations.empty());
  EXPECT_LT(report.worst_position_error, 1e-9);
  // Every point is covered with a margin: the worst one is 0.2 + 1.7 tan(1 deg) from a path.
  EXPECT_LT(report.worst_coverage_gap, 0.2 + 1.7 * std::tan(kThetaMax) - kRadius + 1e-9);
  EXPECT_GT(report.worst_coverage_gap, -kRadius);
}

TEST(PlanValidator, CountsTrialsStepsAndPoints) {
  const ValidationReport report = validate_plan(up_and_down_plan(), options_with(7, 33));
  EXPECT_EQ(report.trials, 4 + 2 * 7);  // +, -, two alternating phases, 7 of each random policy
  EXPECT_EQ(report.steps_simulated, report.trials * 2);
  EXPECT_EQ(report.points_checked, report.trials * 33);
}

TEST(PlanValidator, OverclaimedRegionGivesCoverageViolations) {
  ClaimedPlan plan = up_and_down_plan();
  plan.region = {rectangle(0.5, 0.5, 9.5, 9.5)};
  const ValidationReport report = validate_plan(plan, options_with(10, 500));
  EXPECT_GT(report.violation_count, 20);
  ASSERT_EQ(report.violations.size(), 20u);
  for (std::size_t i = 0; i < report.violations.size(); ++i) {
    const Violation& v = report.violations[i];
    EXPECT_EQ(v.kind, "coverage");
    EXPECT_EQ(v.step, -1);
    EXPECT_TRUE(inside_rectangle(v.where, 0.5, 0.5, 9.5, 9.5));
    if (i > 0) {
      EXPECT_GE(report.violations[i - 1].amount, v.amount);
    }
  }
  // The far corners are about 4 m from every path; the worst kept violation is the worst gap.
  EXPECT_GT(report.worst_coverage_gap, 3.0);
  EXPECT_NEAR(report.violations.front().amount,
              report.worst_coverage_gap - ValidationOptions{}.coverage_tolerance, 1e-12);
  EXPECT_EQ(report.worst_position_error < 1e-9, true);
}

TEST(PlanValidator, WrongToSegmentGivesPositionViolations) {
  ClaimedPlan plan = up_and_down_plan();
  // Claim the robot ends up 1 m further right than it can: the +theta_max trial lands at the
  // true left end, exactly 1 m from the claimed segment.
  for (Point* p : {&plan.steps[0].to.p, &plan.steps[0].to.q, &plan.steps[1].from.p,
                   &plan.steps[1].from.q}) {
    p->x += 1.0;
  }
  const ValidationReport report = validate_plan(plan, options_with(10, 100));
  // Each trial leaves the claim twice: after step 0 and before step 1.
  EXPECT_EQ(report.violation_count, 2 * report.trials);
  EXPECT_NEAR(report.worst_position_error, 1.0, 1e-9);
  for (const Violation& v : report.violations) {
    EXPECT_EQ(v.kind, "position");
    EXPECT_TRUE(v.step == 0 || v.step == 1);
    EXPECT_NEAR(v.where.y, 9.7, 1e-9);
  }
  ASSERT_FALSE(report.violations.empty());
  EXPECT_NEAR(report.violations.front().amount, 1.0 - ValidationOptions{}.position_tolerance, 1e-9);
}

// A square pillar [4.5, 5.5] x [6, 7] in the room; driving up from (4.35, 0.3) the robot
// stops touching the pillar's corner (4.5, 6): its centre lands on the circle of radius rho
// about the corner, between the points the two extremal headings reach.
Point hit_on_corner_circle(Point from, double heading) {
  const double dx = std::cos(heading), dy = std::sin(heading);
  const double fx = from.x - 4.5, fy = from.y - 6.0;
  const double b = fx * dx + fy * dy;
  const double t = -b - std::sqrt(b * b - (fx * fx + fy * fy - kRadius * kRadius));
  return {from.x + t * dx, from.y + t * dy};
}

ClaimedPlan onto_the_corner_plan() {
  ClaimedPlan plan;
  plan.world = square_room();
  plan.world.rings.push_back({{4.5, 6}, {4.5, 7}, {5.5, 7}, {5.5, 6}});
  plan.radius = kRadius;
  plan.theta_max = kThetaMax;
  plan.start = {4.35, 0.3};
  // p' from the start at u - theta_max (to the right), q' at u + theta_max.
  const Segment on_arc{hit_on_corner_circle(plan.start, kPi / 2 - kThetaMax),
                       hit_on_corner_circle(plan.start, kPi / 2 + kThetaMax), Point{4.5, 6.0}};
  plan.steps = {{kPi / 2, {plan.start, plan.start}, on_arc}};
  return plan;
}

TEST(PlanValidator, StatesOnASubArcAreCheckedOnTheArcNotTheChord) {
  ClaimedPlan plan = onto_the_corner_plan();
  const ValidationReport on_arc = validate_plan(plan, options_with(10, 0));
  EXPECT_EQ(on_arc.violation_count, 0);
  EXPECT_LT(on_arc.worst_position_error, 1e-9);
  // The same end points claimed as a segment: the landings between bulge off the chord
  // (by up to its sagitta, about 5 mm here).
  plan.steps[0].to.arc_centre.reset();
  const ValidationReport on_chord = validate_plan(plan, options_with(10, 0));
  EXPECT_GT(on_chord.violation_count, 0);
  EXPECT_GT(on_chord.worst_position_error, 1e-3);
  // A sub-arc claimed a little short at one end is caught.
  plan = onto_the_corner_plan();
  plan.steps[0].to.q = hit_on_corner_circle(plan.start, kPi / 2 + 0.5 * kThetaMax);
  EXPECT_GT(validate_plan(plan, options_with(10, 0)).violation_count, 0);
}

TEST(PlanValidator, SlightlyShortToSegmentIsCaughtByTheExtremes) {
  ClaimedPlan plan = up_and_down_plan();
  plan.steps[0].to.p.x -= 0.01;  // trim 1 cm off each end
  plan.steps[0].to.q.x += 0.01;
  const ValidationReport report = validate_plan(plan, options_with(10, 100));
  EXPECT_GE(report.violation_count, 4);  // at least +, -, and both alternating phases
  EXPECT_NEAR(report.worst_position_error, 0.01, 1e-9);
}

TEST(PlanValidator, FixedPoliciesFollowTheirDisturbanceSequences) {
  ClaimedPlan plan = up_and_down_plan();
  plan.region.clear();
  // Claim a far point for every segment so that each simulated position is reported.
  const Segment far{{-1, -1}, {-1, -1}};
  for (PlanStep& step : plan.steps) step.from = step.to = far;
  const ValidationReport report = validate_plan(plan, options_with(0, 0));
  ASSERT_EQ(report.trials, 4);
  ASSERT_EQ(report.violation_count, 4 * 2 * 2);  // 4 trials x 2 steps x (before, after)
  ASSERT_EQ(report.violations.size(), 16u);
  // +theta turns the heading counter-clockwise: up drifts left, down drifts right. Expected
  // x after step 0 and step 1 of trials +, -, alternating from +, alternating from -:
  const double s = 9.4 * std::tan(kThetaMax);
  const double after_up[4] = {5 - s, 5 + s, 5 - s, 5 + s};
  const double after_down[4] = {5, 5, 5 - 2 * s, 5 + 2 * s};
  for (int trial = 0; trial < 4; ++trial) {
    int found = 0;
    for (const Violation& v : report.violations) {
      if (v.trial != trial) continue;
      if (v.step == 0 && v.where.y > 9) {
        EXPECT_NEAR(v.where.x, after_up[trial], 1e-9) << trial;
        ++found;
      }
      if (v.step == 1 && v.where.y < 1) {
        EXPECT_NEAR(v.where.x, after_down[trial], 1e-9) << trial;
        ++found;
      }
    }
    EXPECT_EQ(found, 2) << trial;
  }
}

TEST(PlanValidator, RandomPoliciesSpanTheDisturbanceRange) {
  ClaimedPlan plan = up_and_down_plan();
  // Claim only the middle half of the true landing segment after step 0 (step 1 unchanged).
  const double half_spread = 0.5 * 9.4 * std::tan(kThetaMax);
  plan.steps[0].to = {{5 + half_spread, 9.7}, {5 - half_spread, 9.7}};
  const int random_trials = 50;
  const ValidationReport report = validate_plan(plan, options_with(random_trials, 10));
  // The 4 fixed and 50 random-extreme trials all land outside; about half of the 50 uniform ones.
  const int always = 4 + random_trials;
  EXPECT_GT(report.violation_count, always + 10);
  EXPECT_LT(report.violation_count, always + random_trials - 10);
}

TEST(PlanValidator, RegionHolesAreExcluded) {
  // theta_max = 0: the disk runs once round the walls of the room, covering a 0.6 m frame.
  ClaimedPlan plan;
  plan.world = square_room();
  plan.radius = kRadius;
  plan.theta_max = 0.0;
  plan.start = {0.3, 0.3};
  const std::vector<Point> corners = {{9.7, 0.3}, {9.7, 9.7}, {0.3, 9.7}, {0.3, 0.3}};
  Point previous = plan.start;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    plan.steps.push_back({static_cast<double>(i) * kPi / 2, {previous, previous}, {corners[i], corners[i]}});
    previous = corners[i];
  }
  RegionPolygon frame = rectangle(0.1, 0.1, 9.9, 9.9);
  frame.holes.push_back({{0.5, 0.5}, {0.5, 9.5}, {9.5, 9.5}, {9.5, 0.5}});  // clockwise
  plan.region = {frame};
  const ValidationReport with_hole = validate_plan(plan, options_with(3, 400));
  EXPECT_EQ(with_hole.violation_count, 0);
  EXPECT_EQ(with_hole.worst_position_error < 1e-9, true);
  EXPECT_LT(with_hole.worst_coverage_gap, 0.0);

  plan.region = {rectangle(0.1, 0.1, 9.9, 9.9)};
  const ValidationReport without_hole = validate_plan(plan, options_with(3, 400));
  EXPECT_GT(without_hole.violation_count, 0);
}

TEST(PlanValidator, SeveralPolygonsAreSampledByArea) {
  ClaimedPlan plan = up_and_down_plan();
  plan.region = {rectangle(4.8, 0.3, 5.2, 2.0), rectangle(6, 6, 9, 9)};  // areas 0.68 and 9
  const int points = 400;
  const ValidationReport report = validate_plan(plan, options_with(5, points));
  ASSERT_GT(report.violation_count, 0);
  // Only the far square is uncovered, and its points miss in every trial.
  EXPECT_EQ(report.violation_count % report.trials, 0);
  for (const Violation& v : report.violations) EXPECT_TRUE(inside_rectangle(v.where, 6, 6, 9, 9));
  const double far_fraction = static_cast<double>(report.violation_count / report.trials) / points;
  EXPECT_NEAR(far_fraction, 9.0 / 9.68, 0.04);  // binomial standard deviation 0.013
}

TEST(PlanValidator, EmptyRegionChecksNoPoints) {
  ClaimedPlan plan = up_and_down_plan();
  plan.region.clear();
  const ValidationReport report = validate_plan(plan, options_with(5, 500));
  EXPECT_EQ(report.points_checked, 0);
  EXPECT_EQ(report.violation_count, 0);
  EXPECT_EQ(report.worst_coverage_gap, 0.0);
}

TEST(PlanValidator, PlanWithoutStepsCoversTheDiskAroundTheStart) {
  ClaimedPlan plan = up_and_down_plan();
  plan.steps.clear();
  plan.region = {rectangle(4.8, 0.3, 5.2, 0.5)};  // farthest corner 0.283 m from the start
  EXPECT_EQ(validate_plan(plan, options_with(2, 200)).violation_count, 0);
  plan.region = {rectangle(4.8, 0.3, 5.2, 0.8)};  // its top corners are 0.54 m away
  EXPECT_GT(validate_plan(plan, options_with(2, 200)).violation_count, 0);
}

TEST(PlanValidator, SameSeedGivesIdenticalReportsAndOtherSeedsDiffer) {
  ClaimedPlan plan = up_and_down_plan();
  plan.region = {rectangle(0.5, 0.5, 9.5, 9.5)};
  plan.steps[0].to.p.x -= 0.01;  // some position violations too, from the random policies
  const ValidationReport first = validate_plan(plan, options_with(10, 200, 42));
  const ValidationReport second = validate_plan(plan, options_with(10, 200, 42));
  expect_identical(first, second);
  const ValidationReport other = validate_plan(plan, options_with(10, 200, 43));
  EXPECT_NE(first.worst_coverage_gap, other.worst_coverage_gap);
}

int count_kind(const ValidationReport& r, const std::string& kind) {
  const auto it = r.violations_by_kind.find(kind);
  return it == r.violations_by_kind.end() ? 0 : it->second;
}

TEST(PlanValidator, RegionOutsideTheWorldIsAViolation) {
  ClaimedPlan plan = up_and_down_plan();
  plan.region = {rectangle(11, 1, 12, 2)};  // beyond the right wall
  const ValidationReport r = validate_plan(plan, options_with(2, 50));
  EXPECT_GT(count_kind(r, "outside_world"), 0);
  plan.region = {rectangle(4.8, 0.3, 5.2, 2.0)};
  EXPECT_EQ(count_kind(validate_plan(plan, options_with(2, 50)), "outside_world"), 0);
}

TEST(PlanValidator, RegionBeyondTheTheoremTwoReachIsAViolation) {
  // 10 degrees: reach = 0.3 (1 + 1 / sin 10 deg) = 2.03 m; the room's middle is 5 m away.
  ClaimedPlan plan = up_and_down_plan();
  plan.theta_max = 10 * kPi / 180;
  plan.steps.clear();
  plan.region = {rectangle(4.9, 4.9, 5.1, 5.1)};
  ValidationOptions options = options_with(0, 40);
  const ValidationReport r = validate_plan(plan, options);
  EXPECT_EQ(count_kind(r, "beyond_envelope"), 40);
  EXPECT_EQ(count_kind(r, "outside_world"), 0);
  EXPECT_GE(r.violation_count, 80);  // and every point is missed by the (empty) path
  options.check_region_bounds = false;
  EXPECT_EQ(count_kind(validate_plan(plan, options), "beyond_envelope"), 0);
}

}  // namespace
}  // namespace surecover::sim
