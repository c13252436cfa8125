// Purpose: map files from polygons (yaml-cpp's emitter for YAML, wkt.h for WKT).
#include "io/map_writer.h"

#include "io/atomic_file.h"
#include "io/input_error.h"
#include "io/number_format.h"
#include "io/wkt.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>

namespace surecover::io {
namespace {

void emit_ring(YAML::Emitter& out, const Ring& ring) {
  out << YAML::BeginSeq;
  for (const Vec2& v : ring)
    out << YAML::Flow << YAML::BeginSeq << format_double(v.x()) << format_double(v.y()) << YAML::EndSeq;
  out << YAML::EndSeq;
}

}  // namespace

std::string yaml_map_text(const std::string& name, const Polygon& polygon) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << name;
  out << YAML::Key << "units" << YAML::Value << "m";
  out << YAML::Key << "outer" << YAML::Value;
  emit_ring(out, polygon.outer);
  out << YAML::Key << "holes" << YAML::Value << YAML::BeginSeq;
  for (const Ring& hole : polygon.holes) emit_ring(out, hole);
  out << YAML::EndSeq;
  out << YAML::EndMap;
  return std::string("# written by surecover import\n") + out.c_str() + "\n";
}

void write_map_file(const std::filesystem::path& path, const std::string& name, const Polygon& polygon) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".wkt") write_file_atomically(path, to_wkt(polygon) + "\n");
  else if (ext == ".yaml" || ext == ".yml") write_file_atomically(path, yaml_map_text(name, polygon));
  else throw InputError(path.string() + ": unknown output format (expected .wkt or .yaml)");
}

}  // namespace surecover::io
