// Purpose: JSON, WKT and GeoJSON writers of a plan.
#include "io/plan_writer.h"

#include "io/atomic_file.h"
#include "io/input_error.h"
#include "io/wkt.h"

#include <cmath>
#include <numbers>

namespace surecover::io {
namespace {

using json = nlohmann::ordered_json;

double degrees(double radians) { return radians * 180.0 / std::numbers::pi; }

// Heading in degrees in [0, 360).
double heading_degrees(double radians) {
  double d = std::fmod(degrees(radians), 360.0);
  if (d < 0) d += 360.0;
  return d;
}

json point(const Vec2& v) { return json::array({v.x(), v.y()}); }

json ring_coordinates(const Ring& ring) {
  json out = json::array();
  for (std::size_t i = 0; i <= ring.size(); ++i) out.push_back(point(ring[i % ring.size()]));
  return out;
}

}  // namespace

json plan_to_json(const std::string& map_name, const Environment& environment,
                  const PlannerOptions& options, const PlanResult& result) {
  json steps = json::array();
  for (const PlanStep& s : result.steps) {
    steps.push_back({{"u_deg", heading_degrees(s.u)},
                     {"from", json::array({point(s.from_p), point(s.from_q)})},
                     {"to", json::array({point(s.to_p), point(s.to_q)})}});
  }
  json layers = json::array();
  for (const Layer& l : options.layers) layers.push_back(json::array({l.length, l.max_offset}));
  json timings = json::object();
  for (const auto& [phase, seconds] : result.timings_s) timings[phase] = seconds;
  return {
      {"format", kPlanFormat},
      {"map_name", map_name},
      {"environment_wkt", to_wkt(environment.polygon())},
      {"robot_radius", options.robot_radius},
      {"theta_max_deg", degrees(options.theta_max)},
      {"start", point(result.start)},
      {"steps", steps},
      {"ccr_area", result.ccr_area},
      {"free_area", result.free_area},
      {"coverage_ratio", result.coverage_ratio},
      {"envelope_area", result.envelope_area},
      {"envelope_ratio", result.envelope_area / result.free_area},
      {"plan_length", result.plan_length},
      {"graph", {{"nodes", result.nodes}, {"edges", result.edges},
                 {"start_node", result.start_node},
                 {"start_component_nodes", result.start_component_nodes},
                 {"start_rule", result.start_rule},
                 {"forays", result.forays},
                 {"regions_built", result.regions_built}}},
      {"cspace", {{"area", result.cspace_area}, {"faces", result.cspace_faces},
                  {"arcs", result.cspace_arcs}, {"components", result.cspace_components}}},
      {"parameters", {{"layers", layers}, {"min_gain", options.min_gain},
                      {"points_per_circle", options.points_per_circle},
                      {"envelope_points_per_circle", options.envelope_points_per_circle},
                      {"reference", options.reference}}},
      {"timings_s", timings},
  };
}

json region_to_geojson(const MultiPolygon& region, const std::string& map_name,
                       double theta_max_deg) {
  json polygons = json::array();
  for (const Polygon& p : region) {
    json rings = json::array({ring_coordinates(p.outer)});
    for (const Ring& hole : p.holes) rings.push_back(ring_coordinates(hole));
    polygons.push_back(rings);
  }
  return {{"type", "FeatureCollection"},
          {"features", json::array({{{"type", "Feature"},
                                     {"properties", {{"map_name", map_name},
                                                     {"theta_max_deg", theta_max_deg},
                                                     {"area", area(region)}}},
                                     {"geometry", {{"type", "MultiPolygon"},
                                                   {"coordinates", polygons}}}}})}};
}

void write_plan_outputs(const std::filesystem::path& dir, const std::string& map_name,
                        const Environment& environment, const PlannerOptions& options,
                        const PlanResult& result) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir.string() + ": cannot create output directory: " + ec.message());
  const double theta_deg = degrees(options.theta_max);
  write_file_atomically(dir / "plan.json",
                        plan_to_json(map_name, environment, options, result).dump(1, ' ') + "\n");
  write_file_atomically(dir / "ccr.wkt", to_wkt(result.ccr) + "\n");
  write_file_atomically(dir / "ccr.geojson",
                        region_to_geojson(result.ccr, map_name, theta_deg).dump() + "\n");
  write_file_atomically(dir / "envelope.wkt", to_wkt(result.envelope) + "\n");
}

}  // namespace surecover::io
