// Purpose: map format dispatch and the YAML map reader (yaml-cpp).
#include "io/map_reader.h"

#include "io/atomic_file.h"
#include "io/input_error.h"
#include "io/wkt.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <set>

namespace surecover::io {
namespace {

const char* const kKeys = "name, units, outer, holes, start";

// yaml-cpp marks are 0-based (-1: unknown); messages are 1-based (0: left out).
int line_of(const YAML::Mark& mark) { return mark.line >= 0 ? mark.line + 1 : 0; }
int column_of(const YAML::Mark& mark) { return mark.column >= 0 ? mark.column + 1 : 0; }

[[noreturn]] void fail_at(const std::string& origin, const YAML::Node& node, const std::string& field,
                          const std::string& message) {
  const YAML::Mark mark = node.Mark();
  throw InputError(located_message(origin, line_of(mark), column_of(mark), field, message));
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
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text);
  } catch (const YAML::Exception& e) {
    throw InputError(located_message(origin, line_of(e.mark), column_of(e.mark), "", e.msg));
  }
  if (documents.empty())
    throw InputError(located_message(origin, 0, 0, "",
                                     std::string("file is empty (expected a YAML mapping with keys ") + kKeys + ")"));
  if (documents.size() > 1)
    fail_at(origin, documents[1], "", "expected one YAML document, found " + std::to_string(documents.size()));
  const YAML::Node root = documents[0];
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
      fail_at(origin, kv.first, key, "ROS map_server files are not supported yet (expected our YAML map format)");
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

MapFile read_map(const std::filesystem::path& path) {
  const std::string origin = path.string();
  const std::string text = read_file(path);
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  const auto first = text.find_first_not_of(" \t\r\n");
  const bool looks_wkt = first != std::string::npos &&
                         (text.compare(first, 7, "POLYGON") == 0 || text.compare(first, 7, "polygon") == 0);
  if (ext == ".wkt" || (ext != ".yaml" && ext != ".yml" && looks_wkt)) {
    if (first == std::string::npos) throw InputError(located_message(origin, 0, 0, "", "file is empty (expected one WKT POLYGON)"));
    MapFile map{path.stem().string(), Environment{}, std::nullopt};
    try {
      map.environment = Environment::from_polygon(polygon_from_wkt(text));
    } catch (const WktError& e) {
      throw InputError(located_message(origin, e.line(), e.column(), "", "malformed WKT: " + e.problem()));
    } catch (const std::exception& e) {
      throw InputError(located_message(origin, 0, 0, "", e.what()));
    }
    return map;
  }
  if (ext == ".yaml" || ext == ".yml") return parse_yaml_map(text, origin);
  if (first == std::string::npos) throw InputError(located_message(origin, 0, 0, "", "file is empty"));
  throw InputError(located_message(origin, 0, 0, "", "unknown map format (expected .yaml, .yml or .wkt)"));
}

}  // namespace surecover::io
