// Purpose: read an environment map from a file, choosing the format by extension and
// content: our YAML map format (maps/README.md) or WKT.
#pragma once

#include "planner/geometry/environment.h"

#include <filesystem>
#include <optional>
#include <string>

namespace surecover::io {

struct MapFile {
  std::string name;          // the map's name (YAML `name`, else the file's stem)
  Environment environment;   // validated and normalised W, metres
  std::optional<Vec2> start; // optional known start state from the file, metres
};

// Throws InputError with one line "FILE[:LINE:COL]: FIELD: problem" for unreadable files,
// unknown formats, malformed text, missing or mistyped fields and invalid geometry.
MapFile read_map(const std::filesystem::path& path);

// Our YAML map format, from text (`origin` names the source in messages).
MapFile parse_yaml_map(const std::string& text, const std::string& origin);

}  // namespace surecover::io
