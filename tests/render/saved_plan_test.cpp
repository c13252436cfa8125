// Purpose: reading a saved plan for playback (render/saved_plan.h): every step of a real
// run, keys it does not know ignored, and one-line errors naming the file and field.
#include "io/input_error.h"
#include "render/render_test_support.h"
#include "render/saved_plan.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace surecover::render {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json small_plan() {
  return {{"format", "surecover-plan/1"},
          {"map_name", "box"},
          {"environment_wkt", "POLYGON((0 0, 4 0, 4 2, 0 2, 0 0))"},
          {"robot_radius", 0.3},
          {"theta_max_deg", 1.0},
          {"start", {0.3, 1.0}},
          {"steps", json::array({{{"u_deg", 0.0}, {"from", {{0.3, 1.0}, {0.3, 1.0}}}, {"to", {{3.7, 0.9}, {3.7, 1.1}}}},
                                 {{"u_deg", 180.0}, {"from", {{3.7, 0.5}, {3.7, 1.5}}}, {"to", {{0.3, 0.4}, {0.3, 1.6}}}}})},
          {"ccr_area", 1.0},
          {"free_area", 8.0},
          {"coverage_ratio", 0.125},
          {"plan_length", 6.8},
          {"parameters", {{"points_per_circle", 32}}}};
}

std::string error_of(const fs::path& dir) {
  try {
    read_saved_plan(dir);
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SavedPlan, ReadsEveryStepOfARealRun) {
  const fs::path run = testing::smoke_results() / "runs/two_rooms/theta_1.0";
  const SavedPlan plan = read_saved_plan(run);
  const json saved = json::parse(testing::slurp(run / "plan.json"));
  ASSERT_EQ(plan.steps.size(), saved["steps"].size());
  ASSERT_GT(plan.steps.size(), 100u);
  for (const std::size_t i : {std::size_t{0}, plan.steps.size() / 2, plan.steps.size() - 1}) {
    const json& s = saved["steps"][i];
    EXPECT_EQ(plan.steps[i].u_deg, s["u_deg"].get<double>()) << i;
    EXPECT_EQ(plan.steps[i].from_q.x(), s["from"][1][0].get<double>()) << i;
    EXPECT_EQ(plan.steps[i].to_p.y(), s["to"][0][1].get<double>()) << i;
  }
  EXPECT_EQ(plan.map_name, "two_rooms_door");
  EXPECT_EQ(plan.theta_max_deg, 1.0);
  EXPECT_EQ(plan.robot_radius, 0.3);
  EXPECT_EQ(plan.ccr_area, saved["ccr_area"].get<double>());
  EXPECT_EQ(plan.plan_length, saved["plan_length"].get<double>());
  EXPECT_EQ(plan.points_per_circle, saved["parameters"]["points_per_circle"].get<int>());
  EXPECT_NEAR(area(plan.environment), plan.free_area, 1e-9);
}

TEST(SavedPlan, IgnoresKeysItDoesNotKnowEvenListsOfObjects) {
  testing::TempDir dir;
  json plan = small_plan();
  // Keys a later planner may add: a route of objects, graph details, a coverage curve.
  plan["route"] = json::array({{{"from", 1}, {"to", 2}}, {{"u_deg", 5.0}, {"from", {{0, 0}, {1, 1}}}, {"to", {{1, 1}, {2, 2}}}}});
  plan["graph"] = {{"builder", "new"}, {"nodes", 3}};
  plan["coverage_curve"] = json::array({{0.0, 0.0}, {6.8, 1.0}});
  dir.write("plan.json", plan.dump(1));
  const SavedPlan p = read_saved_plan(dir.path());
  ASSERT_EQ(p.steps.size(), 2u);
  EXPECT_EQ(p.steps[1].u_deg, 180.0);
  EXPECT_EQ(p.steps[1].to_q, Vec2(0.3, 1.6));
  EXPECT_EQ(p.points_per_circle, 32);
  EXPECT_EQ(p.start, Vec2(0.3, 1.0));
}

TEST(SavedPlan, ErrorsNameTheFileAndTheField) {
  testing::TempDir dir;
  EXPECT_NE(error_of(dir.path()).find((dir.path() / "plan.json").string() + ": no such file"), std::string::npos)
      << error_of(dir.path());

  dir.write("plan.json", "{\"format\": \"surecover-plan/1\", \"steps\": [");
  EXPECT_NE(error_of(dir.path()).find("malformed JSON"), std::string::npos) << error_of(dir.path());

  json plan = small_plan();
  plan["steps"][1].erase("to");
  dir.write("plan.json", plan.dump());
  EXPECT_NE(error_of(dir.path()).find("steps[1]"), std::string::npos) << error_of(dir.path());

  plan = small_plan();
  plan["steps"].push_back(7);
  dir.write("plan.json", plan.dump());
  EXPECT_NE(error_of(dir.path()).find("steps[2]"), std::string::npos) << error_of(dir.path());

  plan = small_plan();
  plan["steps"][0]["from"][0] = {1.0};
  dir.write("plan.json", plan.dump());
  EXPECT_NE(error_of(dir.path()).find("steps[0].from"), std::string::npos) << error_of(dir.path());

  plan = small_plan();
  plan.erase("robot_radius");
  dir.write("plan.json", plan.dump());
  EXPECT_NE(error_of(dir.path()).find("'robot_radius'"), std::string::npos) << error_of(dir.path());

  plan = small_plan();
  plan["format"] = "something-else/1";
  dir.write("plan.json", plan.dump());
  EXPECT_NE(error_of(dir.path()).find("'format'"), std::string::npos) << error_of(dir.path());
  EXPECT_EQ(error_of(dir.path()).find('\n'), std::string::npos);
}

}  // namespace
}  // namespace surecover::render
