// Purpose: legend layout and drawing.
#include "render/legend.h"

#include "render/dash.h"
#include "render/palette.h"

#include <algorithm>

namespace surecover::render {
namespace {

// Proportions of em.
constexpr double kPad = 0.6;
constexpr double kRow = 1.45;
constexpr double kKeyWidth = 2.0;
constexpr double kKeyHeight = 0.9;
constexpr double kGap = 0.55;
constexpr double kLabel = 0.9;  // label text size
constexpr double kTitle = 1.0;

}  // namespace

LegendEntry LegendEntry::swatch(std::string label, Colour colour) {
  LegendEntry e;
  e.label = std::move(label);
  e.colour = colour;
  return e;
}

LegendEntry LegendEntry::line(std::string label, Colour colour) {
  LegendEntry e = swatch(std::move(label), colour);
  e.key = Key::kLine;
  return e;
}

LegendEntry LegendEntry::dashed(std::string label, Colour colour) {
  LegendEntry e = swatch(std::move(label), colour);
  e.key = Key::kDashed;
  return e;
}

LegendEntry LegendEntry::series(std::string label, Colour colour, MarkerShape shape, Colour outline) {
  LegendEntry e = line(std::move(label), colour);
  e.has_marker = true;
  e.marker = shape;
  e.marker_fill = colour;
  e.marker_outline = outline;
  return e;
}

LegendEntry LegendEntry::marker_only(std::string label, MarkerShape shape, Colour fill, Colour outline) {
  LegendEntry e;
  e.key = Key::kMarker;
  e.label = std::move(label);
  e.marker = shape;
  e.marker_fill = fill;
  e.marker_outline = outline;
  return e;
}

LegendEntry LegendEntry::text(std::string label) {
  LegendEntry e;
  e.key = Key::kNone;
  e.label = std::move(label);
  return e;
}

Legend::Legend(std::string title, std::vector<LegendEntry> entries, double em, const Font& font)
    : title_(std::move(title)), entries_(std::move(entries)), em_(em) {
  double text = title_.empty() ? 0.0 : font.text_width(title_, kTitle * em);
  for (const LegendEntry& e : entries_)
    text = std::max(text, (e.key == LegendEntry::Key::kNone ? 0.0 : (kKeyWidth + kGap) * em) +
                              font.text_width(e.label, kLabel * em));
  width_ = text + 2 * kPad * em;
  height_ = 2 * kPad * em + (title_.empty() ? 0.0 : kRow * em) + static_cast<double>(entries_.size()) * kRow * em -
            (kRow - 1.0) * em;
}

void Legend::draw(Canvas& canvas, Point top_left) const {
  const double x0 = top_left.x, y0 = top_left.y, x1 = x0 + width_, y1 = y0 + height_;
  const Path frame{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  canvas.fill_polygon({frame}, kBackground);
  canvas.stroke_polyline(frame, 0.06 * em_, kGrid, true);
  const double left = x0 + kPad * em_;
  double top = y0 + kPad * em_;  // top of the current row
  if (!title_.empty()) {
    canvas.draw_text({left, top + 0.8 * em_}, title_, kTitle * em_, kInk, TextAlign::kLeft, 0.0);
    top += kRow * em_;
  }
  for (const LegendEntry& e : entries_) {
    const double mid = top + 0.5 * em_;  // key centre line
    const double kx0 = left, kx1 = left + kKeyWidth * em_;
    switch (e.key) {
      case LegendEntry::Key::kSwatch: {
        const double h = kKeyHeight * em_;
        const Path swatch{{kx0, mid - h / 2}, {kx1, mid - h / 2}, {kx1, mid + h / 2}, {kx0, mid + h / 2}};
        canvas.fill_polygon({swatch}, e.colour);
        canvas.stroke_polyline(swatch, 0.05 * em_, Colour::hex(0x808080), true);
        break;
      }
      case LegendEntry::Key::kLine:
        canvas.stroke_polyline({{kx0, mid}, {kx1, mid}}, 0.14 * em_, e.colour, false);
        break;
      case LegendEntry::Key::kDashed:
        for (const Path& d : dash_polyline({{kx0, mid}, {kx1, mid}}, 0.5 * em_, 0.3 * em_, false))
          canvas.stroke_polyline(d, 0.12 * em_, e.colour, false);
        break;
      case LegendEntry::Key::kMarker:
      case LegendEntry::Key::kNone:
        break;
    }
    if (e.has_marker || e.key == LegendEntry::Key::kMarker)
      canvas.draw_marker({(kx0 + kx1) / 2, mid}, e.marker, 0.62 * em_, e.marker_fill, e.marker_outline, 0.08 * em_);
    const double tx = e.key == LegendEntry::Key::kNone ? left : kx1 + kGap * em_;
    canvas.draw_text({tx, mid + 0.32 * em_}, e.label, kLabel * em_, kInk, TextAlign::kLeft, 0.0);
    top += kRow * em_;
  }
}

}  // namespace surecover::render
