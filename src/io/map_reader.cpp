// Purpose: map format dispatch and the YAML map reader (yaml-cpp).
#include "io/map_reader.h"

#include "io/atomic_file.h"
#include "io/geojson_map.h"
#include "io/input_error.h"
#include "io/movingai_map.h"
#include "io/number_format.h"
#include "io/ros_map.h"
#include "io/wkt.h"
#include "io/yaml_errors.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

namespace surecover::io {
namespace {

const char* const kKeys = "name, units, outer, holes, start";
// Coordinates farther than this from the origin (metres) are refused: 1e300 overflows the
// geometry library's arithmetic (squares and rescaling), and no map is that large.
constexpr double kMaxCoordinate = 1e9;

// Throws std::invalid_argument (the caller names the file) when a coordinate of `polygon`
// exceeds kMaxCoordinate.
void check_coordinates(const Polygon& polygon) {
  const auto check = [](const Ring& ring) {
    for (const Vec2& v : ring)
      if (std::abs(v.x()) > kMaxCoordinate || std::abs(v.y()) > kMaxCoordinate)
        throw std::invalid_argument("coordinate (" + format_double(v.x()) + ", " + format_double(v.y()) +
                                    ") is too large (at most 1e9 m from the origin)");
  };
  check(polygon.outer);
  for (const Ring& hole : polygon.holes) check(hole);
}

// Present and not an explicit null (`key:` or `key: ~`): optional keys given as null count
// as absent.
bool given(const YAML::Node& node) { return node && !node.IsNull(); }

double read_number(const std::string& origin, const YAML::Node& node, const std::string& field) {
  if (!node.IsScalar()) fail_at(origin, node, field, "expected a number");
  double value = 0.0;
  if (!YAML::convert<double>::decode(node, value)) {
    // Tell a number too large for a double (1e400) from text that is no number at all.
    const std::string& s = node.Scalar();
    const char* begin = s.data() + (!s.empty() && s[0] == '+' ? 1 : 0);
    double parsed = 0.0;
    const auto [end, ec] = std::from_chars(begin, s.data() + s.size(), parsed);
    if (ec == std::errc::result_out_of_range && end == s.data() + s.size())
      fail_at(origin, node, field, "coordinate '" + s + "' is out of range (not finite)");
    fail_at(origin, node, field, "expected a number, got '" + s + "'");
  }
  if (!std::isfinite(value)) fail_at(origin, node, field, "coordinate is not finite");
  return value;
}

// `divisor` converts to metres: dividing (rather than multiplying by 0.01) gives the double
// nearest to the exact value in metres, e.g. 57 cm -> 0.57 exactly as written in metres.
Vec2 read_point(const std::string& origin, const YAML::Node& node, const std::string& field,
                double divisor) {
  if (!node.IsSequence() || node.size() != 2) fail_at(origin, node, field, "expected a point [x, y]");
  const double x = read_number(origin, node[0], field) / divisor;
  const double y = read_number(origin, node[1], field) / divisor;
  if (!std::isfinite(x) || !std::isfinite(y)) fail_at(origin, node, field, "coordinate is out of range");
  if (std::abs(x) > kMaxCoordinate || std::abs(y) > kMaxCoordinate)
    fail_at(origin, node, field, "coordinate is too large (at most 1e9 m from the origin)");
  return {x, y};
}

Ring read_ring(const std::string& origin, const YAML::Node& node, const std::string& field,
               double divisor) {
  if (!node.IsSequence()) fail_at(origin, node, field, "expected a list of [x, y] points");
  Ring ring;
  for (std::size_t i = 0; i < node.size(); ++i)
    ring.push_back(read_point(origin, node[i], field + "[" + std::to_string(i) + "]", divisor));
  return ring;
}

// Geometry errors name the ring ("outer ring ...", "hole 2 ..."); point at that ring's node.
[[noreturn]] void fail_geometry(const std::string& origin, const YAML::Node& root,
                                const std::string& message) {
  if (message.rfind("hole ", 0) == 0) {
    std::size_t h = 0;
    const char* begin = message.data() + 5;
    const auto [end, ec] = std::from_chars(begin, message.data() + message.size(), h);
    const YAML::Node holes = root["holes"];
    if (ec == std::errc() && end != begin && h >= 1 && given(holes) && holes.IsSequence() &&
        h <= holes.size())
      fail_at(origin, holes[h - 1], "holes[" + std::to_string(h - 1) + "]", message);
  }
  fail_at(origin, root["outer"], "outer", message);
}

}  // namespace

MapFile parse_yaml_map(const std::string& text, const std::string& origin) {
  std::optional<YAML::Node> document;
  try {
    document = load_one_document(text, origin);
  } catch (const YAML::Exception& e) {
    throw InputError(located_message(origin, line_of(e.mark), column_of(e.mark), "", e.msg));
  }
  if (!document)
    throw InputError(located_message(origin, 0, 0, "",
                                     std::string("file is empty (expected a YAML mapping with keys ") + kKeys + ")"));
  const YAML::Node root = *document;
  if (!root.IsMap()) {
    // A scalar or list document: its mark is where it starts (line 1 if unknown).
    const YAML::Mark mark = root.Mark();
    throw InputError(located_message(origin, std::max(line_of(mark), 1), std::max(column_of(mark), 1), "",
                                     std::string("expected a YAML mapping with keys ") + kKeys));
  }
  std::map<std::string, int> seen;  // key -> 1-based line of its first occurrence
  for (const auto& kv : root) {
    if (!kv.first.IsScalar()) fail_at(origin, kv.first, "", std::string("keys must be plain words (expected ") + kKeys + ")");
    const std::string key = kv.first.Scalar();
    if (key == "image")
      fail_at(origin, kv.first, key, "this is a ROS map_server file: read it with read_map, which loads its image");
    static const std::set<std::string> known = {"name", "units", "outer", "holes", "start"};
    if (!known.count(key)) fail_at(origin, kv.first, key, std::string("unknown key (expected ") + kKeys + ")");
    const auto [it, inserted] = seen.emplace(key, line_of(kv.first.Mark()));
    if (!inserted) fail_at(origin, kv.first, key, "duplicate key (first given on line " + std::to_string(it->second) + ")");
  }
  // A missing key is reported at the start of the mapping (its first key).
  MapFile map{"", Environment{}, std::nullopt};
  const YAML::Node name = root["name"];
  if (!name) fail_at(origin, root, "name", "required key is missing");
  if (!name.IsScalar()) fail_at(origin, name, "name", "expected a string");
  map.name = name.Scalar();
  double divisor = 1.0;
  if (const YAML::Node units = root["units"]; given(units)) {
    const std::string u = units.IsScalar() ? units.Scalar() : "";
    if (u == "m") divisor = 1.0;
    else if (u == "cm") divisor = 100.0;
    else if (u == "mm") divisor = 1000.0;
    else fail_at(origin, units, "units", "expected m, cm or mm");
  }
  const YAML::Node outer = root["outer"];
  if (!outer) fail_at(origin, root, "outer", "required key is missing");
  Polygon raw;
  raw.outer = read_ring(origin, outer, "outer", divisor);
  if (const YAML::Node holes = root["holes"]; given(holes)) {
    if (!holes.IsSequence()) fail_at(origin, holes, "holes", "expected a list of rings");
    for (std::size_t h = 0; h < holes.size(); ++h)
      raw.holes.push_back(read_ring(origin, holes[h], "holes[" + std::to_string(h) + "]", divisor));
  }
  if (const YAML::Node start = root["start"]; given(start))
    map.start = read_point(origin, start, "start", divisor);
  try {
    map.environment = Environment::from_polygon(raw);
  } catch (const GeometryError& e) {
    fail_geometry(origin, root, e.what());
  }
  return map;
}

namespace {

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

bool looks_like_wkt(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  return first != std::string::npos &&
         (text.compare(first, 7, "POLYGON") == 0 || text.compare(first, 7, "polygon") == 0);
}

bool blank(const std::string& text) { return text.find_first_not_of(" \t\r\n") == std::string::npos; }

// W from a raw polygon; coordinate and geometry errors name the file.
Environment environment_of(const Polygon& raw, const std::string& origin) {
  try {
    check_coordinates(raw);
    return Environment::from_polygon(raw);
  } catch (const std::exception& e) {  // GeometryError, std::invalid_argument, or the geometry library's
    throw InputError(located_message(origin, 0, 0, "", e.what()));
  }
}

void import_grid_map(ImportedMap& imported, const OccupancyGrid& grid, const MapReadOptions& options,
                     const std::string& origin) {
  GridImport result;
  try {
    result = import_grid(grid, options.grid);
  } catch (const GeometryError& e) {
    throw InputError(located_message(origin, 0, 0, "", e.what()));
  }
  imported.map.environment = environment_of(result.polygon, origin);
  imported.grid = result.report;
}

}  // namespace

std::string format_name(MapFormat format) {
  switch (format) {
    case MapFormat::kYamlMap: return "YAML map";
    case MapFormat::kWkt: return "WKT";
    case MapFormat::kGeoJson: return "GeoJSON";
    case MapFormat::kRosMap: return "ROS map_server";
    case MapFormat::kMovingAi: return "Moving AI";
  }
  return "unknown";
}

ImportedMap import_map(const std::filesystem::path& path, const MapReadOptions& options) {
  const std::string origin = path.string();
  const std::string text = read_file(path);
  const std::string ext = lower_extension(path);
  ImportedMap imported;
  imported.sources.push_back(path);
  imported.map.name = path.stem().string();

  MapFormat format = MapFormat::kYamlMap;
  if (ext == ".wkt") format = MapFormat::kWkt;
  else if (ext == ".yaml" || ext == ".yml") format = is_ros_map_yaml(text) ? MapFormat::kRosMap : MapFormat::kYamlMap;
  else if (ext == ".map") format = MapFormat::kMovingAi;
  else if (ext == ".geojson" || ext == ".json") format = MapFormat::kGeoJson;
  else if (ext == ".pgm" || ext == ".png" || ext == ".ppm" || ext == ".pbm")
    throw InputError(origin + ": an image alone has no scale or origin: read the ROS map_server YAML file that names it");
  else if (blank(text)) throw InputError(located_message(origin, 0, 0, "", "file is empty"));
  else if (looks_like_wkt(text)) format = MapFormat::kWkt;
  else if (looks_like_movingai_map(text)) format = MapFormat::kMovingAi;
  else if (looks_like_json(text)) format = MapFormat::kGeoJson;
  else if (is_ros_map_yaml(text)) format = MapFormat::kRosMap;
  else
    throw InputError(located_message(origin, 0, 0, "",
                                     "unknown map format (expected .yaml/.yml: our map format or a ROS map_server "
                                     "file, .wkt, .geojson or .map: Moving AI)"));
  imported.format = format;

  switch (format) {
    case MapFormat::kYamlMap:
      imported.map = parse_yaml_map(text, origin);
      break;
    case MapFormat::kWkt: {
      if (blank(text)) throw InputError(located_message(origin, 0, 0, "", "file is empty (expected one WKT POLYGON)"));
      Polygon raw;
      try {
        raw = polygon_from_wkt(text);
      } catch (const WktError& e) {
        throw InputError(located_message(origin, e.line(), e.column(), "", "malformed WKT: " + e.problem()));
      }
      imported.map.environment = environment_of(raw, origin);
      break;
    }
    case MapFormat::kGeoJson: {
      if (blank(text)) throw InputError(located_message(origin, 0, 0, "", "file is empty (expected a GeoJSON Polygon)"));
      const GeoJsonMap g = parse_geojson_map(text, origin);
      if (!g.name.empty()) imported.map.name = g.name;
      imported.map.environment = environment_of(g.polygon, origin);
      break;
    }
    case MapFormat::kRosMap: {
      const RosMapMetadata metadata = parse_ros_map_yaml(text, path);
      imported.sources.push_back(metadata.image);
      import_grid_map(imported, read_ros_map(metadata), options, origin);
      break;
    }
    case MapFormat::kMovingAi: {
      if (!options.cell_size)
        throw InputError(origin + ": a Moving AI map has no scale: a cell size in metres is required (--cell-size M)");
      import_grid_map(imported, parse_movingai_map(text, origin, *options.cell_size), options, origin);
      break;
    }
  }
  return imported;
}

MapFile read_map(const std::filesystem::path& path, const MapReadOptions& options) {
  return import_map(path, options).map;
}

MapFile read_map(const std::filesystem::path& path) { return read_map(path, MapReadOptions{}); }

}  // namespace surecover::io
