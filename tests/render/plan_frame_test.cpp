// Purpose: the frames of a plan played back (render/plan_frame.h), drawn by Cairo: even
// sizes, nothing covered at the start, the run's CCR at its true area once finished, and
// the current step's layers while it runs.
#include "render/cairo_canvas.h"
#include "render/coverage_progression.h"
#include "render/palette.h"
#include "render/plan_frame.h"
#include "render/playback_style.h"
#include "render/render_test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace surecover::render {
namespace {

testing::Image draw(const PlanFrameLayout& layout, const SavedPlan& plan, const PlanFrameState& state) {
  CairoCanvas canvas(CairoTarget::kPng, layout.width(), layout.height(), Font::standard());
  PlanFrameFigure(layout, plan, state).draw(canvas);
  const RgbImage raster = canvas.rgb_image();
  // The raster and the PNG of the same canvas agree.
  const testing::Image png = testing::decode_png(canvas.finish());
  EXPECT_EQ(png.rgb, raster.rgb);
  return {raster.width, raster.height, raster.rgb};
}

// Pixel area of the coverage colour in the map (over the uncovered grey).
double covered_pixels(const testing::Image& image, const PlanFrameLayout& layout) {
  const Box& b = layout.map_box();
  return testing::painted_area(image, b.x0, b.y0, b.x1, b.y1, kUncovered, kCoveredSoFar, 24.0);
}

TEST(PlanFrame, LayoutIsEvenAndFitsTheMap) {
  const SavedPlan plan = read_saved_plan(testing::smoke_results() / "runs/two_rooms/theta_1.0");
  for (const int width : {200, 720, 1280, 1922}) {
    const PlanFrameLayout layout(plan, width);
    EXPECT_EQ(layout.width(), width);
    EXPECT_EQ(layout.height() % 2, 0) << width;
    EXPECT_GT(layout.height(), layout.map_box().y1) << "caption below the map";
    EXPECT_GT(layout.transform().scale(), 0.0);
  }
  EXPECT_THROW(PlanFrameLayout(plan, 1281), std::invalid_argument);
  EXPECT_THROW(PlanFrameLayout(plan, 198), std::invalid_argument);
}

TEST(PlanFrame, NothingIsCoveredAtTheStartAndTheCcrAtItsAreaAtTheEnd) {
  const SavedPlan plan = read_saved_plan(testing::smoke_results() / "runs/two_rooms/theta_1.0");
  const PlanFrameLayout layout(plan, 1280);
  const testing::Image start = draw(layout, plan, {});
  const double scale = layout.transform().scale();
  // Only a few edge pixels of walls and the start marker lie near the grey-to-blue line.
  EXPECT_LT(covered_pixels(start, layout), 1e-3 * plan.free_area * scale * scale);

  CoverageProgression progression(plan);
  const CoverageSnapshot& end = progression.advance_to(plan.steps.size());
  PlanFrameState finished;
  finished.steps_done = plan.steps.size();
  finished.covered = &end.covered;
  finished.covered_area = end.area;
  finished.plan_length = end.plan_length;
  finished.step = &plan.steps.back();
  finished.finished = true;  // no step layers
  const testing::Image last = draw(layout, plan, finished);
  const double expected = end.area * scale * scale;
  EXPECT_NEAR(covered_pixels(last, layout), expected, 0.01 * expected);
}

TEST(PlanFrame, TheCurrentStepShowsItsSweepAndStates) {
  const SavedPlan plan = read_saved_plan(testing::smoke_results() / "runs/two_rooms/theta_1.0");
  const PlanFrameLayout layout(plan, 1280);
  CoverageProgression progression(plan);
  // The first step: from the known start into the graph, over uncovered free space.
  PlanFrameState state;
  state.steps_done = 1;
  state.step = &plan.steps[0];
  state.step_region = &progression.step_region(0);
  const testing::Image image = draw(layout, plan, state);
  const Box& b = layout.map_box();
  // The sweep over free space blends orange with grey; the states after the step are
  // vermillion; the step's region sky blue over the sweep.
  const auto blend = [](const Colour& over, const Colour& under) {
    return Colour{over.r * over.a + under.r * (1 - over.a), over.g * over.a + under.g * (1 - over.a),
                  over.b * over.a + under.b * (1 - over.a), 1.0};
  };
  const std::vector<Colour> palette = {blend(kSweep, kUncovered), kStatesAfter, blend(kStepRegion, blend(kSweep, kUncovered)),
                                       kUncovered, kBackground, kWall, kCoveredSoFar, kStatesBefore};
  EXPECT_GT(testing::count_nearest(image, b.x0, b.y0, b.x1, b.y1, palette, 0), 500u) << "sweep";
  EXPECT_GT(testing::count_nearest(image, b.x0, b.y0, b.x1, b.y1, palette, 1), 100u) << "states after";
  EXPECT_GT(testing::count_nearest(image, b.x0, b.y0, b.x1, b.y1, palette, 2), 500u) << "the step's region";
}

TEST(PlanFrame, StatesOnASubArcAreDrawnOnTheArcNotItsChord) {
  const SavedPlan plan = read_saved_plan(testing::smoke_results() / "runs/two_rooms/theta_1.0");
  const PlanFrameLayout layout(plan, 1280);
  // A step landing on a quarter of a circle of radius 1 m about the middle of the map.
  Vec2 lo = plan.environment.outer.front(), hi = lo;
  for (const Vec2& v : plan.environment.outer) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  const Vec2 centre = 0.5 * (lo + hi);
  SavedStep step = plan.steps[0];
  step.from_p = step.from_q = centre + Vec2(-1.5, -1.5);
  step.from_arc_centre.reset();
  step.to_p = centre + Vec2(1.0, 0.0);
  step.to_q = centre + Vec2(0.0, 1.0);
  step.to_arc_centre = centre;
  step.u_deg = 45.0;
  PlanFrameState state;
  state.steps_done = 1;
  state.step = &step;
  const testing::Image image = draw(layout, plan, state);
  const std::vector<Colour> palette = {kStatesAfter, kSweep, kUncovered, kBackground, kWall, kStatesBefore, kHeading};
  const auto after_near = [&](const Vec2& x) {  // pixels of the states after within 2 px of x
    const Point p = layout.transform()(x);
    return testing::count_nearest(image, p.x - 2, p.y - 2, p.x + 2, p.y + 2, palette, 0);
  };
  const Vec2 on_arc = centre + Vec2(std::sqrt(0.5), std::sqrt(0.5));
  const Vec2 on_chord = centre + Vec2(0.5, 0.5);
  EXPECT_GT(after_near(on_arc), 8u) << "the arc's middle is drawn";
  EXPECT_EQ(after_near(on_chord), 0u) << "the chord's middle is not";
  EXPECT_GT(after_near(centre + Vec2(std::cos(0.3), std::sin(0.3))), 8u);
}

TEST(PlanFrame, NumbersAreGrouped) {
  EXPECT_EQ(grouped(0), "0");
  EXPECT_EQ(grouped(999), "999");
  EXPECT_EQ(grouped(1000), "1,000");
  EXPECT_EQ(grouped(129208), "129,208");
  EXPECT_EQ(grouped(1234567), "1,234,567");
}

}  // namespace
}  // namespace surecover::render
