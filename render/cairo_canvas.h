// Purpose: the Cairo backend: PNG (image surface), SVG and PDF (vector surfaces; vector
// output stays vector, text stays text in PDF).
#pragma once

#include "render/canvas.h"
#include "render/font.h"
#include "render/rgb_image.h"

#include <string>

struct _cairo;
struct _cairo_surface;
struct _cairo_font_face;

namespace surecover::render {

enum class CairoTarget { kPng, kSvg, kPdf };

class CairoCanvas final : public Canvas {
 public:
  // A canvas of width x height units. PNG: one pixel per unit, RGB, cleared to white.
  // SVG and PDF: a page of width x height x points_per_unit points. Throws
  // std::runtime_error when Cairo cannot create the surface.
  CairoCanvas(CairoTarget target, int width, int height, const Font& font, double points_per_unit = 0.75);
  ~CairoCanvas() override;
  CairoCanvas(const CairoCanvas&) = delete;
  CairoCanvas& operator=(const CairoCanvas&) = delete;

  void fill_polygon(const std::vector<Path>& rings, const Colour& colour) override;
  void stroke_polyline(const Path& points, double width, const Colour& colour, bool closed) override;
  void draw_marker(Point centre, MarkerShape shape, double size, const Colour& fill, const Colour& outline,
                   double outline_width) override;
  void draw_text(Point anchor, std::string_view text, double size, const Colour& colour, TextAlign align,
                 double angle_deg) override;
  std::string finish() override;

  // PNG target only: waits for drawing to complete (for timing the raster alone).
  void flush();
  // PNG target only: the raster drawn so far, without encoding it (video frames). Throws
  // std::logic_error for the vector targets.
  RgbImage rgb_image();

 private:
  void check(const char* what) const;

  CairoTarget target_;
  const Font& font_;
  std::string bytes_;  // vector output streamed here by Cairo
  _cairo_surface* surface_ = nullptr;
  _cairo* cr_ = nullptr;
  _cairo_font_face* face_ = nullptr;
};

}  // namespace surecover::render
