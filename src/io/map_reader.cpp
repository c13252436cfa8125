// Purpose: map format dispatch and the YAML map reader (yaml-cpp).
#include "io/map_reader.h"

#include "io/atomic_file.h"
#include "io/input_error.h"
#include "io/wkt.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace surecover::io {
namespace {

// yaml-cpp marks are 0-based; messages are 1-based.
[[noreturn]] void fail_at(const std::string& origin, const YAML::Node& node, const std::string& field,
                          const std::string& message) {
  const YAML::Mark mark = node.Mark();
  throw InputError(located_message(origin, mark.line >= 0 ? mark.line + 1 : 0,
                                   mark.column >= 0 ? mark.column + 1 : 0, field, message));
}

double read_number(const std::string& origin, const YAML::Node& node, const std::string& field) {
  if (!node.IsScalar()) fail_at(origin, node, field, "expected a number");
  double value = 0.0;
  if (!YAML::convert<double>::decode(node, value)) fail_at(origin, node, field, "expected a number, got '" + node.Scalar() + "'");
  if (!std::isfinite(value)) fail_at(origin, node, field, "coordinate is not finite");
  return value;
}

Vec2 read_point(const std::string& origin, const YAML::Node& node, const std::string& field,
                double scale) {
  if (!node.IsSequence() || node.size() != 2) fail_at(origin, node, field, "expected a point [x, y]");
  const double x = read_number(origin, node[0], field);
  const double y = read_number(origin, node[1], field);
  if (!std::isfinite(x * scale) || !std::isfinite(y * scale))
    fail_at(origin, node, field, "coordinate is out of range");
  return {x * scale, y * scale};
}

Ring read_ring(const std::string& origin, const YAML::Node& node, const std::string& field,
               double scale) {
  if (!node.IsSequence()) fail_at(origin, node, field, "expected a list of [x, y] points");
  Ring ring;
  for (std::size_t i = 0; i < node.size(); ++i)
    ring.push_back(read_point(origin, node[i], field + "[" + std::to_string(i) + "]", scale));
  return ring;
}

}  // namespace

MapFile parse_yaml_map(const std::string& text, const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(located_message(origin, e.mark.line + 1, e.mark.column + 1, "", e.msg));
  }
  if (!root.IsMap()) throw InputError(located_message(origin, 0, 0, "", "expected a YAML mapping with keys name, outer, holes, start"));
  static const std::set<std::string> known = {"name", "units", "outer", "holes", "start"};
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (!known.count(key)) fail_at(origin, kv.first, key, "unknown key (expected name, units, outer, holes, start)");
  }
  if (root["image"]) fail_at(origin, root["image"], "image", "ROS map_server files are not supported yet");
  MapFile map{"", Environment{}, std::nullopt};
  if (!root["name"]) throw InputError(located_message(origin, 0, 0, "name", "required key is missing"));
  if (!root["name"].IsScalar()) fail_at(origin, root["name"], "name", "expected a string");
  map.name = root["name"].Scalar();
  double scale = 1.0;
  if (const YAML::Node units = root["units"]) {
    const std::string u = units.IsScalar() ? units.Scalar() : "";
    if (u == "m") scale = 1.0;
    else if (u == "cm") scale = 0.01;
    else if (u == "mm") scale = 0.001;
    else fail_at(origin, units, "units", "expected m, cm or mm");
  }
  if (!root["outer"]) throw InputError(located_message(origin, 0, 0, "outer", "required key is missing"));
  Polygon raw;
  raw.outer = read_ring(origin, root["outer"], "outer", scale);
  if (const YAML::Node holes = root["holes"]) {
    if (!holes.IsSequence()) fail_at(origin, holes, "holes", "expected a list of rings");
    for (std::size_t h = 0; h < holes.size(); ++h)
      raw.holes.push_back(read_ring(origin, holes[h], "holes[" + std::to_string(h) + "]", scale));
  }
  if (const YAML::Node start = root["start"]) map.start = read_point(origin, start, "start", scale);
  try {
    map.environment = Environment::from_polygon(raw);
  } catch (const GeometryError& e) {
    fail_at(origin, root["outer"], "outer", e.what());
  }
  return map;
}

MapFile read_map(const std::filesystem::path& path) {
  const std::string origin = path.string();
  const std::string text = read_file(path);
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  const auto first = text.find_first_not_of(" \t\r\n");
  const bool looks_wkt = first != std::string::npos &&
                         (text.compare(first, 7, "POLYGON") == 0 || text.compare(first, 7, "polygon") == 0);
  if (ext == ".wkt" || (ext != ".yaml" && ext != ".yml" && looks_wkt)) {
    MapFile map{path.stem().string(), Environment{}, std::nullopt};
    try {
      map.environment = Environment::from_polygon(polygon_from_wkt(text));
    } catch (const std::exception& e) {
      throw InputError(located_message(origin, 0, 0, "", e.what()));
    }
    return map;
  }
  if (ext == ".yaml" || ext == ".yml") return parse_yaml_map(text, origin);
  if (text.empty()) throw InputError(located_message(origin, 0, 0, "", "file is empty"));
  throw InputError(located_message(origin, 0, 0, "", "unknown map format (expected .yaml or .wkt)"));
}

}  // namespace surecover::io
