// Purpose: the step viewer's data (reports/viewer_data.h) decoded back: every step's
// segments and heading, plan lengths adding up to the plan's, the new-region steps, and
// coverage blocks ending at the run's exact area, their rings within the display
// tolerance of the regions; the same plan gives the same text.
#include "render/coverage_progression.h"
#include "reports/reports_test_support.h"
#include "reports/viewer_data.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <map>

namespace surecover::reports {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kRun = "runs/two_rooms/theta_1.0";

// A delta-coded ring back in metres.
Ring decode_ring(const json& r, double unit, double x0, double y0) {
  Ring ring;
  long x = 0, y = 0;
  for (std::size_t i = 0; i < r.size(); i += 2) {
    x = i == 0 ? r[0].get<long>() : x + r[i].get<long>();
    y = i == 0 ? r[1].get<long>() : y + r[i + 1].get<long>();
    ring.emplace_back(x0 + x * unit, y0 + y * unit);
  }
  return ring;
}

TEST(ViewerData, StepsDecodeBackToThePlan) {
  const render::SavedPlan plan = render::read_saved_plan(testing::smoke_results() / kRun);
  render::CoverageProgression progression(plan);
  const ViewerData data = viewer_data(plan, progression);
  const json j = json::parse(data.json);
  EXPECT_EQ(j["format"], "surecover-viewer/1");
  const std::size_t n = plan.steps.size();
  ASSERT_EQ(j["steps"].get<std::size_t>(), n);
  ASSERT_EQ(j["step_moves"].size(), n);
  const double unit = j["unit"].get<double>(), x0 = j["origin"][0].get<double>(), y0 = j["origin"][1].get<double>();
  const json& segments = j["segments"];
  const json& moves = j["moves"];
  for (std::size_t k = 0; k < n; k += 97) {
    const std::size_t m = j["step_moves"][k].get<std::size_t>();
    const std::size_t from = moves[3 * m].get<std::size_t>(), to = moves[3 * m + 1].get<std::size_t>();
    const auto at = [&](std::size_t s, int i) { return segments[4 * s + i].get<long>() * unit; };
    const render::SavedStep& s = plan.steps[k];
    EXPECT_NEAR(x0 + at(from, 0), s.from_p.x(), unit) << k;
    EXPECT_NEAR(y0 + at(from, 3), s.from_q.y(), unit) << k;
    EXPECT_NEAR(x0 + at(to, 2), s.to_q.x(), unit) << k;
    EXPECT_NEAR(y0 + at(to, 1), s.to_p.y(), unit) << k;
    EXPECT_NEAR(moves[3 * m + 2].get<double>() / 100.0, s.u_deg, 0.005) << k;
    // A move whose states lie on a sub-arc has its own, smaller region radius.
    const double shrink = j.contains("move_shrink") ? j["move_shrink"][m].get<double>() / 100.0 : 0.0;
    const double exact = (plan.robot_radius - s.region_radius(plan.robot_radius)) / unit;
    EXPECT_GE(shrink, exact - 1e-9) << k;
    EXPECT_LT(shrink, exact + 0.01 + 1e-9) << k;
  }
  if (j.contains("move_shrink")) {
    EXPECT_EQ(3 * j["move_shrink"].size(), moves.size());
  }
  // States on a sub-arc name the arc's centre, so that the viewer draws the arc, not its chord.
  std::map<std::size_t, Vec2> centres;
  ASSERT_TRUE(j.contains("segment_arcs")) << "this run has steps from and to sub-arcs";
  const json& arcs = j["segment_arcs"];
  ASSERT_EQ(arcs.size() % 3, 0u);
  for (std::size_t i = 0; i < arcs.size(); i += 3)
    centres[arcs[i].get<std::size_t>()] = Vec2(x0 + arcs[i + 1].get<long>() * unit, y0 + arcs[i + 2].get<long>() * unit);
  std::size_t on_arcs = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t m = j["step_moves"][k].get<std::size_t>();
    const render::SavedStep& s = plan.steps[k];
    for (const auto& [segment, centre] : {std::pair{moves[3 * m].get<std::size_t>(), s.from_arc_centre},
                                          std::pair{moves[3 * m + 1].get<std::size_t>(), s.to_arc_centre}}) {
      const auto found = centres.find(segment);
      ASSERT_EQ(found != centres.end(), centre.has_value()) << k;
      if (!centre) continue;
      ++on_arcs;
      EXPECT_LE((found->second - *centre).norm(), unit) << k;
    }
  }
  EXPECT_GT(on_arcs, 0u);
  long total_cm = 0;
  for (const json& d : j["length_cm"]) total_cm += d.get<long>();
  EXPECT_EQ(total_cm, std::lround(plan.plan_length * 100)) << "no drift from rounding";

  render::CoverageProgression fresh(plan);
  std::vector<bool> is_new(n, false);
  std::size_t at = 0;
  for (const json& gap : j["new_steps"]) is_new.at(at += gap.get<std::size_t>()) = true;
  for (std::size_t k = 0; k < n; ++k) ASSERT_EQ(is_new[k], fresh.first_occurrence(k)) << k;
}

TEST(ViewerData, BlocksEndAtTheExactAreaAndTheirRingsDrawTheRegions) {
  const render::SavedPlan plan = render::read_saved_plan(testing::smoke_results() / kRun);
  render::CoverageProgression progression(plan), reference(plan);
  ViewerDataOptions options;
  options.max_blocks = 50;
  const ViewerData data = viewer_data(plan, progression, options);
  const json j = json::parse(data.json);
  const json& blocks = j["blocks"];
  ASSERT_EQ(blocks.size(), 50u);
  EXPECT_EQ(data.block_steps, render::block_boundaries(plan.steps.size(), 50));
  ASSERT_EQ(data.curve.size(), 51u);
  EXPECT_EQ(data.curve.front(), (std::pair<double, double>{0.0, 0.0}));
  const double unit = j["unit"].get<double>(), x0 = j["origin"][0].get<double>(), y0 = j["origin"][1].get<double>();
  const double tolerance = options.tolerance_per_size * 6.2;  // W is 6.2 m wide
  double previous = 0.0;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const render::CoverageSnapshot& s = reference.advance_to(data.block_steps[b]);
    EXPECT_EQ(blocks[b]["step"].get<std::size_t>(), s.steps);
    EXPECT_EQ(blocks[b]["area"].get<double>(), s.area) << "exact, not simplified";
    EXPECT_GE(s.area, previous);
    previous = s.area;
    // The block's rings (outer counter-clockwise, holes clockwise) have the area of what
    // the block added, to the display tolerance along its boundary.
    double drawn = 0.0, perimeter = 0.0;
    for (const json& r : blocks[b]["rings"]) drawn += signed_area(decode_ring(r, unit, x0, y0));
    for (const Polygon& p : s.added) {
      for (std::size_t i = 0; i < p.outer.size(); ++i) perimeter += (p.outer[(i + 1) % p.outer.size()] - p.outer[i]).norm();
      for (const Ring& h : p.holes)
        for (std::size_t i = 0; i < h.size(); ++i) perimeter += (h[(i + 1) % h.size()] - h[i]).norm();
    }
    EXPECT_NEAR(drawn, area(s.added), (tolerance + unit) * perimeter + 1e-9) << "block " << b;
  }
  EXPECT_NEAR(previous, plan.ccr_area, 1e-9 * plan.ccr_area);
  EXPECT_NEAR(data.curve.back().second, plan.ccr_area / plan.free_area, 1e-12);
  EXPECT_NEAR(data.curve.back().first, plan.plan_length, 1e-9 * plan.plan_length);
}

TEST(ViewerData, ShortPlansGetABlockPerStepAndTheTextIsDeterministic) {
  const render::SavedPlan plan = render::read_saved_plan(testing::smoke_results() / kRun);
  render::SavedPlan short_plan = plan;
  short_plan.steps.resize(30);
  render::CoverageProgression a(short_plan), b(short_plan);
  const ViewerData first = viewer_data(short_plan, a), second = viewer_data(short_plan, b);
  EXPECT_EQ(first.block_steps.size(), 30u);
  EXPECT_EQ(first.json, second.json);
  EXPECT_THROW(viewer_data(short_plan, a), std::invalid_argument) << "a progression that already ran";
}

}  // namespace
}  // namespace surecover::reports
