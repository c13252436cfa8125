// Purpose: WKT reading with Boost.Geometry's parser and round-trip writing.
#include "io/wkt.h"

#include "io/number_format.h"
#include "planner/geometry/boost_geometry.h"

#include <boost/geometry/io/wkt/read.hpp>

#include <stdexcept>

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

void append_polygon_body(std::string& out, const Polygon& polygon) {
  out += '(';
  append_ring(out, polygon.outer);
  for (const Ring& hole : polygon.holes) {
    out += ", ";
    append_ring(out, hole);
  }
  out += ')';
}

}  // namespace

Polygon polygon_from_wkt(const std::string& text) {
  // Read into an open, unoriented model so that no ring is altered while parsing; the
  // environment normalises orientation and closure itself.
  using OpenPolygon = boost::geometry::model::polygon<bgx::Point, false, false>;
  OpenPolygon parsed;
  const auto first = text.find_first_not_of(" \t\r\n");
  const auto last = text.find_last_not_of(" \t\r\n");
  const std::string trimmed = first == std::string::npos ? "" : text.substr(first, last - first + 1);
  try {
    boost::geometry::read_wkt(trimmed, parsed);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("malformed WKT: ") + e.what());
  }
  Polygon out;
  for (const auto& p : parsed.outer()) out.outer.push_back(bgx::to_vec(p));
  for (const auto& ring : parsed.inners()) {
    Ring hole;
    for (const auto& p : ring) hole.push_back(bgx::to_vec(p));
    out.holes.push_back(std::move(hole));
  }
  return out;
}

std::string to_wkt(const Polygon& polygon) {
  std::string out = "POLYGON";
  append_polygon_body(out, polygon);
  return out;
}

std::string to_wkt(const MultiPolygon& polygons) {
  if (polygons.empty()) return "MULTIPOLYGON EMPTY";
  std::string out = "MULTIPOLYGON(";
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    if (i) out += ", ";
    append_polygon_body(out, polygons[i]);
  }
  out += ')';
  return out;
}

}  // namespace surecover::io
