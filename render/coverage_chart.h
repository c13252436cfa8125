// Purpose: the paper's Fig. 10: coverage ratio against theta_max, one line with markers per
// environment, with axes, ticks, grid and legend. Drawn from results only.
#pragma once

#include "render/figure.h"
#include "render/legend.h"
#include "render/map_transform.h"
#include "render/result_set.h"

#include <optional>
#include <string>
#include <vector>

namespace surecover::render {

class CoverageChartFigure final : public Figure {
 public:
  // Height: size.height_px, or 0.6 x the width.
  CoverageChartFigure(const ResultSet& results, const FigureSize& size, bool title = true);

  int width() const override { return width_; }
  int height() const override { return height_; }
  void draw(Canvas& canvas) const override;

  // Canvas point of (theta_max in degrees, coverage ratio).
  Point at(double theta_max_deg, double ratio) const;

 private:
  struct Series {
    std::string name;
    std::vector<std::pair<double, double>> points;  // (theta_max_deg, ratio), ascending theta
  };
  std::vector<Series> series_;
  bool title_;
  double em_;
  int width_ = 0;
  int height_ = 0;
  Box plot_;                 // canvas rectangle of the axes
  double x_min_ = 0, x_max_ = 1, x_step_ = 1;  // degrees
  std::optional<Legend> legend_;
  Point legend_at_;
};

}  // namespace surecover::render
