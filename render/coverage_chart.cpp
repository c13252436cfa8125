// Purpose: layout and drawing of the coverage-ratio chart.
#include "render/coverage_chart.h"

#include "render/chart_style.h"
#include "render/font.h"
#include "render/marker.h"
#include "render/nice_numbers.h"
#include "render/palette.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace surecover::render {
namespace {

using namespace chart_style;  // marker shapes and sizes shared by the charts

}  // namespace

CoverageChartFigure::CoverageChartFigure(const ResultSet& results, const FigureSize& size, bool title)
    : title_(title), em_(size.font_px()) {
  if (size.width_px < 200) throw std::invalid_argument("figure width must be at least 200 pixels");
  const Font& font = Font::standard();
  std::vector<LegendEntry> entries;
  for (const EnvironmentResult& e : results.environments) {
    Series s{e.name, {}};
    for (const RunResult& r : e.runs) s.points.emplace_back(r.theta_max_deg, r.coverage_ratio);
    const std::size_t i = series_.size();
    entries.push_back(LegendEntry::series(e.name, category_colour(i), kShapes[i % kShapes.size()], kBackground));
    series_.push_back(std::move(s));
  }
  legend_.emplace("", std::move(entries), em_, font);

  const std::vector<double> thetas = results.thetas();
  if (thetas.empty()) {
    x_min_ = 0.0, x_max_ = 1.0;
  } else {
    const double span = thetas.back() - thetas.front();
    const double pad = span > 0 ? 0.05 * span : 0.5;
    x_min_ = thetas.front() - pad, x_max_ = thetas.back() + pad;
  }
  x_step_ = nice_step((x_max_ - x_min_) / 9.0);

  width_ = size.width_px;
  height_ = size.height_px > 0 ? size.height_px : static_cast<int>(std::lround(0.6 * size.width_px));
  const double margin = kMargin * em_;
  const double left = margin + 1.6 * em_ + font.text_width("0.0", kTick * em_) + 0.6 * em_;
  const double right = width_ - margin - legend_->width() - em_;
  const double top = margin + (title_ ? 2.6 * em_ : 0.5 * em_);
  const double bottom = height_ - margin - 1.6 * em_ - 1.8 * em_;
  if (right - left < 4 * em_ || bottom - top < 4 * em_) throw std::invalid_argument("figure too small for the chart");
  plot_ = {left, top, right, bottom};
  legend_at_ = {width_ - margin - legend_->width(), top};
}

Point CoverageChartFigure::at(double theta_max_deg, double ratio) const {
  return {plot_.x0 + (theta_max_deg - x_min_) / (x_max_ - x_min_) * plot_.width(),
          plot_.y1 - std::clamp(ratio, 0.0, 1.0) * plot_.height()};
}

void CoverageChartFigure::draw(Canvas& canvas) const {
  const double w = width_, h = height_;
  canvas.fill_polygon({{{0, 0}, {w, 0}, {w, h}, {0, h}}}, kBackground);
  // Grid and ticks.
  const double tick = 0.35 * em_;
  for (int k = 0; k <= 10; k += 2) {
    const double y = at(0.0, k / 10.0).y;
    canvas.stroke_polyline({{plot_.x0, y}, {plot_.x1, y}}, 0.05 * em_, kGrid, false);
    canvas.stroke_polyline({{plot_.x0 - tick, y}, {plot_.x0, y}}, 0.07 * em_, kInk, false);
    canvas.draw_text({plot_.x0 - tick - 0.3 * em_, y + 0.32 * em_}, tick_label(k / 10.0, 0.1), kTick * em_, kInk,
                     TextAlign::kRight, 0.0);
  }
  for (double t = std::ceil(x_min_ / x_step_ - 1e-9) * x_step_; t <= x_max_ + 1e-9; t += x_step_) {
    const double x = at(t, 0.0).x;
    canvas.stroke_polyline({{x, plot_.y0}, {x, plot_.y1}}, 0.05 * em_, kGrid, false);
    canvas.stroke_polyline({{x, plot_.y1}, {x, plot_.y1 + tick}}, 0.07 * em_, kInk, false);
    canvas.draw_text({x, plot_.y1 + tick + 1.0 * em_}, tick_label(t, x_step_), kTick * em_, kInk, TextAlign::kCentre,
                     0.0);
  }
  // Axes.
  canvas.stroke_polyline({{plot_.x0, plot_.y0}, {plot_.x0, plot_.y1}, {plot_.x1, plot_.y1}}, 0.08 * em_, kInk, false);
  // Series: lines first, then markers on top.
  for (std::size_t i = 0; i < series_.size(); ++i) {
    Path line;
    for (const auto& [theta, ratio] : series_[i].points) line.push_back(at(theta, ratio));
    canvas.stroke_polyline(line, kLineWidth * em_, category_colour(i), false);
  }
  for (std::size_t i = 0; i < series_.size(); ++i)
    for (const auto& [theta, ratio] : series_[i].points)
      canvas.draw_marker(at(theta, ratio), kShapes[i % kShapes.size()], kMarkerSize * em_, category_colour(i),
                         kBackground, 0.08 * em_);
  // Labels.
  canvas.draw_text({(plot_.x0 + plot_.x1) / 2, plot_.y1 + tick + 2.8 * em_}, "\u03B8max (degrees)", em_, kInk,
                   TextAlign::kCentre, 0.0);
  canvas.draw_text({kMargin * em_ + 1.0 * em_, (plot_.y0 + plot_.y1) / 2}, "coverage ratio (CCR area / area of W)",
                   em_, kInk, TextAlign::kCentre, 90.0);
  if (title_)
    canvas.draw_text({kMargin * em_, kMargin * em_ + kTitleSize * em_}, "Coverage ratio against \u03B8max",
                     kTitleSize * em_, kInk, TextAlign::kLeft, 0.0);
  legend_->draw(canvas, legend_at_);
}

}  // namespace surecover::render
