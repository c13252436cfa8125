// Purpose: the narrow drawing interface every backend implements (Cairo, OSMesa) and every
// figure composer draws on: filled polygons with holes, stroked polylines, markers, text.
#pragma once

#include "render/colour.h"

#include <string>
#include <string_view>
#include <vector>

namespace surecover::render {

// Canvas coordinates: units of the figure's pixel grid, origin at the top-left corner, x to
// the right, y down; pixel (i, j) covers [i, i + 1] x [j, j + 1]. Vector backends scale
// the same coordinates to the page, so a figure is laid out once for every format.
struct Point {
  double x = 0.0;
  double y = 0.0;
};

using Path = std::vector<Point>;  // an open list of points; a ring is closed implicitly

enum class MarkerShape { kCircle, kSquare, kTriangle, kDiamond, kInvertedTriangle };

enum class TextAlign { kLeft, kCentre, kRight };

class Canvas {
 public:
  virtual ~Canvas() = default;

  // Fills the rings as one shape with the even-odd rule: a polygon's holes (and the
  // polygons of a multi-polygon) go into one call, whatever their orientation. One call is
  // one filled path in vector output.
  virtual void fill_polygon(const std::vector<Path>& rings, const Colour& colour) = 0;

  // Strokes a polyline of `width` units with round joins and caps; `closed` joins the last
  // point to the first. Overlapping parts of one stroke are painted once (alpha included).
  virtual void stroke_polyline(const Path& points, double width, const Colour& colour, bool closed) = 0;

  // A marker of `size` units (width of its bounding square) centred on `centre`, filled
  // and outlined (outline_width 0: no outline). Outlines come from marker_outline().
  virtual void draw_marker(Point centre, MarkerShape shape, double size, const Colour& fill,
                           const Colour& outline, double outline_width) = 0;

  // One line of UTF-8 text in the figure font (font.h) at an em size of `size` units, its
  // baseline through `anchor`, aligned there as `align` says along the text direction and
  // rotated by `angle_deg` counter-clockwise on the page (90: reading upwards). Advances
  // are the font's unhinted ones, so widths equal Font::text_width() on every backend.
  virtual void draw_text(Point anchor, std::string_view text, double size, const Colour& colour,
                         TextAlign align, double angle_deg) = 0;

  // Ends drawing and returns the encoded file (PNG, SVG or PDF bytes). Call once; the
  // canvas draws nothing after it.
  virtual std::string finish() = 0;
};

}  // namespace surecover::render
