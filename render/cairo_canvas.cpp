// Purpose: Cairo backend: surfaces per target, even-odd fills, round strokes, FreeType text.
#include "render/cairo_canvas.h"

#include "render/marker.h"

#include "io/input_error.h"

#include <cairo-ft.h>
#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <ctime>
#include <numbers>
#include <optional>
#include <stdexcept>

namespace surecover::render {
namespace {

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void set_colour(cairo_t* cr, const Colour& c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

void add_path(cairo_t* cr, const Path& points, bool closed) {
  if (points.empty()) return;
  cairo_move_to(cr, points.front().x, points.front().y);
  for (std::size_t i = 1; i < points.size(); ++i) cairo_line_to(cr, points[i].x, points[i].y);
  if (closed) cairo_close_path(cr);
}

// The creation date a PDF records: SOURCE_DATE_EPOCH (reproducible-builds.org: whole seconds
// since 1970-01-01 UTC) when it is set, so that the same figure gives the same bytes; else
// none here, and Cairo takes the clock's. Throws io::InputError for a value that is no such
// number.
std::optional<std::string> source_date() {
  const char* value = std::getenv("SOURCE_DATE_EPOCH");
  if (value == nullptr || *value == '\0') return std::nullopt;
  const std::string text(value);
  char* end = nullptr;
  errno = 0;
  const long long seconds = std::strtoll(value, &end, 10);
  std::tm utc{};
  const auto t = static_cast<std::time_t>(seconds);
  if (errno != 0 || *end != '\0' || !std::isdigit(static_cast<unsigned char>(text.front())) ||
      gmtime_r(&t, &utc) == nullptr)
    throw io::InputError("SOURCE_DATE_EPOCH: expected whole seconds since 1970-01-01 UTC, got '" + text + "'");
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return std::string(date);
}

}  // namespace

CairoCanvas::CairoCanvas(CairoTarget target, int width, int height, const Font& font, double points_per_unit)
    : target_(target), font_(font) {
  if (width < 1 || height < 1) throw std::runtime_error("Cairo: empty canvas");
  const std::optional<std::string> date = target == CairoTarget::kPdf ? source_date() : std::nullopt;
  switch (target) {
    case CairoTarget::kPng:
      surface_ = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
      break;
    case CairoTarget::kSvg:
      surface_ = cairo_svg_surface_create_for_stream(&append, &bytes_, width * points_per_unit, height * points_per_unit);
      break;
    case CairoTarget::kPdf:
      surface_ = cairo_pdf_surface_create_for_stream(&append, &bytes_, width * points_per_unit, height * points_per_unit);
      break;
  }
  if (cairo_surface_status(surface_) != CAIRO_STATUS_SUCCESS) {
    const std::string why = cairo_status_to_string(cairo_surface_status(surface_));
    cairo_surface_destroy(surface_);
    throw std::runtime_error("Cairo: cannot create a " + std::to_string(width) + "x" + std::to_string(height) +
                             " surface: " + why);
  }
  if (target == CairoTarget::kPdf) {
    cairo_pdf_surface_set_metadata(surface_, CAIRO_PDF_METADATA_CREATOR, "surecover render");
    if (date) cairo_pdf_surface_set_metadata(surface_, CAIRO_PDF_METADATA_CREATE_DATE, date->c_str());
  }
  cr_ = cairo_create(surface_);
  if (target != CairoTarget::kPng) cairo_scale(cr_, points_per_unit, points_per_unit);
  // Unhinted outlines and metrics: text advances equal Font::text_width() at any size.
  face_ = cairo_ft_font_face_create_for_ft_face(font.renderer_face(), 0);
  cairo_set_font_face(cr_, face_);
  cairo_font_options_t* options = cairo_font_options_create();
  cairo_font_options_set_hint_style(options, CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_antialias(options, CAIRO_ANTIALIAS_GRAY);
  cairo_set_font_options(cr_, options);
  cairo_font_options_destroy(options);
  cairo_set_line_join(cr_, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr_, CAIRO_LINE_CAP_ROUND);
  if (target == CairoTarget::kPng) {
    cairo_set_source_rgb(cr_, 1.0, 1.0, 1.0);
    cairo_paint(cr_);
  }
  check("set-up");
}

CairoCanvas::~CairoCanvas() {
  cairo_destroy(cr_);
  cairo_surface_destroy(surface_);
  cairo_font_face_destroy(face_);
}

void CairoCanvas::check(const char* what) const {
  if (cairo_status(cr_) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("Cairo: ") + what + ": " + cairo_status_to_string(cairo_status(cr_)));
}

void CairoCanvas::fill_polygon(const std::vector<Path>& rings, const Colour& colour) {
  cairo_new_path(cr_);
  for (const Path& ring : rings)
    if (ring.size() >= 3) add_path(cr_, ring, true);
  cairo_set_fill_rule(cr_, CAIRO_FILL_RULE_EVEN_ODD);
  set_colour(cr_, colour);
  cairo_fill(cr_);
  check("fill");
}

void CairoCanvas::stroke_polyline(const Path& points, double width, const Colour& colour, bool closed) {
  if (points.size() < 2 || !(width > 0.0)) return;
  cairo_new_path(cr_);
  add_path(cr_, points, closed);
  cairo_set_line_width(cr_, width);
  set_colour(cr_, colour);
  cairo_stroke(cr_);
  check("stroke");
}

void CairoCanvas::draw_marker(Point centre, MarkerShape shape, double size, const Colour& fill,
                              const Colour& outline, double outline_width) {
  const Path ring = marker_outline(centre, shape, size);
  fill_polygon({ring}, fill);
  if (outline_width > 0.0) stroke_polyline(ring, outline_width, outline, true);
}

void CairoCanvas::draw_text(Point anchor, std::string_view text, double size, const Colour& colour,
                            TextAlign align, double angle_deg) {
  if (text.empty()) return;
  const std::string utf8(text);
  const double width = font_.text_width(utf8, size);
  const double shift = align == TextAlign::kLeft ? 0.0 : (align == TextAlign::kCentre ? -width / 2 : -width);
  cairo_save(cr_);
  cairo_new_path(cr_);
  cairo_translate(cr_, anchor.x, anchor.y);
  cairo_rotate(cr_, -angle_deg * std::numbers::pi / 180.0);  // Cairo turns +x towards +y (down)
  cairo_set_font_size(cr_, size);
  cairo_move_to(cr_, shift, 0.0);
  set_colour(cr_, colour);
  if (target_ == CairoTarget::kPng) {
    // Raster: fill the glyph outlines at their exact positions (Cairo 1.16 would round each
    // glyph to a whole pixel), as the OSMesa backend does.
    cairo_text_path(cr_, utf8.c_str());
    cairo_set_fill_rule(cr_, CAIRO_FILL_RULE_WINDING);
    cairo_fill(cr_);
  } else {
    cairo_show_text(cr_, utf8.c_str());  // vector: text stays text (selectable in PDF)
  }
  cairo_restore(cr_);
  check("text");
}

void CairoCanvas::flush() { cairo_surface_flush(surface_); }

RgbImage CairoCanvas::rgb_image() {
  if (target_ != CairoTarget::kPng) throw std::logic_error("CairoCanvas::rgb_image: not a raster canvas");
  check("drawing");
  cairo_surface_flush(surface_);
  RgbImage image;
  image.width = cairo_image_surface_get_width(surface_);
  image.height = cairo_image_surface_get_height(surface_);
  image.rgb.resize(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 3);
  const unsigned char* data = cairo_image_surface_get_data(surface_);
  const int stride = cairo_image_surface_get_stride(surface_);
  std::uint8_t* out = image.rgb.data();
  for (int y = 0; y < image.height; ++y) {
    // CAIRO_FORMAT_RGB24: one native-endian 32-bit word per pixel, 0x00RRGGBB.
    const auto* row = reinterpret_cast<const std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < image.width; ++x) {
      const std::uint32_t px = row[x];
      *out++ = static_cast<std::uint8_t>(px >> 16);
      *out++ = static_cast<std::uint8_t>(px >> 8);
      *out++ = static_cast<std::uint8_t>(px);
    }
  }
  return image;
}

std::string CairoCanvas::finish() {
  check("drawing");
  if (target_ == CairoTarget::kPng) {
    std::string png;
    cairo_surface_flush(surface_);
    const cairo_status_t status = cairo_surface_write_to_png_stream(surface_, &append, &png);
    if (status != CAIRO_STATUS_SUCCESS)
      throw std::runtime_error(std::string("Cairo: cannot write PNG: ") + cairo_status_to_string(status));
    return png;
  }
  cairo_surface_finish(surface_);
  if (cairo_surface_status(surface_) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("Cairo: cannot finish the document: ") +
                             cairo_status_to_string(cairo_surface_status(surface_)));
  return std::move(bytes_);
}

}  // namespace surecover::render
