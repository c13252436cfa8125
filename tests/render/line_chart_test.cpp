// Purpose: the log-log line chart (render/line_chart.h): decade mapping, bad points, and that
// it renders on the vector backend.
#include "render/figure_writer.h"
#include "render/line_chart.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace surecover::render {
namespace {

LogLogChart two_series() {
  return {"t", "nodes", "seconds",
          {{"a", {{100, 0.01}, {1000, 0.3}, {10000, 9.0}}, false}, {"ref", {{100, 0.01}, {10000, 10.0}}, true}}};
}

TEST(LogLogChart, DecadesAreEquallySpacedAndAxesCoverWholeDecades) {
  const LogLogChartFigure f(two_series(), FigureSize{1200, 720});
  const Point a = f.at(100, 0.01), b = f.at(1000, 0.1), c = f.at(10000, 1.0);
  EXPECT_NEAR(b.x - a.x, c.x - b.x, 1e-9);
  EXPECT_NEAR(a.y - b.y, b.y - c.y, 1e-9);
  EXPECT_LT(b.y, a.y);  // larger values higher up
  EXPECT_GT(f.at(100, 10.0).y, 0.0);  // 10 s (the top decade) is on the canvas
  EXPECT_LT(f.at(10000, 0.01).x, f.width());
}

TEST(LogLogChart, RejectsPointsThatAreNotPositive) {
  LogLogChart bad = two_series();
  bad.series[0].points.push_back({0.0, 1.0});
  EXPECT_THROW(LogLogChartFigure(bad, FigureSize{1200, 720}), std::invalid_argument);
  bad.series[0].points.back() = {10.0, NAN};
  EXPECT_THROW(LogLogChartFigure(bad, FigureSize{1200, 720}), std::invalid_argument);
}

TEST(LogLogChart, EmptyChartAndSvgOutput) {
  EXPECT_NO_THROW(LogLogChartFigure(LogLogChart{}, FigureSize{800, 480}));
  const std::string svg = render_figure(LogLogChartFigure(two_series(), FigureSize{1200, 720}), Format::kSvg,
                                        Backend::kCairo, 200.0);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
}

}  // namespace
}  // namespace surecover::render
