// Purpose: GeoJSON maps: one Polygon (bare, in a Feature, or in a FeatureCollection) read as
// W, coordinates taken as metres in a local frame.
#pragma once

#include "planner/geometry/polygon.h"

#include <string>

namespace surecover::io {

struct GeoJsonMap {
  std::string name;  // the feature's properties.name when it is a string, else empty
  Polygon polygon;   // raw rings as written (the closing point dropped), not yet validated
};

// Accepts a Polygon, a MultiPolygon of one polygon, a Feature with such a geometry, or a
// FeatureCollection with exactly one feature. Positions are [x, y] or [x, y, z] (z is
// ignored); no reprojection is done (RFC 7946 longitude/latitude is not what a robot map
// holds). Throws InputError "FILE[:LINE:COL]: PATH: problem" (JSON syntax errors carry the
// line and column, structural ones the JSON path such as features[0].geometry).
GeoJsonMap parse_geojson_map(const std::string& text, const std::string& origin);

// True when the first non-blank character is '{' (how a GeoJSON file is recognised).
bool looks_like_json(const std::string& text);

}  // namespace surecover::io
