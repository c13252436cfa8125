// Purpose: OSMesa backend: context set-up, stencil fills, glyph outlines, read-back.
// Link libOSMesa alone (it carries the GL entry points): with libGL first every GL call
// would go to a dispatch table with no context and silently do nothing.
#define GL_GLEXT_PROTOTYPES 1
#include "render/osmesa_canvas.h"

#include "render/cell_fill.h"
#include "render/marker.h"
#include "render/stroke_geometry.h"

#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>

// LeakSanitizer (the asan-ubsan build): Mesa 22 keeps a small record for every buffer ever
// bound with OSMesaMakeCurrent and never frees it; that is Mesa's, not ours. LSan reads
// this hook in every binary that uses this backend.
extern "C" [[gnu::used, gnu::visibility("default")]] const char* __lsan_default_suppressions() {
  return "leak:libOSMesa.so\n";
}

namespace surecover::render {
namespace {

constexpr int kMaxSide = 16384;  // llvmpipe's largest render buffer
// Fills larger than this many units on either side go through the cell grid (cell_fill.h):
// a fan over a whole band-shaped region would rasterise its inside twice.
constexpr double kCell = 64.0;
// Canvases of at most this many raster pixels at twice the resolution are drawn so and
// filtered down: 16 samples per pixel instead of 4, at four times the (small) cost.
constexpr double kSupersampleLimit = 16e6;

void check_gl(const char* what) {
  const GLenum e = glGetError();
  if (e != GL_NO_ERROR)
    throw std::runtime_error(std::string("OSMesa: ") + what + " failed (GL error " + std::to_string(e) + ")");
}

}  // namespace

OsmesaCanvas::OsmesaCanvas(int width, int height, const Font& font, int samples, int supersample)
    : width_(width), height_(height), font_(font) {
  if (width < 1 || height < 1 || width > kMaxSide || height > kMaxSide)
    throw std::runtime_error("OSMesa: raster of " + std::to_string(width) + "x" + std::to_string(height) +
                             " pixels is outside 1.." + std::to_string(kMaxSide));
  if (supersample <= 0)
    supersample = 4.0 * width * height <= kSupersampleLimit && 2 * width <= kMaxSide && 2 * height <= kMaxSide ? 2 : 1;
  factor_ = std::clamp(supersample, 1, kMaxSide / std::max(width, height));
  raster_width_ = width * factor_;
  raster_height_ = height * factor_;
  context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (context_ == nullptr) throw std::runtime_error("OSMesa: cannot create an off-screen context");
  // OSMesa's own buffer is a single pixel: drawing goes to a framebuffer object of ours
  // (multisampled or not), which keeps OSMesa from shadowing a full-size raster.
  if (!OSMesaMakeCurrent(context_, context_pixel_, GL_UNSIGNED_BYTE, 1, 1)) {
    OSMesaDestroyContext(context_);
    throw std::runtime_error("OSMesa: cannot bind the off-screen buffer");
  }
  if (glGetString(GL_VERSION) == nullptr) {
    OSMesaDestroyContext(context_);
    throw std::runtime_error("OSMesa: GL calls do not reach the context (is libGL linked before libOSMesa?)");
  }
  GLint max_samples = 1;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples_ = std::clamp(samples, 1, std::max(1, static_cast<int>(max_samples)));
  // Renderbuffer storage: multisampled when samples_ > 1.
  const auto storage = [&](GLenum format) {
    if (samples_ > 1) glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, format, raster_width_, raster_height_);
    else glRenderbufferStorage(GL_RENDERBUFFER, format, raster_width_, raster_height_);
  };
  glGenFramebuffers(1, &framebuffer_);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glGenRenderbuffers(1, &colour_buffer_);
  glBindRenderbuffer(GL_RENDERBUFFER, colour_buffer_);
  storage(GL_RGBA8);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_buffer_);
  // Stencil only (a quarter of the memory of depth + stencil), if the driver takes it.
  glGenRenderbuffers(1, &stencil_buffer_);
  glBindRenderbuffer(GL_RENDERBUFFER, stencil_buffer_);
  storage(GL_STENCIL_INDEX8);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_RENDERBUFFER, stencil_buffer_);
  if (glGetError() != GL_NO_ERROR || glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_RENDERBUFFER, 0);
    storage(GL_DEPTH24_STENCIL8);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, stencil_buffer_);
  }
  if (glGetError() != GL_NO_ERROR || glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    OSMesaDestroyContext(context_);
    throw std::runtime_error("OSMesa: cannot make a " + std::to_string(raster_width_) + "x" +
                             std::to_string(raster_height_) + " framebuffer");
  }
  // Canvas units in, raster pixels out: the viewport scales by the supersampling factor.
  glViewport(0, 0, raster_width_, raster_height_);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, width, height, 0.0, -1.0, 1.0);  // canvas units, y down
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);  // set_colour() turns it on for translucent colours only
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glClearStencil(0);
  glStencilMask(0xFF);
  glEnableClientState(GL_VERTEX_ARRAY);  // the raster is cleared by the first drawing call
  check_gl("context set-up");
}

OsmesaCanvas::~OsmesaCanvas() {
  if (OSMesaGetCurrentContext() == context_) {
    glDeleteFramebuffers(1, &framebuffer_);
    glDeleteRenderbuffers(1, &colour_buffer_);
    glDeleteRenderbuffers(1, &stencil_buffer_);
  }
  OSMesaDestroyContext(context_);
}

void OsmesaCanvas::bind() {
  if (OSMesaGetCurrentContext() != context_ &&
      !OSMesaMakeCurrent(context_, context_pixel_, GL_UNSIGNED_BYTE, 1, 1))
    throw std::runtime_error("OSMesa: cannot make the context current");
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
}

void OsmesaCanvas::make_current() {
  bind();
  clear_once(Colour::hex(0xFFFFFF));
}

void OsmesaCanvas::clear_once(const Colour& colour) {
  if (cleared_) return;
  // Colour and stencil in one pass: with 4 samples a pass over the raster is not cheap.
  glClearColor(static_cast<float>(colour.r), static_cast<float>(colour.g), static_cast<float>(colour.b), 1.0f);
  glStencilMask(0xFF);
  glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  cleared_ = true;
}

void OsmesaCanvas::set_colour(const Colour& colour) {
  // Opaque paint needs no blending, and skipping it spares reading every sample back.
  if (colour.a < 1.0) glEnable(GL_BLEND);
  else glDisable(GL_BLEND);
  glColor4d(colour.r, colour.g, colour.b, colour.a);
}

void OsmesaCanvas::mark_stencil(FillRule rule, unsigned mode, const std::vector<int>& first,
                                const std::vector<int>& count) {
  glVertexPointer(2, GL_FLOAT, 0, vertices_.data());
  glEnable(GL_STENCIL_TEST);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glStencilMask(0xFF);
  switch (rule) {
    case FillRule::kEvenOdd:  // INVERT flips all bits: odd coverage leaves 0xFF
      glStencilFunc(GL_ALWAYS, 0, 0xFF);
      glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
      break;
    case FillRule::kNonZero:
      glStencilFunc(GL_ALWAYS, 0, 0xFF);
      glStencilOpSeparate(GL_FRONT, GL_KEEP, GL_KEEP, GL_INCR_WRAP);
      glStencilOpSeparate(GL_BACK, GL_KEEP, GL_KEEP, GL_DECR_WRAP);
      break;
    case FillRule::kUnion:
      glStencilFunc(GL_ALWAYS, 1, 0xFF);
      glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
      break;
  }
  glMultiDrawArrays(mode, first.data(), count.data(), static_cast<GLsizei>(first.size()));
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

void OsmesaCanvas::paint_marked(unsigned mode, const std::vector<int>& first, const std::vector<int>& count,
                                const Colour& colour) {
  // Paint where the stencil is set and clear it in the same pass: every sample once.
  glVertexPointer(2, GL_FLOAT, 0, vertices_.data());
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_NOTEQUAL, 0, 0xFF);
  glStencilOp(GL_ZERO, GL_ZERO, GL_ZERO);
  set_colour(colour);
  glMultiDrawArrays(mode, first.data(), count.data(), static_cast<GLsizei>(first.size()));
  glDisable(GL_STENCIL_TEST);
}

namespace {

// Appends points to a float vertex batch and grows its bounds.
struct Batch {
  std::vector<float>& v;
  double min_x = 0, min_y = 0, max_x = 0, max_y = 0;
  void start() {
    v.clear();
    min_x = min_y = std::numeric_limits<double>::infinity();
    max_x = max_y = -std::numeric_limits<double>::infinity();
  }
  void add(double x, double y) {
    v.push_back(static_cast<float>(x));
    v.push_back(static_cast<float>(y));
    min_x = std::min(min_x, x), max_x = std::max(max_x, x);
    min_y = std::min(min_y, y), max_y = std::max(max_y, y);
  }
  int size() const { return static_cast<int>(v.size() / 2); }
  // Appends a rectangle as a four-point fan: its first and count go to the lists.
  void rectangle(const Box& b, std::vector<int>& first, std::vector<int>& count) {
    first.push_back(size());
    add(b.x0, b.y0), add(b.x1, b.y0), add(b.x1, b.y1), add(b.x0, b.y1);
    count.push_back(4);
  }
  Box bounds() const { return {std::floor(min_x) - 1, std::floor(min_y) - 1, std::ceil(max_x) + 1, std::ceil(max_y) + 1}; }
};

// True when `rings` is one axis-aligned rectangle containing the whole width x height canvas.
bool covers_canvas(const std::vector<Path>& rings, int width, int height) {
  if (rings.size() != 1 || rings[0].size() != 4) return false;
  const Path& r = rings[0];
  double x0 = r[0].x, x1 = r[0].x, y0 = r[0].y, y1 = r[0].y;
  for (std::size_t i = 0; i < 4; ++i) {
    const Point a = r[i], b = r[(i + 1) % 4];
    if (a.x != b.x && a.y != b.y) return false;  // not axis-aligned
    x0 = std::min(x0, a.x), x1 = std::max(x1, a.x), y0 = std::min(y0, a.y), y1 = std::max(y1, a.y);
  }
  for (const Point& p : r)
    if ((p.x != x0 && p.x != x1) || (p.y != y0 && p.y != y1)) return false;  // not the corners
  return x0 <= 0.0 && y0 <= 0.0 && x1 >= width && y1 >= height;
}

void add_rings(Batch& batch, const std::vector<Path>& rings, std::vector<int>& first, std::vector<int>& count) {
  for (const Path& ring : rings) {
    if (ring.size() < 3) continue;
    first.push_back(batch.size());
    for (const Point& p : ring) batch.add(p.x, p.y);
    count.push_back(static_cast<int>(ring.size()));
  }
}

}  // namespace

void OsmesaCanvas::fill_polygon(const std::vector<Path>& rings, const Colour& colour) {
  if (colour.a >= 1.0 && covers_canvas(rings, width_, height_)) {  // a background: a clear is far faster
    bind();
    cleared_ = false;  // the background replaces everything: one clear pass to its colour
    clear_once(colour);
    check_gl("clear");
    return;
  }
  make_current();
  if (colour.a <= 0.0) return;
  Batch batch{vertices_};
  batch.start();
  std::vector<int> first, count;
  // Each ring as a fan from its first point: every sample inside the shape is covered an
  // odd number of times, every sample outside an even number.
  add_rings(batch, rings, first, count);
  if (first.empty()) return;
  const Box bounds = batch.bounds();
  if (bounds.width() <= 2 * kCell && bounds.height() <= 2 * kCell) {
    mark_stencil(FillRule::kEvenOdd, GL_TRIANGLE_FAN, first, count);
    std::vector<int> cover_first, cover_count;
    batch.rectangle(bounds, cover_first, cover_count);
    paint_marked(GL_TRIANGLE_FAN, cover_first, cover_count, colour);
    check_gl("fill");
    return;
  }
  // Large shape: paint whole cells directly, run the stencil on the cells its outline crosses.
  const Box canvas{0.0, 0.0, static_cast<double>(width_), static_cast<double>(height_)};
  const CellFill cells = split_into_cells(rings, kCell, canvas);
  batch.start();
  first.clear(), count.clear();
  add_rings(batch, cells.pieces, first, count);
  std::vector<int> crossed_first, crossed_count, inside_first, inside_count;
  for (const Box& b : cells.crossed) batch.rectangle(b, crossed_first, crossed_count);
  for (const Box& b : cells.inside) batch.rectangle(b, inside_first, inside_count);
  if (!first.empty()) {
    mark_stencil(FillRule::kEvenOdd, GL_TRIANGLE_FAN, first, count);
    paint_marked(GL_TRIANGLE_FAN, crossed_first, crossed_count, colour);
  }
  if (!inside_first.empty()) {
    glVertexPointer(2, GL_FLOAT, 0, vertices_.data());
    set_colour(colour);
    glMultiDrawArrays(GL_TRIANGLE_FAN, inside_first.data(), inside_count.data(), static_cast<GLsizei>(inside_first.size()));
  }
  check_gl("fill");
}

void OsmesaCanvas::stroke_polyline(const Path& points, double width, const Colour& colour, bool closed) {
  make_current();
  const std::vector<Point> triangles = stroke_triangles(points, width, closed);
  if (triangles.empty() || colour.a <= 0.0) return;
  Batch batch{vertices_};
  batch.start();
  for (const Point& p : triangles) batch.add(p.x, p.y);
  // Mark the union, then paint through the same triangles (not a bounding box: a long wall
  // outline is thin but spans the map): overlaps are painted once.
  mark_stencil(FillRule::kUnion, GL_TRIANGLES, {0}, {batch.size()});
  paint_marked(GL_TRIANGLES, {0}, {batch.size()}, colour);
  check_gl("stroke");
}

void OsmesaCanvas::draw_marker(Point centre, MarkerShape shape, double size, const Colour& fill,
                               const Colour& outline, double outline_width) {
  const Path ring = marker_outline(centre, shape, size);
  fill_polygon({ring}, fill);
  if (outline_width > 0.0) stroke_polyline(ring, outline_width, outline, true);
}

void OsmesaCanvas::draw_text(Point anchor, std::string_view text, double size, const Colour& colour,
                             TextAlign align, double angle_deg) {
  make_current();
  const std::vector<Path> contours = font_.outline(text, size, 0.05);
  if (contours.empty()) return;
  const double width = font_.text_width(text, size);
  const double shift = align == TextAlign::kLeft ? 0.0 : (align == TextAlign::kCentre ? -width / 2 : -width);
  const double a = angle_deg * std::numbers::pi / 180.0;
  const double c = std::cos(a), s = std::sin(a);
  Batch batch{vertices_};
  batch.start();
  std::vector<int> first, count;
  for (const Path& contour : contours) {
    first.push_back(batch.size());
    // Visual counter-clockwise rotation in y-down coordinates.
    for (const Point& p : contour) {
      const double x = p.x + shift;
      batch.add(anchor.x + x * c + p.y * s, anchor.y - x * s + p.y * c);
    }
    count.push_back(static_cast<int>(contour.size()));
  }
  mark_stencil(FillRule::kNonZero, GL_TRIANGLE_FAN, first, count);
  std::vector<int> cover_first, cover_count;
  batch.rectangle(batch.bounds(), cover_first, cover_count);
  paint_marked(GL_TRIANGLE_FAN, cover_first, cover_count, colour);
  check_gl("text");
}

RasterRows OsmesaCanvas::pixels() {
  make_current();
  const GLsizei w = raster_width_, h = raster_height_;
  GLuint resolve = 0, colour = 0;
  if (samples_ > 1) {  // resolve the samples into a single-sampled buffer to read
    glGenFramebuffers(1, &resolve);
    glBindFramebuffer(GL_FRAMEBUFFER, resolve);
    glGenRenderbuffers(1, &colour);
    glBindRenderbuffer(GL_RENDERBUFFER, colour);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve);
    glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve);
  }
  if (buffer_ == nullptr) buffer_ = std::make_unique_for_overwrite<std::uint8_t[]>(static_cast<std::size_t>(w) * h * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, buffer_.get());
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  if (resolve != 0) {
    glDeleteRenderbuffers(1, &colour);
    glDeleteFramebuffers(1, &resolve);
  }
  check_gl("read-back");
  const std::uint8_t* image = buffer_.get();
  if (factor_ > 1) {
    // Box filter over factor x factor raster pixels (rows stay bottom-up).
    const int f = factor_;
    pixels_.resize(static_cast<std::size_t>(width_) * height_ * 4);
    for (int y = 0; y < height_; ++y)
      for (int x = 0; x < width_; ++x)
        for (int k = 0; k < 4; ++k) {
          int sum = 0;
          for (int dy = 0; dy < f; ++dy)
            for (int dx = 0; dx < f; ++dx)
              sum += buffer_[((static_cast<std::size_t>(y) * f + dy) * w + static_cast<std::size_t>(x) * f + dx) * 4 + k];
          pixels_[(static_cast<std::size_t>(y) * width_ + x) * 4 + k] =
              static_cast<std::uint8_t>((sum + f * f / 2) / (f * f));
        }
    image = pixels_.data();
  }
  RasterRows rows;
  rows.width = width_;
  rows.bytes_per_pixel = 4;
  rows.rows.reserve(height_);
  const std::size_t stride = static_cast<std::size_t>(width_) * 4;
  for (int j = 0; j < height_; ++j) rows.rows.push_back(image + (height_ - 1 - j) * stride);
  return rows;
}

std::string OsmesaCanvas::finish() { return encode_png(pixels(), png_level()); }

}  // namespace surecover::render
