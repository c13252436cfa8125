// Purpose: WKT text of polygons: reading W from POLYGON((...),(...)) and writing regions.
#pragma once

#include "planner/geometry/polygon.h"

#include <string>

namespace surecover::io {

// Parses one POLYGON (outer ring first, then holes). Throws std::runtime_error with the
// parser's message on malformed text.
Polygon polygon_from_wkt(const std::string& text);

// POLYGON((x y, ...), (...)) with closed rings and round-trip coordinates.
std::string to_wkt(const Polygon& polygon);
// MULTIPOLYGON(((...)), ...); "MULTIPOLYGON EMPTY" for no polygon.
std::string to_wkt(const MultiPolygon& polygons);

}  // namespace surecover::io
