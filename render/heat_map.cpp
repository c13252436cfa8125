// Purpose: layout and drawing of map figures.
#include "render/heat_map.h"

#include "render/dash.h"
#include "render/scale_bar.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace surecover::render {
namespace {

// Proportions of em.
constexpr double kMargin = 1.0;
constexpr double kTitleBand = 2.1;   // title row height
constexpr double kTitleSize = 1.2;
constexpr double kBottomBand = 2.4;  // scale bar row height
constexpr double kWallWidth = 0.16;  // wall line width
constexpr double kLegendGap = 1.0;
constexpr std::size_t kPathPiece = 32;  // steps of the nominal path per stroke

std::string percent(double ratio) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f %%", ratio * 100.0);
  return buffer;
}

std::string degrees(double theta) { return theta_text(theta) + "\u00B0"; }

}  // namespace

HeatMapFigure HeatMapFigure::stacked(const EnvironmentResult& environment, const ThetaPalette& palette,
                                     const HeatMapOptions& options, const FigureSize& size) {
  std::vector<const RunResult*> runs;
  for (const RunResult& r : environment.runs) runs.push_back(&r);
  const RunResult* overlay = runs.empty() ? nullptr : runs.front();
  if (options.overlay_theta) {
    for (const RunResult* r : runs)
      if (std::fabs(r->theta_max_deg - *options.overlay_theta) < 1e-9) overlay = r;
  }
  return HeatMapFigure(environment, std::move(runs), overlay, palette, options, size,
                       environment.name + ": certainly covered region by \u03B8max");
}

HeatMapFigure HeatMapFigure::single(const EnvironmentResult& environment, std::size_t run_index,
                                    const ThetaPalette& palette, const HeatMapOptions& options, const FigureSize& size) {
  if (run_index >= environment.runs.size()) throw std::out_of_range("HeatMapFigure::single: no such run");
  const RunResult* run = &environment.runs[run_index];
  return HeatMapFigure(environment, {run}, run, palette, options, size,
                       environment.name + ", \u03B8max = " + degrees(run->theta_max_deg) + ": coverage " +
                           percent(run->coverage_ratio));
}

HeatMapFigure::HeatMapFigure(const EnvironmentResult& environment, std::vector<const RunResult*> runs,
                             const RunResult* overlay, const ThetaPalette& palette, const HeatMapOptions& options,
                             const FigureSize& size, std::string title)
    : environment_(&environment), runs_(std::move(runs)), overlay_(overlay), options_(options),
      title_(std::move(title)), em_(size.font_px()) {
  if (size.width_px < 200) throw std::invalid_argument("figure width must be at least 200 pixels");
  const Font& font = Font::standard();
  for (const RunResult* r : runs_) colours_.push_back(palette.colour(r->theta_max_deg));

  if (options_.legend) {
    std::vector<LegendEntry> entries;
    for (std::size_t i = runs_.size(); i-- > 0;)  // top layer first, as it is seen
      entries.push_back(LegendEntry::swatch(degrees(runs_[i]->theta_max_deg) + ": " + percent(runs_[i]->coverage_ratio),
                                            colours_[i]));
    entries.push_back(LegendEntry::swatch("not covered", kUncovered));
    if (overlay_ != nullptr && options_.start_marker)
      entries.push_back(LegendEntry::marker_only("start", MarkerShape::kCircle, kStart, kInk));
    if (overlay_ != nullptr && options_.envelope)
      entries.push_back(LegendEntry::dashed("envelope (Thm. 2), " + degrees(overlay_->theta_max_deg), kEnvelope));
    if (overlay_ != nullptr && options_.path && overlay_->nominal_path.size() > 1)
      entries.push_back(LegendEntry::line("nominal path, " + degrees(overlay_->theta_max_deg), kPath.with_alpha(1.0)));
    if (runs_.size() > 1 && !environment.failed_thetas.empty()) {
      std::string failed = "failed:";
      for (const double t : environment.failed_thetas) {
        failed += ' ';  // appended piecewise: GCC 12 warns falsely on " " + string
        failed += degrees(t);
      }
      entries.push_back(LegendEntry::text(failed));
    }
    legend_.emplace("\u03B8max: coverage", std::move(entries), em_, font);
  }

  const Box world = bounding_box(environment.environment);
  const double margin = kMargin * em_;
  const double top = margin + (options_.title ? kTitleBand * em_ : 0.0);
  const double bottom_band = options_.scale_bar ? kBottomBand * em_ : 0.0;
  const double legend_w = legend_ ? legend_->width() + kLegendGap * em_ : 0.0;
  width_ = size.width_px;
  const double map_w = width_ - 2 * margin - legend_w;
  if (map_w < 4 * em_) throw std::invalid_argument("figure too narrow for its legend: use a larger width");
  const double pad = kWallWidth * em_;  // keeps the wall lines inside the box
  double map_h;
  if (size.height_px > 0) {
    height_ = size.height_px;
    map_h = height_ - top - bottom_band - margin;
    if (map_h < 4 * em_) throw std::invalid_argument("figure too low for its map: use a larger height");
  } else {
    map_h = (map_w - 2 * pad) * world.height() / std::max(world.width(), 1e-12) + 2 * pad;
    const double legend_h = legend_ ? legend_->height() : 0.0;
    height_ = static_cast<int>(std::ceil(top + std::max(map_h, legend_h) + bottom_band + margin));
  }
  map_box_ = {margin, top, margin + map_w, top + map_h};
  transform_ = MapTransform(world, {map_box_.x0 + pad, map_box_.y0 + pad, map_box_.x1 - pad, map_box_.y1 - pad});
  legend_at_ = {width_ - margin - (legend_ ? legend_->width() : 0.0), top};
}

void HeatMapFigure::draw(Canvas& canvas) const {
  const double w = width_, h = height_;
  canvas.fill_polygon({{{0, 0}, {w, 0}, {w, h}, {0, h}}}, kBackground);
  const Polygon& map = environment_->environment;
  // Free space no plan covers, then the layers bottom (smallest theta) to top.
  canvas.fill_polygon(transform_.rings(map), kUncovered);
  for (std::size_t i = 0; i < runs_.size(); ++i) canvas.fill_polygon(transform_.rings(runs_[i]->ccr), colours_[i]);
  if (overlay_ != nullptr && options_.path && overlay_->nominal_path.size() > 1) {
    // In pieces of kPathPiece steps: a plan can have 10^5 steps crossing each other, and
    // one stroke of it all would make the backend resolve every crossing. Where pieces
    // cross, the translucent colour adds up and shows where the path runs often.
    const Path path = transform_.path(overlay_->nominal_path);
    for (std::size_t i = 0; i + 1 < path.size(); i += kPathPiece)
      canvas.stroke_polyline(Path(path.begin() + i, path.begin() + std::min(path.size(), i + kPathPiece + 1)),
                             std::max(0.5, 0.04 * em_), kPath, false);
  }
  // Walls: the outer boundary and every hole (holes stay background inside).
  for (const Path& ring : transform_.rings(map)) canvas.stroke_polyline(ring, kWallWidth * em_, kWall, true);
  // The envelope after the walls: where it is all of W its outline runs along them.
  if (overlay_ != nullptr && options_.envelope) {
    for (const Path& ring : transform_.rings(overlay_->envelope))
      for (const Path& d : dash_polyline(ring, 0.5 * em_, 0.3 * em_, true))
        canvas.stroke_polyline(d, 0.1 * em_, kEnvelope, false);
  }
  if (overlay_ != nullptr && options_.start_marker)
    canvas.draw_marker(transform_(overlay_->start), MarkerShape::kCircle, 0.75 * em_, kStart, kInk, 0.14 * em_);

  if (options_.title)
    canvas.draw_text({kMargin * em_, kMargin * em_ + kTitleSize * em_}, title_, kTitleSize * em_, kInk,
                     TextAlign::kLeft, 0.0);
  if (legend_) legend_->draw(canvas, legend_at_);
  if (options_.scale_bar)
    draw_scale_bar(canvas, {map_box_.x0 + 0.3 * em_, map_box_.y1 + 1.3 * em_}, transform_.scale(),
                   0.3 * map_box_.width(), em_);
}

}  // namespace surecover::render
