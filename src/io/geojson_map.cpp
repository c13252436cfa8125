// Purpose: the GeoJSON map reader (nlohmann-json).
#include "io/geojson_map.h"

#include "io/input_error.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace surecover::io {
namespace {

using json = nlohmann::json;

[[noreturn]] void fail(const std::string& origin, const std::string& path, const std::string& message) {
  throw InputError(located_message(origin, 0, 0, path, message));
}

// 1-based line and column of byte offset `position` (nlohmann's parse_error::byte counts
// from 1 and points just past the offending character).
std::pair<int, int> line_column(const std::string& text, std::size_t position) {
  const std::size_t end = std::min(position > 0 ? position - 1 : 0, text.size());
  int line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < end; ++i)
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  return {line, static_cast<int>(end - line_start) + 1};
}

Ring read_ring(const std::string& origin, const json& ring, const std::string& path) {
  if (!ring.is_array()) fail(origin, path, "expected a ring: a list of [x, y] positions");
  Ring out;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const json& p = ring[i];
    const std::string at = path + "[" + std::to_string(i) + "]";
    if (!p.is_array() || p.size() < 2 || p.size() > 3 || !std::all_of(p.begin(), p.end(), [](const json& v) { return v.is_number(); }))
      fail(origin, at, "expected a position [x, y] or [x, y, z] of numbers");
    const double x = p[0].get<double>();
    const double y = p[1].get<double>();
    if (!std::isfinite(x) || !std::isfinite(y)) fail(origin, at, "coordinate is not finite");
    out.push_back({x, y});
  }
  if (out.size() > 1 && out.front() == out.back()) out.pop_back();  // GeoJSON rings are closed
  return out;
}

Polygon read_polygon(const std::string& origin, const json& coordinates, const std::string& path) {
  if (!coordinates.is_array() || coordinates.empty())
    fail(origin, path, "expected a list of rings, the outer ring first");
  Polygon polygon;
  polygon.outer = read_ring(origin, coordinates[0], path + "[0]");
  for (std::size_t h = 1; h < coordinates.size(); ++h)
    polygon.holes.push_back(read_ring(origin, coordinates[h], path + "[" + std::to_string(h) + "]"));
  return polygon;
}

std::string type_of(const std::string& origin, const json& object, const std::string& path) {
  if (!object.is_object()) fail(origin, path, "expected a GeoJSON object");
  const auto it = object.find("type");
  if (it == object.end() || !it->is_string()) fail(origin, path.empty() ? "type" : path + ".type", "missing or not a string");
  return it->get<std::string>();
}

Polygon read_geometry(const std::string& origin, const json& geometry, const std::string& path) {
  const std::string type = type_of(origin, geometry, path);
  const std::string coordinates_path = path.empty() ? "coordinates" : path + ".coordinates";
  const auto coordinates = geometry.find("coordinates");
  if (type == "Polygon") {
    if (coordinates == geometry.end()) fail(origin, coordinates_path, "missing");
    return read_polygon(origin, *coordinates, coordinates_path);
  }
  if (type == "MultiPolygon") {
    if (coordinates == geometry.end()) fail(origin, coordinates_path, "missing");
    if (!coordinates->is_array() || coordinates->size() != 1)
      fail(origin, coordinates_path, "a MultiPolygon must hold exactly one polygon here (W is one polygon with holes)");
    return read_polygon(origin, (*coordinates)[0], coordinates_path + "[0]");
  }
  fail(origin, path.empty() ? "type" : path + ".type", "geometry type '" + type + "' is not a map (expected Polygon)");
}

}  // namespace

bool looks_like_json(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  return first != std::string::npos && text[first] == '{';
}

GeoJsonMap parse_geojson_map(const std::string& text, const std::string& origin) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    const auto [line, column] = line_column(text, e.byte);
    std::string what = e.what();  // "[json.exception.parse_error.101] parse error at line L, column C: ..."
    const auto colon = what.find(": ");
    throw InputError(located_message(origin, line, column, "", "malformed JSON: " + (colon == std::string::npos ? what : what.substr(colon + 2))));
  } catch (const json::exception& e) {
    // Not a syntax error but e.g. out_of_range 406 for 1e402 (fuzz_geojson_map found it).
    std::string what = e.what();  // "[json.exception.out_of_range.406] number overflow parsing '1e402'"
    const auto bracket = what.find("] ");
    throw InputError(located_message(origin, 0, 0, "", "malformed JSON: " + (bracket == std::string::npos ? what : what.substr(bracket + 2))));
  }
  GeoJsonMap map;
  const std::string type = type_of(origin, root, "");
  const json* feature = nullptr;
  std::string feature_path;
  if (type == "FeatureCollection") {
    const auto features = root.find("features");
    if (features == root.end() || !features->is_array()) fail(origin, "features", "expected a list of features");
    if (features->size() != 1)
      fail(origin, "features", "expected exactly one feature (one Polygon), found " + std::to_string(features->size()));
    feature = &(*features)[0];
    feature_path = "features[0]";
    if (type_of(origin, *feature, feature_path) != "Feature") fail(origin, feature_path + ".type", "expected 'Feature'");
  } else if (type == "Feature") {
    feature = &root;
  }
  if (feature != nullptr) {
    const std::string geometry_path = feature_path.empty() ? "geometry" : feature_path + ".geometry";
    const auto geometry = feature->find("geometry");
    if (geometry == feature->end() || geometry->is_null()) fail(origin, geometry_path, "missing (expected a Polygon)");
    map.polygon = read_geometry(origin, *geometry, geometry_path);
    const auto properties = feature->find("properties");
    if (properties != feature->end() && properties->is_object()) {
      const auto name = properties->find("name");
      if (name != properties->end() && name->is_string()) map.name = name->get<std::string>();
    }
    return map;
  }
  map.polygon = read_geometry(origin, root, "");
  return map;
}

}  // namespace surecover::io
