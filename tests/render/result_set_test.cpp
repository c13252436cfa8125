// Purpose: reading results back (render/result_set.h): environment order from the manifest,
// runs by theta, failed runs, the nominal path from plan.json, a single plan folder, and
// errors that name the file.
#include "io/input_error.h"
#include "render/render_test_support.h"
#include "render/result_set.h"

#include <gtest/gtest.h>

#include <fstream>

namespace surecover::render {
namespace {

TEST(ResultSet, ReadsABatchDirectoryInManifestOrder) {
  testing::TempDir dir;
  testing::write_synthetic_results(dir.path());
  const ResultSet set = read_result_dir(dir.path(), false);
  EXPECT_FALSE(set.single_plan);
  ASSERT_EQ(set.environments.size(), 2u);
  EXPECT_EQ(set.environments[0].name, "synthetic");  // manifest order, not alphabetical
  EXPECT_EQ(set.environments[1].name, "alpha");
  const EnvironmentResult& e = set.environments[0];
  ASSERT_EQ(e.runs.size(), 3u);
  EXPECT_EQ(e.runs[0].theta_max_deg, 1.0);
  EXPECT_EQ(e.runs[2].theta_max_deg, 3.0);
  EXPECT_EQ(e.runs[0].folder, "theta_1.0");
  EXPECT_EQ(e.failed_thetas, std::vector<double>{4.0});
  EXPECT_NEAR(area(e.runs[0].ccr), 84.32, 1e-9);
  EXPECT_NEAR(area(e.runs[2].ccr), 43.16, 1e-9);
  EXPECT_NEAR(area(e.environment), 96.0, 1e-9);
  EXPECT_EQ(e.runs[0].start, Vec2(0.3, 5.0));
  EXPECT_TRUE(e.runs[0].nominal_path.empty()) << "steps are skipped unless asked for";
  EXPECT_EQ(set.thetas(), (std::vector<double>{1.0, 2.0, 3.0}));
}

TEST(ResultSet, NominalPathIsTheStartThenTheMidpointsOfTheLandingSegments) {
  testing::TempDir dir;
  testing::write_synthetic_results(dir.path());
  const ResultSet set = read_result_dir(dir.path(), true);
  const std::vector<Vec2> expected = {{0.3, 5.0}, {9.7, 5.0}, {8.5, 9.7}, {0.3, 0.8}};
  const std::vector<Vec2>& path = set.environments[0].runs[0].nominal_path;
  ASSERT_EQ(path.size(), expected.size());
  for (std::size_t i = 0; i < path.size(); ++i) EXPECT_LT((path[i] - expected[i]).norm(), 1e-12) << i;
  EXPECT_EQ(set.environments[0].runs[1].nominal_path.size(), 1u);  // no steps: the start alone
}

TEST(ResultSet, EnvironmentsMissingFromTheManifestComeAfterByName) {
  testing::TempDir dir;
  testing::write_synthetic_results(dir.path());
  std::filesystem::copy(dir / "runs/alpha", dir / "runs/zulu", std::filesystem::copy_options::recursive);
  std::filesystem::copy(dir / "runs/alpha", dir / "runs/beta", std::filesystem::copy_options::recursive);
  const ResultSet set = read_result_dir(dir.path(), false);
  ASSERT_EQ(set.environments.size(), 4u);
  EXPECT_EQ(set.environments[2].name, "beta");
  EXPECT_EQ(set.environments[3].name, "zulu");
}

TEST(ResultSet, ReadsTheFolderOfOnePlan) {
  const ResultSet set = read_result_dir(testing::smoke_results() / "runs/square/theta_1.0", false);
  EXPECT_TRUE(set.single_plan);
  ASSERT_EQ(set.environments.size(), 1u);
  EXPECT_EQ(set.environments[0].name, "square");
  ASSERT_EQ(set.environments[0].runs.size(), 1u);
  EXPECT_EQ(set.environments[0].runs[0].folder, "theta_1.0");
  EXPECT_GT(set.environments[0].runs[0].coverage_ratio, 0.9);
}

TEST(ResultSet, ErrorsNameTheFile) {
  testing::TempDir dir;
  EXPECT_THROW(read_result_dir(dir / "missing", false), io::InputError);
  try {
    read_result_dir(dir.path(), false);
    FAIL() << "an empty folder is not a result directory";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a result directory"), std::string::npos) << e.what();
  }
  testing::write_synthetic_results(dir.path());
  dir.write("runs/synthetic/theta_2.0/ccr.wkt", "MULTIPOLYGON(((0 0, 1 0, 1 1)");
  try {
    read_result_dir(dir.path(), false);
    FAIL() << "malformed WKT must be reported";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("theta_2.0/ccr.wkt"), std::string::npos) << e.what();
  }
  dir.write("runs/synthetic/theta_2.0/ccr.wkt", "MULTIPOLYGON EMPTY");
  dir.write("runs/synthetic/theta_3.0/plan.json", "{\"format\": \"surecover-plan/1\"}");
  try {
    read_result_dir(dir.path(), false);
    FAIL() << "a plan without its fields must be reported";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("theta_3.0/plan.json"), std::string::npos) << e.what();
  }
}

TEST(ResultSet, ThetaTextSpellsThetaAsRunFoldersDo) {
  EXPECT_EQ(theta_text(1.0), "1.0");
  EXPECT_EQ(theta_text(0.5), "0.5");
  EXPECT_EQ(theta_text(2.25), "2.25");
  EXPECT_EQ(theta_text(10.0), "10.0");
}

}  // namespace
}  // namespace surecover::render
