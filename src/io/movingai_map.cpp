// Purpose: the Moving AI grid map parser.
#include "io/movingai_map.h"

#include "io/input_error.h"

#include <charconv>
#include <cmath>
#include <string_view>
#include <vector>

namespace surecover::io {
namespace {

constexpr int kMaxSide = 30000;  // cells

struct Line {
  std::string_view text;  // without the line end
  int number = 0;         // 1-based
};

std::vector<Line> split_lines(const std::string& text) {
  std::vector<Line> lines;
  std::size_t begin = 0;
  int number = 1;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + begin, end - begin);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back({line, number++});
    begin = end + 1;
  }
  return lines;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

[[noreturn]] void fail(const std::string& origin, int line, int column, const std::string& message) {
  throw InputError(located_message(origin, line, column, "", message));
}

// True when the trimmed line `t` is "KEY VALUE" (KEY, then a space or tab).
bool has_key(std::string_view t, std::string_view key) {
  return t.substr(0, key.size()) == key && t.size() > key.size() && (t[key.size()] == ' ' || t[key.size()] == '\t');
}

// "KEY VALUE" -> VALUE; throws naming what was expected.
std::string_view value_of(const std::string& origin, const Line& line, std::string_view key) {
  const std::string_view t = trim(line.text);
  if (!has_key(t, key))
    fail(origin, line.number, 0, "bad Moving AI header: expected '" + std::string(key) + " ...', got '" + std::string(t) + "'");
  return trim(t.substr(key.size()));
}

int side_of(const std::string& origin, const Line& line, std::string_view key) {
  const std::string_view v = value_of(origin, line, key);
  int n = 0;
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), n);
  if (ec != std::errc() || end != v.data() + v.size() || n <= 0 || n > kMaxSide)
    fail(origin, line.number, 0, "bad Moving AI header: " + std::string(key) + " must be a whole number from 1 to " +
                                     std::to_string(kMaxSide) + ", got '" + std::string(v) + "'");
  return n;
}

}  // namespace

bool looks_like_movingai_map(const std::string& text) {
  for (const Line& line : split_lines(text)) {
    const std::string_view t = trim(line.text);
    if (t.empty()) continue;
    return has_key(t, "type");
  }
  return false;
}

OccupancyGrid parse_movingai_map(const std::string& text, const std::string& origin, double cell_size) {
  if (!(cell_size > 0.0) || !std::isfinite(cell_size))
    fail(origin, 0, 0, "the cell size of a Moving AI map must be a positive number of metres");
  const std::vector<Line> lines = split_lines(text);
  // The "type" line may be missing (maps written by hand for MAPF solvers omit it): the
  // header is then "height", "width", "map".
  const std::string_view first = lines.empty() ? std::string_view{} : trim(lines[0].text);
  const std::size_t sizes = has_key(first, "height") || has_key(first, "width") ? 0 : 1;  // index of the first size line
  const std::size_t header = sizes + 3;                                                  // lines before the rows
  if (lines.size() < header) {
    fail(origin, static_cast<int>(lines.size()) + (lines.empty() ? 1 : 0), 0,
         "bad Moving AI header: expected the lines 'type', 'height', 'width' and 'map', the file ends first");
  }
  if (sizes == 1) value_of(origin, lines[0], "type");
  int height = 0, width = 0;
  if (has_key(trim(lines[sizes].text), "width")) {
    width = side_of(origin, lines[sizes], "width");
    height = side_of(origin, lines[sizes + 1], "height");
  } else {
    height = side_of(origin, lines[sizes], "height");
    width = side_of(origin, lines[sizes + 1], "width");
  }
  const Line& map_line = lines[sizes + 2];
  if (trim(map_line.text) != "map")
    fail(origin, map_line.number, 0, "bad Moving AI header: expected 'map', got '" + std::string(trim(map_line.text)) + "'");
  std::size_t last = lines.size();  // drop trailing blank lines
  while (last > header && trim(lines[last - 1].text).empty()) --last;
  const std::size_t rows = last - header;
  if (rows != static_cast<std::size_t>(height)) {
    const int where = rows < static_cast<std::size_t>(height) ? (last > header ? lines[last - 1].number : map_line.number)
                                                             : lines[header + height].number;
    fail(origin, where, 0, "wrong dimensions: the header says height " + std::to_string(height) + ", the file has " +
                               std::to_string(rows) + " rows");
  }
  OccupancyGrid grid;
  grid.width = width;
  grid.height = height;
  grid.cell_size = cell_size;
  grid.free.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
  for (int r = 0; r < height; ++r) {
    const Line& line = lines[header + static_cast<std::size_t>(r)];
    if (line.text.size() != static_cast<std::size_t>(width))
      fail(origin, line.number, 0, "wrong dimensions: row " + std::to_string(r + 1) + " has " +
                                       std::to_string(line.text.size()) + " characters, the header says width " +
                                       std::to_string(width));
    const std::size_t base = static_cast<std::size_t>(height - 1 - r) * width;  // first row is the top
    for (int c = 0; c < width; ++c) {
      const char ch = line.text[static_cast<std::size_t>(c)];
      switch (ch) {
        case '.': case 'G': grid.free[base + c] = 1; break;
        case '@': case 'O': case 'T': case 'S': case 'W': break;
        default: {
          const auto u = static_cast<unsigned char>(ch);
          const std::string shown = u >= 0x20 && u < 0x7f ? std::string("'") + ch + "'" : "byte " + std::to_string(u);
          fail(origin, line.number, c + 1, "unexpected character " + shown + " (free: . G; obstacles: @ O T S W)");
        }
      }
    }
  }
  return grid;
}

}  // namespace surecover::io
