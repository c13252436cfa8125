// Purpose: the map figures: the stacked heat map of one environment (the certainly covered
// region of every theta_max, largest error on top, as in the paper's Fig. 1 and 7-9) and
// the picture of one run (the same for one theta). Drawn from results only.
#pragma once

#include "render/figure.h"
#include "render/font.h"
#include "render/legend.h"
#include "render/map_transform.h"
#include "render/palette.h"
#include "render/result_set.h"

#include <optional>
#include <vector>

namespace surecover::render {

struct HeatMapOptions {
  bool title = true;
  bool legend = true;
  bool scale_bar = true;
  bool start_marker = true;  // the overlay run's start (runs of one environment may differ)
  bool envelope = false;     // the overlay run's Theorem-2 envelope outline (dashed)
  bool path = false;         // the overlay run's nominal path (needs read_result_dir(..., true))
  // Run of the stacked map whose start, envelope and path are drawn, degrees; default the
  // smallest theta. A run picture always overlays its own run.
  std::optional<double> overlay_theta;
};

// Keeps pointers into `environment`: it must outlive the figure.
class HeatMapFigure final : public Figure {
 public:
  // Stacked heat map of every run of `environment`.
  static HeatMapFigure stacked(const EnvironmentResult& environment, const ThetaPalette& palette,
                               const HeatMapOptions& options, const FigureSize& size);
  // Picture of run `run_index` of `environment` alone.
  static HeatMapFigure single(const EnvironmentResult& environment, std::size_t run_index,
                              const ThetaPalette& palette, const HeatMapOptions& options, const FigureSize& size);

  int width() const override { return width_; }
  int height() const override { return height_; }
  void draw(Canvas& canvas) const override;

  // Where map points land on the canvas (e.g. for tests that probe pixels).
  const MapTransform& transform() const { return transform_; }
  // Colours of the drawn layers, bottom first (ascending theta).
  const std::vector<Colour>& layer_colours() const { return colours_; }

 private:
  HeatMapFigure(const EnvironmentResult& environment, std::vector<const RunResult*> runs, const RunResult* overlay,
                const ThetaPalette& palette, const HeatMapOptions& options, const FigureSize& size,
                std::string title);

  const EnvironmentResult* environment_;
  std::vector<const RunResult*> runs_;  // ascending theta: drawn bottom to top
  std::vector<Colour> colours_;
  const RunResult* overlay_;            // may be null
  HeatMapOptions options_;
  std::string title_;
  double em_;
  int width_ = 0;
  int height_ = 0;
  Box map_box_;          // canvas rectangle the map fits in
  MapTransform transform_;
  std::optional<Legend> legend_;
  Point legend_at_;
};

}  // namespace surecover::render
