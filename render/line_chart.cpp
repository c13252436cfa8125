// Purpose: layout and drawing of the log-log line chart.
#include "render/line_chart.h"

#include "render/dash.h"
#include "render/chart_style.h"
#include "render/font.h"
#include "render/marker.h"
#include "render/palette.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace surecover::render {
namespace {

using namespace chart_style;  // marker shapes and sizes shared by the charts

// "0.01", "1", "1000", "1e+06": the label of decade 10^k.
std::string decade_label(int k) {
  if (k >= -3 && k <= 5) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.*f", k < 0 ? -k : 0, std::pow(10.0, k));
    return buffer;
  }
  return "1e" + std::to_string(k);
}

}  // namespace

LogLogChartFigure::LogLogChartFigure(LogLogChart chart, const FigureSize& size)
    : chart_(std::move(chart)), em_(size.font_px()) {
  if (size.width_px < 200) throw std::invalid_argument("figure width must be at least 200 pixels");
  const Font& font = Font::standard();
  double x_lo = INFINITY, x_hi = -INFINITY, y_lo = INFINITY, y_hi = -INFINITY;
  std::vector<LegendEntry> entries;
  for (std::size_t i = 0; i < chart_.series.size(); ++i) {
    const ChartSeries& s = chart_.series[i];
    for (const auto& [x, y] : s.points) {
      if (!(x > 0.0) || !(y > 0.0) || !std::isfinite(x) || !std::isfinite(y))
        throw std::invalid_argument("chart series '" + s.name + "': points must be positive and finite");
      x_lo = std::min(x_lo, x), x_hi = std::max(x_hi, x);
      y_lo = std::min(y_lo, y), y_hi = std::max(y_hi, y);
    }
    entries.push_back(s.dashed_line ? LegendEntry::dashed(s.name, category_colour(i))
                                    : LegendEntry::series(s.name, category_colour(i), kShapes[i % kShapes.size()],
                                                          kBackground));
  }
  if (!(x_lo <= x_hi)) x_lo = 1, x_hi = 10, y_lo = 1, y_hi = 10;  // no points: one decade
  lx0_ = std::floor(std::log10(x_lo)), lx1_ = std::max(std::ceil(std::log10(x_hi)), lx0_ + 1);
  ly0_ = std::floor(std::log10(y_lo)), ly1_ = std::max(std::ceil(std::log10(y_hi)), ly0_ + 1);
  legend_.emplace("", std::move(entries), em_, font);

  width_ = size.width_px;
  height_ = size.height_px > 0 ? size.height_px : static_cast<int>(std::lround(0.6 * size.width_px));
  const double margin = kMargin * em_;
  double widest = 0.0;
  for (int k = static_cast<int>(ly0_); k <= static_cast<int>(ly1_); ++k)
    widest = std::max(widest, font.text_width(decade_label(k), kTick * em_));
  const double left = margin + 1.6 * em_ + widest + 0.6 * em_;
  const double right = width_ - margin - legend_->width() - em_;
  const double top = margin + (chart_.title.empty() ? 0.5 * em_ : 2.6 * em_);
  const double bottom = height_ - margin - 1.6 * em_ - 1.8 * em_;
  if (right - left < 4 * em_ || bottom - top < 4 * em_) throw std::invalid_argument("figure too small for the chart");
  plot_ = {left, top, right, bottom};
  legend_at_ = {width_ - margin - legend_->width(), top};
}

Point LogLogChartFigure::at(double x, double y) const {
  return {plot_.x0 + (std::log10(x) - lx0_) / (lx1_ - lx0_) * plot_.width(),
          plot_.y1 - (std::log10(y) - ly0_) / (ly1_ - ly0_) * plot_.height()};
}

void LogLogChartFigure::draw(Canvas& canvas) const {
  const double w = width_, h = height_;
  canvas.fill_polygon({{{0, 0}, {w, 0}, {w, h}, {0, h}}}, kBackground);
  const double tick = 0.35 * em_;
  // Decade grid lines and labels, minor ticks at 2..9 x 10^k.
  for (int k = static_cast<int>(ly0_); k <= static_cast<int>(ly1_); ++k) {
    const double y = at(std::pow(10.0, lx0_), std::pow(10.0, k)).y;
    canvas.stroke_polyline({{plot_.x0, y}, {plot_.x1, y}}, 0.05 * em_, kGrid, false);
    canvas.draw_text({plot_.x0 - tick - 0.3 * em_, y + 0.32 * em_}, decade_label(k), kTick * em_, kInk,
                     TextAlign::kRight, 0.0);
    for (int m = 2; m <= 9 && k < static_cast<int>(ly1_); ++m) {
      const double ym = at(std::pow(10.0, lx0_), m * std::pow(10.0, k)).y;
      canvas.stroke_polyline({{plot_.x0 - 0.5 * tick, ym}, {plot_.x0, ym}}, 0.05 * em_, kInk, false);
    }
  }
  for (int k = static_cast<int>(lx0_); k <= static_cast<int>(lx1_); ++k) {
    const double x = at(std::pow(10.0, k), std::pow(10.0, ly0_)).x;
    canvas.stroke_polyline({{x, plot_.y0}, {x, plot_.y1}}, 0.05 * em_, kGrid, false);
    canvas.draw_text({x, plot_.y1 + tick + 1.0 * em_}, decade_label(k), kTick * em_, kInk, TextAlign::kCentre, 0.0);
    for (int m = 2; m <= 9 && k < static_cast<int>(lx1_); ++m) {
      const double xm = at(m * std::pow(10.0, k), std::pow(10.0, ly0_)).x;
      canvas.stroke_polyline({{xm, plot_.y1}, {xm, plot_.y1 + 0.5 * tick}}, 0.05 * em_, kInk, false);
    }
  }
  canvas.stroke_polyline({{plot_.x0, plot_.y0}, {plot_.x0, plot_.y1}, {plot_.x1, plot_.y1}}, 0.08 * em_, kInk, false);
  for (std::size_t i = 0; i < chart_.series.size(); ++i) {
    Path line;
    for (const auto& [x, y] : chart_.series[i].points) line.push_back(at(x, y));
    if (chart_.series[i].dashed_line) {
      for (const Path& dash : dash_polyline(line, 0.6 * em_, 0.4 * em_, false))
        canvas.stroke_polyline(dash, kLineWidth * em_, category_colour(i), false);
    } else {
      canvas.stroke_polyline(line, kLineWidth * em_, category_colour(i), false);
    }
  }
  for (std::size_t i = 0; i < chart_.series.size(); ++i) {
    if (chart_.series[i].dashed_line) continue;
    for (const auto& [x, y] : chart_.series[i].points)
      canvas.draw_marker(at(x, y), kShapes[i % kShapes.size()], kMarkerSize * em_, category_colour(i), kBackground,
                         0.08 * em_);
  }
  canvas.draw_text({(plot_.x0 + plot_.x1) / 2, plot_.y1 + tick + 2.8 * em_}, chart_.x_label, em_, kInk,
                   TextAlign::kCentre, 0.0);
  canvas.draw_text({kMargin * em_ + 1.0 * em_, (plot_.y0 + plot_.y1) / 2}, chart_.y_label, em_, kInk,
                   TextAlign::kCentre, 90.0);
  if (!chart_.title.empty())
    canvas.draw_text({kMargin * em_, kMargin * em_ + kTitleSize * em_}, chart_.title, kTitleSize * em_, kInk,
                     TextAlign::kLeft, 0.0);
  legend_->draw(canvas, legend_at_);
}

}  // namespace surecover::render
