// Purpose: a figure legend (title, then one row per entry: a key and a label) shared by
// the heat maps and the chart.
#pragma once

#include "render/canvas.h"
#include "render/font.h"

#include <string>
#include <vector>

namespace surecover::render {

struct LegendEntry {
  enum class Key {
    kSwatch,  // filled rectangle of `colour`
    kLine,    // line of `colour`, with a marker when has_marker
    kDashed,  // dashed line of `colour`
    kMarker,  // marker only
    kNone,    // text only
  };
  Key key = Key::kSwatch;
  std::string label;
  Colour colour;
  bool has_marker = false;
  MarkerShape marker = MarkerShape::kCircle;
  Colour marker_fill;
  Colour marker_outline;

  static LegendEntry swatch(std::string label, Colour colour);
  static LegendEntry line(std::string label, Colour colour);
  static LegendEntry dashed(std::string label, Colour colour);
  // A line of `colour` with a marker of that colour outlined in `outline` (chart series).
  static LegendEntry series(std::string label, Colour colour, MarkerShape shape, Colour outline);
  static LegendEntry marker_only(std::string label, MarkerShape shape, Colour fill, Colour outline);
  static LegendEntry text(std::string label);
};

class Legend {
 public:
  // Lays out the entries for body text of `em` units.
  Legend(std::string title, std::vector<LegendEntry> entries, double em, const Font& font);
  double width() const { return width_; }
  double height() const { return height_; }
  // Draws the framed legend with its top-left corner at `top_left`.
  void draw(Canvas& canvas, Point top_left) const;

 private:
  std::string title_;
  std::vector<LegendEntry> entries_;
  double em_;
  double width_ = 0.0;
  double height_ = 0.0;
};

}  // namespace surecover::render
