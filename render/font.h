// Purpose: the figure font: one TrueType file (DejaVu Sans from the Debian package
// fonts-dejavu-core) loaded with FreeType, so text measures and looks the same on every
// machine and every backend. Gives metrics for layout and glyph outlines for backends
// that have no text engine of their own (OSMesa).
#pragma once

#include "render/canvas.h"

#include <filesystem>
#include <mutex>
#include <string_view>
#include <vector>

struct FT_LibraryRec_;
struct FT_FaceRec_;

namespace surecover::render {

class Font {
 public:
  // Loads the font file; throws std::runtime_error naming it when it cannot be read.
  explicit Font(const std::filesystem::path& file);
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  // The font every figure uses: the file chosen at configure time (SURECOVER_FONT_FILE,
  // DejaVuSans.ttf), loaded on first use and kept for the life of the process. Safe to use
  // from several threads: the calls that load glyphs take turns on the metrics face (a
  // FreeType face is not thread-safe), and Cairo locks the renderer face itself.
  static const Font& standard();

  const std::filesystem::path& file() const { return file_; }

  // Advance width of one line of UTF-8 text at em size `size` (units), unhinted, no kerning.
  double text_width(std::string_view utf8, double size) const;
  // Distance from the baseline up to the top of the tallest glyphs, and down to the bottom
  // of the lowest (positive), at em size `size`.
  double ascent(double size) const;
  double descent(double size) const;

  // Contours of the text's glyphs at em size `size`, flattened to within `tolerance` units:
  // origin at the start of the baseline, x along the text, y down (canvas convention). Fill
  // them with the non-zero rule.
  std::vector<Path> outline(std::string_view utf8, double size, double tolerance) const;

  // A second FreeType face of the same file for a backend that renders text itself
  // (Cairo). Only that backend may use it: Cairo sets sizes and transforms on the face it is
  // given, which would disturb the metrics above if they shared one.
  FT_FaceRec_* renderer_face() const { return renderer_face_; }

 private:
  std::filesystem::path file_;
  FT_LibraryRec_* library_ = nullptr;
  FT_FaceRec_* face_ = nullptr;           // metrics and outlines
  FT_FaceRec_* renderer_face_ = nullptr;  // given to Cairo
  mutable std::mutex glyphs_;              // held while face_ loads a glyph
};

// Code points of UTF-8 text; malformed sequences become U+FFFD.
std::vector<char32_t> decode_utf8(std::string_view text);

}  // namespace surecover::render
