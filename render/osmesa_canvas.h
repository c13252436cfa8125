// Purpose: the OSMesa backend: an off-screen OpenGL context (Mesa's software renderer, no
// display, no GPU) drawing a PNG raster. Fills use the stencil buffer (even-odd for
// polygons, non-zero for glyphs, union for strokes), anti-aliased with multisampling.
#pragma once

#include "render/canvas.h"
#include "render/font.h"
#include "render/png_writer.h"

#include <cstdint>
#include <memory>
#include <vector>

struct osmesa_context;

namespace surecover::render {

class OsmesaCanvas final : public Canvas {
 public:
  // A width x height pixel raster (each at most 16384), cleared to white, with up to
  // `samples` samples per pixel (the renderer's maximum is 4; 1 turns anti-aliasing off),
  // drawn at `supersample` times the resolution and box-filtered down (0: 2 when that
  // raster has at most 16 million pixels, else 1). Throws std::runtime_error when no OSMesa
  // context can be made or GL calls do not reach it.
  OsmesaCanvas(int width, int height, const Font& font, int samples = 4, int supersample = 0);
  ~OsmesaCanvas() override;
  OsmesaCanvas(const OsmesaCanvas&) = delete;
  OsmesaCanvas& operator=(const OsmesaCanvas&) = delete;

  void fill_polygon(const std::vector<Path>& rings, const Colour& colour) override;
  void stroke_polyline(const Path& points, double width, const Colour& colour, bool closed) override;
  void draw_marker(Point centre, MarkerShape shape, double size, const Colour& fill, const Colour& outline,
                   double outline_width) override;
  void draw_text(Point anchor, std::string_view text, double size, const Colour& colour, TextAlign align,
                 double angle_deg) override;
  // PNG bytes (zlib level png_level()).
  std::string finish() override;

  // Resolves the samples and returns the rows, top first, pointing into this canvas
  // (valid until the next drawing call or its destruction).
  RasterRows pixels();
  int samples() const { return samples_; }
  int supersample() const { return factor_; }

  // zlib level of finish(): 3 packs a 4000 x 4000 heat map to about 1.2 MB in a quarter second.
  static constexpr int png_level() { return 3; }

 private:
  enum class FillRule { kEvenOdd, kNonZero, kUnion };
  // Makes the context current and binds the raster.
  void bind();
  // bind(), and clears the raster to white on first use.
  void make_current();
  // Clears colour (to `colour`) and stencil unless done already.
  void clear_once(const Colour& colour);
  // Current colour, with blending only when it is translucent.
  void set_colour(const Colour& colour);
  // Marks the stencil with `first`/`count` runs of `mode` primitives from vertices_.
  void mark_stencil(FillRule rule, unsigned mode, const std::vector<int>& first, const std::vector<int>& count);
  // Paints `colour` through the runs of vertices_ where the stencil is set, clearing it.
  void paint_marked(unsigned mode, const std::vector<int>& first, const std::vector<int>& count, const Colour& colour);

  int width_;
  int height_;
  const Font& font_;
  int samples_ = 1;
  int factor_ = 1;          // supersampling factor
  int raster_width_ = 0;    // width_ * factor_: the GL raster
  int raster_height_ = 0;
  osmesa_context* context_ = nullptr;
  std::uint8_t context_pixel_[4] = {};          // OSMesa's own (unused) 1 x 1 buffer
  std::unique_ptr<std::uint8_t[]> buffer_;      // raster read back: RGBA, bottom row first (GL's layout)
  std::vector<std::uint8_t> pixels_;            // buffer_ filtered down when supersampled
  unsigned framebuffer_ = 0;                    // the raster drawn into (multisampled if samples_ > 1)
  bool cleared_ = false;                        // the raster has been cleared once
  unsigned colour_buffer_ = 0;
  unsigned stencil_buffer_ = 0;
  std::vector<float> vertices_;       // x, y pairs of the current primitives (reused)
};

}  // namespace surecover::render
