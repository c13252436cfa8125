// Purpose: one frame of a plan played back: W, the region certainly covered so far, the
// current step (its sweep of possible paths, heading and error cone, the possible states
// before and after it, the region it covers) and a caption with step, plan length and
// coverage so far, with a progress bar. Laid out once per animation, drawn on any Canvas.
#pragma once

#include "render/figure.h"
#include "render/map_transform.h"
#include "render/saved_plan.h"

#include <cstddef>

namespace surecover::render {

// The layout shared by every frame of one plan: the map fitted into the width, a title
// band above and a caption band below. Both sides even (as H.264's 4:2:0 needs).
class PlanFrameLayout {
 public:
  // width_px: even, 200 .. 7680. Throws std::invalid_argument otherwise.
  PlanFrameLayout(const SavedPlan& plan, int width_px);

  int width() const { return width_; }
  int height() const { return height_; }
  double em() const { return em_; }
  const MapTransform& transform() const { return transform_; }  // metres -> frame pixels
  const Box& map_box() const { return map_box_; }              // the map's rectangle
  double caption_baseline() const { return caption_baseline_; }
  const Box& progress_bar() const { return progress_bar_; }

 private:
  int width_ = 0;
  int height_ = 0;
  double em_ = 0.0;
  Box map_box_;
  MapTransform transform_;
  double caption_baseline_ = 0.0;
  Box progress_bar_;
};

// What one frame shows. Pointers are not owned and must outlive the figure.
struct PlanFrameState {
  std::size_t steps_done = 0;                 // steps executed so far
  const MultiPolygon* covered = nullptr;      // the region certainly covered after them (null: none)
  double covered_area = 0.0;                  // m^2
  double plan_length = 0.0;                   // metres driven so far by the nominal execution
  const SavedStep* step = nullptr;            // the step to highlight (the last one executed), or null
  const MultiPolygon* step_region = nullptr;  // its Theorem-1 region, or null
  bool finished = false;                      // the plan is done: caption says so
};

class PlanFrameFigure final : public Figure {
 public:
  PlanFrameFigure(const PlanFrameLayout& layout, const SavedPlan& plan, const PlanFrameState& state);

  int width() const override { return layout_->width(); }
  int height() const override { return layout_->height(); }
  void draw(Canvas& canvas) const override;

 private:
  void draw_step(Canvas& canvas) const;
  // One line of swatches and labels ending at `right_baseline` (the title's line).
  void draw_key(Canvas& canvas, Point right_baseline) const;

  const PlanFrameLayout* layout_;
  const SavedPlan* plan_;
  PlanFrameState state_;
};

// "129,208": a count with thousands separators.
std::string grouped(std::size_t value);

}  // namespace surecover::render
