// Purpose: FreeType loading, unhinted metrics and flattened glyph outlines.
#include "render/font.h"

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#ifndef SURECOVER_FONT_FILE
#error "SURECOVER_FONT_FILE must name the figure font (render/CMakeLists.txt sets it)"
#endif

namespace surecover::render {
namespace {

// Loads glyph `index` in font units, unhinted; false if the font has no such glyph.
bool load_unscaled(FT_Face face, FT_UInt index) {
  return FT_Load_Glyph(face, index, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP) == 0;
}

// Collects flattened contours of one glyph: font units -> canvas units at (pen_x, 0), y down.
struct OutlineSink {
  double scale = 1.0;      // units per font unit
  double pen_x = 0.0;      // units
  double tolerance = 0.1;  // units
  std::vector<Path>* contours = nullptr;
  Point last;

  Point map(const FT_Vector* v) const { return {pen_x + v->x * scale, -v->y * scale}; }

  // Segments for a Bezier curve whose second differences are at most `d` units long: the
  // chord error of n uniform pieces is about d / (8 n^2).
  int pieces(double d) const {
    return std::clamp(static_cast<int>(std::ceil(std::sqrt(d / (8.0 * tolerance)))), 1, 64);
  }

  static int move_to(const FT_Vector* to, void* user) {
    auto* s = static_cast<OutlineSink*>(user);
    s->contours->emplace_back();
    s->last = s->map(to);
    s->contours->back().push_back(s->last);
    return 0;
  }
  static int line_to(const FT_Vector* to, void* user) {
    auto* s = static_cast<OutlineSink*>(user);
    s->last = s->map(to);
    s->contours->back().push_back(s->last);
    return 0;
  }
  static int conic_to(const FT_Vector* control, const FT_Vector* to, void* user) {
    auto* s = static_cast<OutlineSink*>(user);
    const Point p0 = s->last, p1 = s->map(control), p2 = s->map(to);
    const int n = s->pieces(std::hypot(p0.x - 2 * p1.x + p2.x, p0.y - 2 * p1.y + p2.y));
    for (int i = 1; i <= n; ++i) {
      const double t = static_cast<double>(i) / n, u = 1.0 - t;
      s->contours->back().push_back({u * u * p0.x + 2 * u * t * p1.x + t * t * p2.x,
                                     u * u * p0.y + 2 * u * t * p1.y + t * t * p2.y});
    }
    s->last = p2;
    return 0;
  }
  static int cubic_to(const FT_Vector* c1, const FT_Vector* c2, const FT_Vector* to, void* user) {
    auto* s = static_cast<OutlineSink*>(user);
    const Point p0 = s->last, p1 = s->map(c1), p2 = s->map(c2), p3 = s->map(to);
    const double d = std::max(std::hypot(p0.x - 2 * p1.x + p2.x, p0.y - 2 * p1.y + p2.y),
                              std::hypot(p1.x - 2 * p2.x + p3.x, p1.y - 2 * p2.y + p3.y));
    const int n = s->pieces(6.0 * d);
    for (int i = 1; i <= n; ++i) {
      const double t = static_cast<double>(i) / n, u = 1.0 - t;
      const double a = u * u * u, b = 3 * u * u * t, c = 3 * u * t * t, e = t * t * t;
      s->contours->back().push_back({a * p0.x + b * p1.x + c * p2.x + e * p3.x,
                                     a * p0.y + b * p1.y + c * p2.y + e * p3.y});
    }
    s->last = p3;
    return 0;
  }
};

}  // namespace

Font::Font(const std::filesystem::path& file) : file_(file) {
  if (FT_Init_FreeType(&library_) != 0) throw std::runtime_error("cannot initialise FreeType");
  if (FT_New_Face(library_, file.c_str(), 0, &face_) != 0 || !FT_IS_SCALABLE(face_) ||
      FT_New_Face(library_, file.c_str(), 0, &renderer_face_) != 0) {
    FT_Done_FreeType(library_);  // also frees the faces
    throw std::runtime_error(file.string() + ": cannot load the figure font (install fonts-dejavu-core: ci/setup)");
  }
}

Font::~Font() { FT_Done_FreeType(library_); }

const Font& Font::standard() {
  // Never destroyed: Cairo's font caches may hold the face until the process exits.
  static const Font* const font = new Font(SURECOVER_FONT_FILE);
  return *font;
}

double Font::text_width(std::string_view utf8, double size) const {
  const double scale = size / face_->units_per_EM;
  double width = 0.0;
  const std::lock_guard<std::mutex> lock(glyphs_);
  for (const char32_t c : decode_utf8(utf8))
    if (load_unscaled(face_, FT_Get_Char_Index(face_, c))) width += face_->glyph->metrics.horiAdvance * scale;
  return width;
}

double Font::ascent(double size) const { return face_->ascender * size / face_->units_per_EM; }

double Font::descent(double size) const { return -face_->descender * size / face_->units_per_EM; }

std::vector<Path> Font::outline(std::string_view utf8, double size, double tolerance) const {
  std::vector<Path> contours;
  OutlineSink sink;
  sink.scale = size / face_->units_per_EM;
  sink.tolerance = tolerance;
  sink.contours = &contours;
  FT_Outline_Funcs funcs{};
  funcs.move_to = &OutlineSink::move_to;
  funcs.line_to = &OutlineSink::line_to;
  funcs.conic_to = &OutlineSink::conic_to;
  funcs.cubic_to = &OutlineSink::cubic_to;
  const std::lock_guard<std::mutex> lock(glyphs_);
  for (const char32_t c : decode_utf8(utf8)) {
    if (!load_unscaled(face_, FT_Get_Char_Index(face_, c))) continue;
    if (face_->glyph->format == FT_GLYPH_FORMAT_OUTLINE)
      FT_Outline_Decompose(&face_->glyph->outline, &funcs, &sink);
    sink.pen_x += face_->glyph->metrics.horiAdvance * sink.scale;
  }
  std::erase_if(contours, [](const Path& p) { return p.size() < 3; });
  return contours;
}

std::vector<char32_t> decode_utf8(std::string_view text) {
  std::vector<char32_t> out;
  std::size_t i = 0;
  while (i < text.size()) {
    const auto byte = static_cast<unsigned char>(text[i]);
    int extra = 0;
    char32_t c = 0;
    if (byte < 0x80) {
      c = byte;
    } else if ((byte & 0xE0) == 0xC0) {
      extra = 1, c = byte & 0x1F;
    } else if ((byte & 0xF0) == 0xE0) {
      extra = 2, c = byte & 0x0F;
    } else if ((byte & 0xF8) == 0xF0) {
      extra = 3, c = byte & 0x07;
    } else {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    bool ok = i + extra < text.size();
    for (int k = 1; ok && k <= extra; ++k) {
      const auto next = static_cast<unsigned char>(text[i + k]);
      ok = (next & 0xC0) == 0x80;
      c = (c << 6) | (next & 0x3F);
    }
    if (!ok) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    out.push_back(c);
    i += extra + 1;
  }
  return out;
}

}  // namespace surecover::render
