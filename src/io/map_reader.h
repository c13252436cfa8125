// Purpose: read an environment map from a file, choosing the format by extension and
// content: our YAML map format (maps/README.md), WKT, GeoJSON, ROS map_server (YAML +
// PGM/PNG image) and Moving AI grid maps; grid maps become W through grid_import.
#pragma once

#include "io/grid_import.h"
#include "planner/geometry/environment.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace surecover::io {

struct MapFile {
  std::string name;          // the map's name (YAML `name`, GeoJSON properties.name, else the file's stem)
  Environment environment;   // validated and normalised W, metres
  std::optional<Vec2> start; // optional known start state from the file, metres
};

// How grid maps (ROS map_server, Moving AI) become W; polygon formats ignore these.
struct MapReadOptions {
  std::optional<double> cell_size;  // metres per cell of Moving AI maps: required for them, ignored by others
  GridImportOptions grid;           // component choice, simplification tolerance, robot radius
};

enum class MapFormat { kYamlMap, kWkt, kGeoJson, kRosMap, kMovingAi };

// "YAML map", "WKT", "GeoJSON", "ROS map_server", "Moving AI".
std::string format_name(MapFormat format);

struct ImportedMap {
  MapFile map;
  MapFormat format = MapFormat::kYamlMap;
  std::vector<std::filesystem::path> sources;  // every file read: the map file, a ROS map's image
  std::optional<GridImportReport> grid;        // for grid formats: what the import did
};

// Dispatch: .wkt WKT; .yaml/.yml a ROS map_server file when the mapping has an `image` key,
// else our YAML map format; .map Moving AI; .geojson/.json GeoJSON; any other extension by
// content (POLYGON..., "type ..." header, '{', a YAML mapping with `image`). Throws
// InputError with one line "FILE[:LINE[:COL]]: [FIELD: ]problem" for unreadable files,
// unknown formats, malformed text, missing or mistyped fields, bad images, invalid geometry
// and grids without a free component the robot fits in.
ImportedMap import_map(const std::filesystem::path& path, const MapReadOptions& options);

// import_map(path, options).map; the one-argument form uses the default options.
MapFile read_map(const std::filesystem::path& path, const MapReadOptions& options);
MapFile read_map(const std::filesystem::path& path);

// Our YAML map format, from text (`origin` names the source in messages).
MapFile parse_yaml_map(const std::string& text, const std::string& origin);

}  // namespace surecover::io
