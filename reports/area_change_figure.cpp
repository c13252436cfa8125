// Purpose: layout and drawing of the area-change picture (the layout of render/heat_map).
#include "reports/area_change_figure.h"

#include "render/font.h"
#include "render/palette.h"
#include "render/scale_bar.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace surecover::reports {
namespace {

using namespace surecover::render;

constexpr double kMargin = 1.0;      // proportions of em
constexpr double kTitleBand = 2.1;
constexpr double kTitleSize = 1.2;
constexpr double kBottomBand = 2.4;
constexpr double kWallWidth = 0.16;
constexpr double kLegendGap = 1.0;

std::string square_metres(double a) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.4g m\u00B2", a);
  return buffer;
}

}  // namespace

AreaChangeFigure::AreaChangeFigure(const Polygon& environment, const MultiPolygon& new_region, const AreaChange& change,
                                   std::string title, const FigureSize& size)
    : environment_(&environment), new_region_(&new_region), change_(&change), title_(std::move(title)),
      em_(size.font_px()) {
  if (size.width_px < 200) throw std::invalid_argument("figure width must be at least 200 pixels");
  legend_.emplace("change of the certainly covered region",
                  std::vector<LegendEntry>{LegendEntry::swatch("gained: " + square_metres(change.gained_area), kGained),
                                           LegendEntry::swatch("lost: " + square_metres(change.lost_area), kLost),
                                           LegendEntry::swatch("covered by both", kKept),
                                           LegendEntry::swatch("covered by neither", kUncovered)},
                  em_, Font::standard());
  const Box world = bounding_box(environment);
  const double margin = kMargin * em_;
  const double top = margin + kTitleBand * em_;
  width_ = size.width_px;
  const double map_w = width_ - 2 * margin - legend_->width() - kLegendGap * em_;
  if (map_w < 4 * em_) throw std::invalid_argument("figure too narrow for its legend: use a larger width");
  const double pad = kWallWidth * em_;
  const double map_h = (map_w - 2 * pad) * world.height() / std::max(world.width(), 1e-12) + 2 * pad;
  height_ = static_cast<int>(std::ceil(top + std::max(map_h, legend_->height()) + kBottomBand * em_ + margin));
  map_box_ = {margin, top, margin + map_w, top + map_h};
  transform_ = MapTransform(world, {map_box_.x0 + pad, map_box_.y0 + pad, map_box_.x1 - pad, map_box_.y1 - pad});
  legend_at_ = {width_ - margin - legend_->width(), top};
}

void AreaChangeFigure::draw(Canvas& canvas) const {
  const double w = width_, h = height_;
  canvas.fill_polygon({{{0, 0}, {w, 0}, {w, h}, {0, h}}}, kBackground);
  canvas.fill_polygon(transform_.rings(*environment_), kUncovered);
  // The new region, then what it gained on top (so the rest of it is what both cover), then
  // what it lost (outside the new region). Thin slivers get an outline of their colour so
  // they stay visible at any scale.
  canvas.fill_polygon(transform_.rings(*new_region_), kKept);
  for (const auto& [region, colour] : {std::pair{&change_->gained, kGained}, std::pair{&change_->lost, kLost}}) {
    const std::vector<Path> rings = transform_.rings(*region);
    if (rings.empty()) continue;
    canvas.fill_polygon(rings, colour);
    for (const Path& ring : rings) canvas.stroke_polyline(ring, 0.12 * em_, colour, true);
  }
  for (const Path& ring : transform_.rings(*environment_)) canvas.stroke_polyline(ring, kWallWidth * em_, kWall, true);
  canvas.draw_text({kMargin * em_, kMargin * em_ + kTitleSize * em_}, title_, kTitleSize * em_, kInk, TextAlign::kLeft, 0.0);
  legend_->draw(canvas, legend_at_);
  draw_scale_bar(canvas, {map_box_.x0 + 0.3 * em_, map_box_.y1 + 1.3 * em_}, transform_.scale(), 0.3 * map_box_.width(),
                 em_);
}

}  // namespace surecover::reports
