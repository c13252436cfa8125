// Purpose: layout and drawing of a plan's frames.
#include "render/plan_frame.h"

#include "render/font.h"
#include "render/marker.h"
#include "render/palette.h"
#include "render/playback_style.h"
#include "render/result_set.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <vector>

namespace surecover::render {
namespace {

// Proportions of em.
constexpr double kMargin = 0.8;
constexpr double kTitleBand = 2.0;
constexpr double kTitleSize = 1.1;
constexpr double kCaptionBand = 2.6;
constexpr double kCaptionSize = 0.9;
constexpr double kKeySize = 0.75;
constexpr double kWallWidth = 0.16;  // drawn twice as wide, half of it under W's fill

// "730,337.1": one decimal, thousands grouped (v >= 0, as lengths are).
std::string fixed1(double v) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.1f", std::max(v, 0.0));
  const std::string text = buffer;
  const std::size_t dot = text.find('.');
  return grouped(std::stoull(text.substr(0, dot))) + text.substr(dot);
}

std::string percent(double ratio) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f %%", ratio * 100.0);
  return buffer;
}

Point lerp(Point a, Point b, double t) { return {a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t}; }

// Points along the shorter arc from a to b about `centre` (map coordinates, a and b at the
// same distance from it), one every 3 degrees of turn, both ends included.
std::vector<Vec2> arc_points(const Vec2& centre, const Vec2& a, const Vec2& b) {
  const double radius = (a - centre).norm();
  const double a0 = std::atan2(a.y() - centre.y(), a.x() - centre.x());
  const double turn = std::remainder(std::atan2(b.y() - centre.y(), b.x() - centre.x()) - a0, 2 * std::numbers::pi);
  const int pieces = std::max(1, static_cast<int>(std::ceil(std::abs(turn) / (3.0 * std::numbers::pi / 180.0))));
  std::vector<Vec2> points{a};
  for (int k = 1; k < pieces; ++k) {
    const double angle = a0 + turn * k / pieces;
    points.push_back(centre + radius * Vec2(std::cos(angle), std::sin(angle)));
  }
  points.push_back(b);
  return points;
}

}  // namespace

std::string grouped(std::size_t value) {
  const std::string digits = std::to_string(value);
  std::string out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

PlanFrameLayout::PlanFrameLayout(const SavedPlan& plan, int width_px) : width_(width_px) {
  if (width_px < 200 || width_px > 7680 || width_px % 2 != 0)
    throw std::invalid_argument("frame width must be even and 200 .. 7680 pixels, got " + std::to_string(width_px));
  em_ = width_px / 60.0;
  const Box world = bounding_box(plan.environment);
  const double margin = kMargin * em_;
  const double pad = 2 * kWallWidth * em_;
  const double map_w = width_ - 2 * margin;
  const double map_h = (map_w - 2 * pad) * world.height() / std::max(world.width(), 1e-12) + 2 * pad;
  const double top = margin + kTitleBand * em_;
  const double raw_height = top + map_h + kCaptionBand * em_ + margin;
  height_ = static_cast<int>(std::ceil(raw_height));
  height_ += height_ % 2;
  map_box_ = {margin, top, margin + map_w, top + map_h};
  transform_ = MapTransform(world, {map_box_.x0 + pad, map_box_.y0 + pad, map_box_.x1 - pad, map_box_.y1 - pad});
  caption_baseline_ = map_box_.y1 + 1.35 * em_;
  progress_bar_ = {margin, map_box_.y1 + 1.85 * em_, width_ - margin, map_box_.y1 + 2.15 * em_};
}

PlanFrameFigure::PlanFrameFigure(const PlanFrameLayout& layout, const SavedPlan& plan, const PlanFrameState& state)
    : layout_(&layout), plan_(&plan), state_(state) {}

void PlanFrameFigure::draw(Canvas& canvas) const {
  const PlanFrameLayout& l = *layout_;
  const MapTransform& t = l.transform();
  const double em = l.em(), w = l.width(), h = l.height();
  canvas.fill_polygon({{{0, 0}, {w, 0}, {w, h}, {0, h}}}, kBackground);
  // Walls first, twice their width: W's fill then hides the inner half, so no wall pixel
  // lies inside W and the coverage keeps its true area on screen.
  const std::vector<Path> walls = t.rings(plan_->environment);
  for (const Path& ring : walls) canvas.stroke_polyline(ring, 2 * kWallWidth * em, kWall, true);
  canvas.fill_polygon(walls, kUncovered);
  if (state_.covered != nullptr && !state_.covered->empty()) canvas.fill_polygon(t.rings(*state_.covered), kCoveredSoFar);
  if (state_.step != nullptr && !state_.finished) draw_step(canvas);
  canvas.draw_marker(t(plan_->start), MarkerShape::kCircle, 0.6 * em, kStart, kInk, 0.12 * em);

  const double margin = kMargin * em;
  canvas.draw_text({margin, margin + kTitleSize * em}, plan_->map_name + ", \u03B8max = " + theta_text(plan_->theta_max_deg) + "\u00B0",
                   kTitleSize * em, kInk, TextAlign::kLeft, 0.0);
  draw_key(canvas, {w - margin, margin + kTitleSize * em});
  const std::size_t n = plan_->steps.size();
  const std::string step_text = state_.finished ? "done: " + grouped(n) + " steps"
                                : state_.steps_done == 0 ? "start (" + grouped(n) + " steps)"
                                : "step " + grouped(state_.steps_done) + " of " + grouped(n);
  const double y = l.caption_baseline(), size = kCaptionSize * em;
  canvas.draw_text({margin, y}, step_text, size, kInk, TextAlign::kLeft, 0.0);
  canvas.draw_text({w / 2, y}, "plan length " + fixed1(state_.plan_length) + " of " + fixed1(plan_->plan_length) + " m",
                   size, kInk, TextAlign::kCentre, 0.0);
  canvas.draw_text({w - margin, y}, "covered " + percent(state_.covered_area / plan_->free_area) + " of W", size, kInk,
                   TextAlign::kRight, 0.0);
  const Box& bar = l.progress_bar();
  const double done = n == 0 ? 1.0 : static_cast<double>(state_.steps_done) / static_cast<double>(n);
  canvas.fill_polygon({{{bar.x0, bar.y0}, {bar.x1, bar.y0}, {bar.x1, bar.y1}, {bar.x0, bar.y1}}}, kUncovered);
  const double x1 = bar.x0 + bar.width() * std::clamp(done, 0.0, 1.0);
  if (x1 > bar.x0) canvas.fill_polygon({{{bar.x0, bar.y0}, {x1, bar.y0}, {x1, bar.y1}, {bar.x0, bar.y1}}}, kCoveredSoFar);
}

void PlanFrameFigure::draw_key(Canvas& canvas, Point right_baseline) const {
  struct Item {
    const char* label;
    Colour colour;
    bool line;
  };
  const Item items[] = {{"covered so far", kCoveredSoFar, false}, {"this step covers", kStepRegion, false},
                        {"its sweep", kSweep, false},           {"states before", kStatesBefore, true},
                        {"after", kStatesAfter, true}};
  const Font& font = Font::standard();
  const double em = layout_->em(), size = kKeySize * em, key = 1.1 * size, gap = 0.35 * size, space = 1.0 * size;
  double x = right_baseline.x;
  for (auto it = std::rbegin(items); it != std::rend(items); ++it) {
    x -= font.text_width(it->label, size);
    canvas.draw_text({x, right_baseline.y}, it->label, size, kInk, TextAlign::kLeft, 0.0);
    x -= gap + key;
    const double top = right_baseline.y - 0.75 * size, bottom = right_baseline.y + 0.05 * size;
    if (it->line) canvas.stroke_polyline({{x, (top + bottom) / 2}, {x + key, (top + bottom) / 2}}, 0.3 * size, it->colour, false);
    else canvas.fill_polygon({{{x, top}, {x + key, top}, {x + key, bottom}, {x, bottom}}}, it->colour);
    x -= space;
  }
}

void PlanFrameFigure::draw_step(Canvas& canvas) const {
  const MapTransform& t = layout_->transform();
  const double em = layout_->em();
  const SavedStep& s = *state_.step;
  const Point p = t(s.from_p), q = t(s.from_q), p2 = t(s.to_p), q2 = t(s.to_q);
  // The sweep: every path from [p, q] under every heading error lies in p, q', p', q.
  canvas.fill_polygon({{p, q2, p2, q}}, kSweep);
  if (state_.step_region != nullptr && !state_.step_region->empty())
    canvas.fill_polygon(t.rings(*state_.step_region), kStepRegion);
  canvas.stroke_polyline({p, q2}, 0.06 * em, kSweepEdge, false);
  canvas.stroke_polyline({q, p2}, 0.06 * em, kSweepEdge, false);

  // Heading u from the middle of the possible states, and the cone u +- theta_max.
  const Point origin = lerp(p, q, 0.5);
  const Point landing = lerp(p2, q2, 0.5);
  const double reach = std::max(std::hypot(landing.x - origin.x, landing.y - origin.y), 1.5 * em);
  const double u = s.u_deg * std::numbers::pi / 180.0, theta = plan_->theta_max_deg * std::numbers::pi / 180.0;
  const auto ray = [&](double angle, double length) {  // canvas y points down
    return Point{origin.x + std::cos(angle) * length, origin.y - std::sin(angle) * length};
  };
  canvas.fill_polygon({{origin, ray(u - theta, reach), ray(u + theta, reach)}}, kHeading.with_alpha(0.25));
  canvas.stroke_polyline({ray(u - theta, reach), origin, ray(u + theta, reach)}, 0.05 * em, kHeading, false);
  const double head = 0.6 * em;
  canvas.stroke_polyline({origin, ray(u, 0.6 * reach)}, 0.1 * em, kHeading, false);
  const Point tip = ray(u, 0.6 * reach);
  const Point back{tip.x - std::cos(u) * head, tip.y + std::sin(u) * head};
  const Point side{-std::sin(u) * head * 0.45, -std::cos(u) * head * 0.45};
  canvas.fill_polygon({{tip, {back.x + side.x, back.y + side.y}, {back.x - side.x, back.y - side.y}}}, kHeading);

  // Possible states: before (black), after (vermillion); a single point as a dot; on a
  // sub-arc (about `centre`, map coordinates) the shorter arc from a to b.
  const auto states = [&](const Vec2& a_map, const Vec2& b_map, const std::optional<Vec2>& centre, const Colour& colour) {
    const Point a = t(a_map), b = t(b_map);
    if (std::hypot(b.x - a.x, b.y - a.y) < 0.2 * em) {
      canvas.draw_marker(lerp(a, b, 0.5), MarkerShape::kCircle, 0.45 * em, colour, colour, 0.0);
    } else if (centre) {
      canvas.stroke_polyline(t.path(arc_points(*centre, a_map, b_map)), 0.3 * em, colour, false);
    } else {
      canvas.stroke_polyline({a, b}, 0.3 * em, colour, false);
    }
  };
  states(s.from_p, s.from_q, s.from_arc_centre, kStatesBefore);
  states(s.to_p, s.to_q, s.to_arc_centre, kStatesAfter);
}

}  // namespace surecover::render
