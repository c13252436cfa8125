// Purpose: end-to-end soundness: plans on every map of maps/ executed by the independent
// simulator under extreme, alternating and random disturbances. Guards the central claim:
// every position stays in the predicted segment and every point of the CCR is within rho
// of every admissible path.
#include "io/map_reader.h"
#include "support/claimed_plan.h"

#include <gtest/gtest.h>

#include <numbers>

namespace surecover {
namespace {

struct Case {
  const char* map;
  double theta_deg;
};

class PlanSimulation : public ::testing::TestWithParam<Case> {};

TEST_P(PlanSimulation, NoViolationUnderAnyDisturbance) {
  const Case c = GetParam();
  const io::MapFile map = io::read_map(testing::repo_path(c.map));
  PlannerOptions options;
  options.theta_max = c.theta_deg * std::numbers::pi / 180.0;
  options.start = map.start;
  options.threads = 2;
  const PlanResult result = plan_coverage(map.environment, options);
  ASSERT_FALSE(result.steps.empty()) << c.map;

  sim::ValidationOptions v;
  v.random_trials = 20;
  v.region_points = 400;
  const sim::ValidationReport report =
      sim::validate_plan(testing::claimed_plan(map.environment, options, result), v);
  EXPECT_EQ(report.violation_count, 0)
      << c.map << " at " << c.theta_deg << " deg: worst position error "
      << report.worst_position_error << " m, worst coverage gap " << report.worst_coverage_gap
      << " m" << (report.violations.empty() ? "" : ", first: " + report.violations[0].kind +
                  " at step " + std::to_string(report.violations[0].step));
  EXPECT_GT(report.points_checked, 0);
}

// The check itself can fail: claiming all of W, or shifting the predicted segments, is caught.
TEST(PlanSimulationCheck, CatchesAnOverClaimedRegionAndWrongSegments) {
  const io::MapFile map = io::read_map(testing::repo_path("maps/small/l_shape.yaml"));
  PlannerOptions options;
  const PlanResult result = plan_coverage(map.environment, options);
  sim::ValidationOptions v;
  v.random_trials = 5;
  sim::ClaimedPlan claimed = testing::claimed_plan(map.environment, options, result);
  claimed.region = {{testing::to_sim(map.environment.polygon().outer), {}}};
  EXPECT_GT(sim::validate_plan(claimed, v).violation_count, 0);
  claimed = testing::claimed_plan(map.environment, options, result);
  claimed.steps[0].to.p.x += 0.01;
  claimed.steps[0].to.q.x += 0.01;
  EXPECT_GT(sim::validate_plan(claimed, v).violation_count, 0);
}

INSTANTIATE_TEST_SUITE_P(
    Maps, PlanSimulation,
    ::testing::Values(Case{"maps/small/square.yaml", 1.0}, Case{"maps/small/l_shape.yaml", 2.0},
                      Case{"maps/small/room_with_hole.yaml", 1.5},
                      Case{"maps/small/two_rooms_door.yaml", 1.0},
                      Case{"maps/small/tight_side_door.yaml", 1.0},
                      Case{"maps/small/doors_in_line.yaml", 0.5},
                      Case{"maps/small/doors_in_line.yaml", 1.0},
                      Case{"maps/small/tiny_faces.yaml", 3.0},
                      Case{"maps/small/hole_touching_wall.yaml", 1.0},
                      Case{"maps/small/narrow_passage.yaml", 1.0},
                      Case{"maps/small/wide_passage.yaml", 1.5},
                      Case{"maps/small/collinear.yaml", 1.0},
                      Case{"maps/small/square_cw.wkt", 4.0},
                      Case{"maps/simple.yaml", 2.0}, Case{"maps/maze.yaml", 1.0},
                      Case{"maps/open.yaml", 4.5}, Case{"maps/cave.yaml", 2.5}),
    [](const auto& test) {
      std::string name = test.param.map;
      name = name.substr(name.rfind('/') + 1);
      name = name.substr(0, name.find('.'));
      return name + "_" + std::to_string(static_cast<int>(test.param.theta_deg * 10));
    });

}  // namespace
}  // namespace surecover
