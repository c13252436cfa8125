// Purpose: the coverage progression of a saved plan (render/coverage_progression.h): after
// all steps its region is the run's ccr.wkt and its length the plan's, blocks grow it
// monotonically to the same region (the same areas when only areas are kept), and the
// boundaries of blocks are spread evenly.
#include "io/wkt.h"
#include "planner/coverage/region_union.h"
#include "render/coverage_progression.h"
#include "render/render_test_support.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace surecover::render {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> smoke_runs() {
  std::vector<fs::path> runs;
  for (const auto& env : fs::directory_iterator(testing::smoke_results() / "runs"))
    for (const auto& run : fs::directory_iterator(env.path())) runs.push_back(run.path());
  std::sort(runs.begin(), runs.end());
  return runs;
}

TEST(CoverageProgression, AfterAllStepsTheRegionIsTheRunsCcrAndTheLengthThePlans) {
  const std::vector<fs::path> runs = smoke_runs();
  ASSERT_EQ(runs.size(), 8u);
  for (const fs::path& run : runs) {
    SCOPED_TRACE(run.string());
    const SavedPlan plan = read_saved_plan(run);
    CoverageProgression progression(plan, 2);
    const CoverageSnapshot& end = progression.advance_to(plan.steps.size());
    const MultiPolygon ccr = io::multipolygon_from_wkt(testing::slurp(run / "ccr.wkt"));
    const double ccr_area = area(ccr);
    EXPECT_NEAR(end.area, ccr_area, 1e-9 * ccr_area);
    EXPECT_NEAR(end.area, plan.ccr_area, 1e-9 * ccr_area);
    // Same region, not only the same area: their union is no larger than either.
    EXPECT_NEAR(area(union_all({ccr, end.covered})), ccr_area, 1e-9 * ccr_area);
    EXPECT_NEAR(end.plan_length, plan.plan_length, 1e-9 * plan.plan_length);
    EXPECT_EQ(progression.plan_lengths().size(), plan.steps.size() + 1);
    EXPECT_NEAR(progression.free_area(), plan.free_area, 1e-9 * plan.free_area);
    EXPECT_LT(progression.distinct_regions(), plan.steps.size()) << "forays repeat steps";
  }
}

TEST(CoverageProgression, BlocksGrowTheRegionMonotonicallyToTheSameEnd) {
  const fs::path run = testing::smoke_results() / "runs/l_shape/theta_2.0";
  const SavedPlan plan = read_saved_plan(run);
  CoverageProgression progression(plan);
  EXPECT_EQ(progression.current().steps, 0u);
  EXPECT_TRUE(progression.current().covered.empty());
  EXPECT_EQ(progression.current().area, 0.0);
  double previous_area = 0.0, previous_length = 0.0, added_area = 0.0;
  for (const std::size_t k : block_boundaries(plan.steps.size(), 40)) {
    const CoverageSnapshot& s = progression.advance_to(k);
    EXPECT_EQ(s.steps, k);
    EXPECT_GE(s.area, previous_area - 1e-12);
    EXPECT_GE(s.plan_length, previous_length);
    EXPECT_EQ(s.plan_length, progression.plan_lengths()[k]);
    // What a block adds lies inside the coverage after it.
    if (!s.added.empty()) {
      EXPECT_NEAR(area(union_all({s.covered, s.added})), s.area, 1e-9 * s.area);
    }
    added_area += area(s.added);
    previous_area = s.area;
    previous_length = s.plan_length;
  }
  EXPECT_NEAR(previous_area, plan.ccr_area, 1e-9 * plan.ccr_area);
  EXPECT_GE(added_area, previous_area * (1 - 1e-9)) << "the blocks' regions cover the whole region";
  EXPECT_THROW(progression.advance_to(3), std::invalid_argument) << "backwards";
  EXPECT_THROW(progression.advance_to(plan.steps.size() + 1), std::invalid_argument);
}

TEST(CoverageProgression, AreasOnlyGiveTheSameAreasWithoutTheRegion) {
  // The report's viewer keeps areas only: every block's area is the one with the region
  // kept, to the bit (the same unions in the same frame), and no region is built.
  const SavedPlan plan = read_saved_plan(testing::smoke_results() / "runs/l_shape/theta_2.0");
  CoverageProgression with(plan), without(plan, 2, false);
  for (const std::size_t k : block_boundaries(plan.steps.size(), 40)) {
    const CoverageSnapshot& a = with.advance_to(k);
    const CoverageSnapshot& b = without.advance_to(k);
    EXPECT_EQ(b.area, a.area) << k;
    EXPECT_TRUE(b.covered.empty()) << k;
    EXPECT_NEAR(area(b.added), area(a.added), 1e-12 * a.area) << k;
  }
  EXPECT_FALSE(with.current().covered.empty());
}

TEST(CoverageProgression, RepeatedStepsShareTheirRegionAndAddNothing) {
  const SavedPlan plan = read_saved_plan(testing::smoke_results() / "runs/square/theta_1.0");
  CoverageProgression progression(plan);
  std::size_t repeated = 0;
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    if (progression.first_occurrence(k)) continue;
    ++repeated;
    // The earlier step with the same segments has the same region (the same object).
    for (std::size_t j = 0; j < k; ++j)
      if (plan.steps[j].from_p == plan.steps[k].from_p && plan.steps[j].from_q == plan.steps[k].from_q &&
          plan.steps[j].to_p == plan.steps[k].to_p && plan.steps[j].to_q == plan.steps[k].to_q) {
        EXPECT_EQ(&progression.step_region(j), &progression.step_region(k));
        break;
      }
    if (repeated == 20) break;
  }
  EXPECT_EQ(repeated, 20u);
}

TEST(CoverageProgression, BlockBoundariesAreEvenAndEndAtTheLastStep) {
  EXPECT_TRUE(block_boundaries(0, 10).empty());
  EXPECT_EQ(block_boundaries(5, 10), (std::vector<std::size_t>{1, 2, 3, 4, 5}));
  EXPECT_EQ(block_boundaries(10, 4), (std::vector<std::size_t>{3, 5, 8, 10}));
  const std::vector<std::size_t> b = block_boundaries(129208, 250);
  ASSERT_EQ(b.size(), 250u);
  EXPECT_EQ(b.back(), 129208u);
  for (std::size_t i = 1; i < b.size(); ++i) {
    EXPECT_GE(b[i] - b[i - 1], 129208u / 250);
    EXPECT_LE(b[i] - b[i - 1], 129208u / 250 + 1);
  }
}

}  // namespace
}  // namespace surecover::render
