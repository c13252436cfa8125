// Purpose: what a figure composer is (a size and a drawing on any Canvas) and how figures
// are sized: by pixels, or by DPI and physical width.
#pragma once

#include "render/canvas.h"

namespace surecover::render {

// Size of a figure. The layout is in pixel units; vector output puts the same layout on a
// page of width_px / dpi inches. Text, line widths and margins scale with font_px(), so
// a figure looks the same at any resolution.
struct FigureSize {
  int width_px = 1600;  // raster width in pixels (>= 200)
  int height_px = 0;    // raster height in pixels; 0: as the content needs (map aspect ratio)
  double dpi = 200.0;   // pixels per inch: sets the page size of SVG and PDF
  double font_pt = 0.0; // text size in points at `dpi`; 0: width_px / 60 pixels

  // Em size of body text, pixel units.
  double font_px() const { return font_pt > 0.0 ? font_pt * dpi / 72.0 : width_px / 60.0; }
  // Page points per pixel unit (vector output).
  double points_per_px() const { return 72.0 / dpi; }
};

// width_in inches at `dpi` (e.g. 3.5 in at 300 dpi: 1050 px), text at font_pt points.
FigureSize physical_size(double width_in, double dpi, double font_pt = 8.0);

// A figure composer: lays itself out for a size, then draws on any backend's canvas.
class Figure {
 public:
  virtual ~Figure() = default;
  // Canvas size in pixel units (integers: a raster's width and height).
  virtual int width() const = 0;
  virtual int height() const = 0;
  virtual void draw(Canvas& canvas) const = 0;
};

}  // namespace surecover::render
