// Purpose: WKT text of polygons: reading W from POLYGON((...),(...)) and writing regions.
#pragma once

#include "planner/geometry/polygon.h"

#include <stdexcept>
#include <string>

namespace surecover::io {

// Malformed WKT: what() is "malformed WKT: PROBLEM at line L, column C"; problem(), line()
// and column() (1-based) give the parts.
class WktError : public std::runtime_error {
 public:
  WktError(const std::string& problem, int line, int column);
  const std::string& problem() const { return problem_; }
  int line() const { return line_; }
  int column() const { return column_; }

 private:
  std::string problem_;
  int line_;
  int column_;
};

// Parses one POLYGON (outer ring first, then holes) into open rings (a closing point equal
// to the first is dropped), keeping the point order and every coordinate bit for bit.
// Strict: 2D points of exactly two numbers, balanced parentheses, nothing after the
// polygon but whitespace; keywords in any case; "POLYGON EMPTY" gives an empty polygon.
// Throws WktError (a std::runtime_error) on malformed text.
Polygon polygon_from_wkt(const std::string& text);
// Parses one MULTIPOLYGON (e.g. ccr.wkt, envelope.wkt) the same way; "MULTIPOLYGON EMPTY"
// gives no polygon.
MultiPolygon multipolygon_from_wkt(const std::string& text);

// POLYGON((x y, ...), (...)) with closed rings and round-trip coordinates; "POLYGON EMPTY"
// when the outer ring is empty (empty holes are left out).
std::string to_wkt(const Polygon& polygon);
// MULTIPOLYGON(((...)), ...); "MULTIPOLYGON EMPTY" for no polygon (polygons with an empty
// outer ring are left out).
std::string to_wkt(const MultiPolygon& polygons);

}  // namespace surecover::io
