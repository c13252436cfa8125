// Purpose: a generic chart of lines with markers on logarithmic axes (both base 10), with
// decade grid, axis titles and a legend; for measured series such as the graph-construction
// time against node count of docs/PERFORMANCE.md. Drawn from the given points only.
#pragma once

#include "render/figure.h"
#include "render/legend.h"
#include "render/map_transform.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace surecover::render {

struct ChartSeries {
  std::string name;
  std::vector<std::pair<double, double>> points;  // (x, y), both > 0, drawn in this order
  bool dashed_line = false;                       // a reference line (no markers)
};

struct LogLogChart {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<ChartSeries> series;
};

class LogLogChartFigure final : public Figure {
 public:
  // Height: size.height_px, or 0.6 x the width. Throws std::invalid_argument for a point
  // that is not positive and finite, or a figure too small for the axes.
  LogLogChartFigure(LogLogChart chart, const FigureSize& size);

  int width() const override { return width_; }
  int height() const override { return height_; }
  void draw(Canvas& canvas) const override;

  // Canvas point of data point (x, y).
  Point at(double x, double y) const;

 private:
  LogLogChart chart_;
  double em_;
  int width_ = 0;
  int height_ = 0;
  Box plot_;
  double lx0_ = 0, lx1_ = 1, ly0_ = 0, ly1_ = 1;  // log10 extents of the axes (whole decades)
  std::optional<Legend> legend_;
  Point legend_at_;
};

}  // namespace surecover::render
