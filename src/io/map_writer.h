// Purpose: writing W as a map file, our YAML map format or WKT (what `surecover import`
// produces), so that read_map gives the same polygon back.
#pragma once

#include "planner/geometry/polygon.h"

#include <filesystem>
#include <string>

namespace surecover::io {

// Our YAML map format (maps/README.md): name, units m, outer, holes; round-trip coordinates.
std::string yaml_map_text(const std::string& name, const Polygon& polygon);

// By the extension of `path`: .wkt (one POLYGON) or .yaml/.yml; written atomically.
// Throws InputError for another extension or when the file cannot be written.
void write_map_file(const std::filesystem::path& path, const std::string& name, const Polygon& polygon);

}  // namespace surecover::io
