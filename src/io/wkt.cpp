// Purpose: strict WKT reading (exact decimal conversion with std::from_chars) and
// round-trip writing. Boost.Geometry's reader is not used: it accepts "0 0 7" as two points
// and "(1)" as the point (1, 0).
#include "io/wkt.h"

#include "io/number_format.h"

#include <cctype>
#include <charconv>
#include <cmath>

namespace surecover::io {
namespace {

void append_ring(std::string& out, const Ring& ring) {
  out += '(';
  for (std::size_t i = 0; i <= ring.size(); ++i) {
    const Vec2& v = ring[i % ring.size()];
    if (i) out += ", ";
    out += format_double(v.x()) + " " + format_double(v.y());
  }
  out += ')';
}

// Requires a non-empty outer ring.
void append_polygon_body(std::string& out, const Polygon& polygon) {
  out += '(';
  append_ring(out, polygon.outer);
  for (const Ring& hole : polygon.holes) {
    if (hole.empty()) continue;
    out += ", ";
    append_ring(out, hole);
  }
  out += ')';
}

class Parser {
 public:
  explicit Parser(const std::string& text) : s_(text) {}

  // KEYWORD [EMPTY | body]; returns false for EMPTY.
  bool keyword(const std::string& expected) {
    skip_space();
    const std::size_t at = i_;
    const std::string w = word();
    if (w != expected) fail(w.empty() ? "expected " + expected : "expected " + expected + ", got '" + w + "'", at);
    skip_space();
    if (i_ < s_.size() && std::isalpha(static_cast<unsigned char>(s_[i_]))) {
      const std::size_t tag_at = i_;
      const std::string tag = word();
      if (tag == "EMPTY") return false;
      if (tag == "Z" || tag == "M" || tag == "ZM") fail("only 2D coordinates (x y) are supported", tag_at);
      fail("unexpected '" + tag + "'", tag_at);
    }
    return true;
  }

  Polygon polygon() {
    Polygon p;
    expect('(', "'(' opening the polygon");
    p.outer = ring();
    while (next_is(',')) {
      ++i_;
      p.holes.push_back(ring());
    }
    expect(')', "',' or ')' after a ring");
    return p;
  }

  MultiPolygon multipolygon() {
    MultiPolygon m;
    expect('(', "'(' opening the multipolygon");
    m.push_back(polygon());
    while (next_is(',')) {
      ++i_;
      m.push_back(polygon());
    }
    expect(')', "',' or ')' after a polygon");
    return m;
  }

  void end() {
    skip_space();
    if (i_ != s_.size()) fail("unexpected text after the geometry", i_);
  }

 private:
  Ring ring() {
    Ring r;
    expect('(', "'(' opening a ring");
    r.push_back(point());
    while (next_is(',')) {
      ++i_;
      r.push_back(point());
    }
    expect(')', "',' or ')' after a point (a point is exactly two numbers)");
    if (r.size() > 1 && r.front() == r.back()) r.pop_back();
    return r;
  }

  Vec2 point() {
    const double x = number();
    const double y = number();
    return {x, y};
  }

  double number() {
    skip_space();
    const std::size_t at = i_;
    while (i_ < s_.size() && (std::isdigit(static_cast<unsigned char>(s_[i_])) || s_[i_] == '.' || s_[i_] == '-' ||
                              s_[i_] == '+' || s_[i_] == 'e' || s_[i_] == 'E'))
      ++i_;
    const std::string token = s_.substr(at, i_ - at);
    if (token.empty()) fail("expected a number", at);
    const char* begin = token.data() + (token[0] == '+' ? 1 : 0);
    const char* end = token.data() + token.size();
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(begin, end, value);
    if (ec == std::errc::result_out_of_range) fail("number '" + token + "' is out of range", at);
    if (ec != std::errc() || ptr != end || !std::isfinite(value)) fail("'" + token + "' is not a number", at);
    return value;
  }

  std::string word() {
    std::string w;
    while (i_ < s_.size() && std::isalpha(static_cast<unsigned char>(s_[i_])))
      w += static_cast<char>(std::toupper(static_cast<unsigned char>(s_[i_++])));
    return w;
  }

  void skip_space() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }

  bool next_is(char c) {
    skip_space();
    return i_ < s_.size() && s_[i_] == c;
  }

  void expect(char c, const std::string& what) {
    if (!next_is(c)) fail("expected " + what, i_);
    ++i_;
  }

  [[noreturn]] void fail(const std::string& problem, std::size_t at) const {
    int line = 1;
    int column = 1;
    for (std::size_t k = 0; k < at && k < s_.size(); ++k) {
      if (s_[k] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    throw WktError(at >= s_.size() ? problem + " (end of text)" : problem, line, column);
  }

  const std::string& s_;
  std::size_t i_ = 0;
};

}  // namespace

WktError::WktError(const std::string& problem, int line, int column)
    : std::runtime_error("malformed WKT: " + problem + " at line " + std::to_string(line) + ", column " +
                         std::to_string(column)),
      problem_(problem),
      line_(line),
      column_(column) {}

Polygon polygon_from_wkt(const std::string& text) {
  Parser parser(text);
  Polygon p;
  if (parser.keyword("POLYGON")) p = parser.polygon();
  parser.end();
  return p;
}

MultiPolygon multipolygon_from_wkt(const std::string& text) {
  Parser parser(text);
  MultiPolygon m;
  if (parser.keyword("MULTIPOLYGON")) m = parser.multipolygon();
  parser.end();
  return m;
}

std::string to_wkt(const Polygon& polygon) {
  if (polygon.outer.empty()) return "POLYGON EMPTY";
  std::string out = "POLYGON";
  append_polygon_body(out, polygon);
  return out;
}

std::string to_wkt(const MultiPolygon& polygons) {
  std::string out = "MULTIPOLYGON(";
  bool any = false;
  for (const Polygon& polygon : polygons) {
    if (polygon.outer.empty()) continue;
    if (any) out += ", ";
    append_polygon_body(out, polygon);
    any = true;
  }
  if (!any) return "MULTIPOLYGON EMPTY";
  out += ')';
  return out;
}

}  // namespace surecover::io
