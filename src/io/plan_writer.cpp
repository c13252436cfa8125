// Purpose: JSON, WKT and GeoJSON writers of a plan.
#include "io/plan_writer.h"

#include "io/atomic_file.h"
#include "io/input_error.h"
#include "io/wkt.h"

#include <charconv>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

namespace surecover::io {
namespace {

using json = nlohmann::ordered_json;

double degrees(double radians) { return radians * 180.0 / std::numbers::pi; }

// theta_max in degrees as the user wrote it: the shortest decimal whose conversion to
// radians (deg * pi / 180, as the command line does it) gives `radians` back, so that
// --theta-max 6.5 is written 6.5 and not 6.500000000000001.
double theta_degrees(double radians) {
  const double d = degrees(radians);
  if (!std::isfinite(d)) return d;
  char buffer[64];
  for (int precision = 1; precision <= 17; ++precision) {
    const auto written = std::to_chars(buffer, buffer + sizeof buffer, d, std::chars_format::general, precision);
    double candidate = 0.0;
    std::from_chars(buffer, written.ptr, candidate);
    if (candidate * std::numbers::pi / 180.0 == radians) return candidate;
  }
  return d;
}

json point(const Vec2& v) { return json::array({v.x(), v.y()}); }

// A closed GeoJSON ring (first position repeated at the end); empty for an empty ring.
json ring_coordinates(const Ring& ring) {
  json out = json::array();
  if (ring.empty()) return out;
  for (std::size_t i = 0; i <= ring.size(); ++i) out.push_back(point(ring[i % ring.size()]));
  return out;
}

// Map names come from the user's file: invalid UTF-8 is replaced instead of making dump() throw.
std::string dump(const json& j, int indent) {
  return j.dump(indent, ' ', false, json::error_handler_t::replace) + "\n";
}

json step_to_json(const PlanStep& s) {
  json j = {{"u_deg", heading_degrees(s.u)},
            {"from", json::array({point(s.from_p), point(s.from_q)})},
            {"to", json::array({point(s.to_p), point(s.to_q)})}};
  if (s.from_arc_centre) j["from_arc_centre"] = point(*s.from_arc_centre);
  if (s.to_arc_centre) j["to_arc_centre"] = point(*s.to_arc_centre);
  return j;
}

// plan.json without its steps ("steps" is an empty array).
json plan_header_json(const std::string& map_name, const Environment& environment,
                      const PlannerOptions& options, const PlanResult& result) {
  json steps = json::array();
  json layers = json::array();
  for (const Layer& l : options.graph.layers) layers.push_back(json::array({l.length, l.max_offset}));
  json timings = json::object();
  for (const auto& [phase, seconds] : result.timings_s) timings[phase] = seconds;
  json peak_memory = json::object();
  for (const auto& [phase, mib] : result.peak_rss_mib) peak_memory[phase] = mib;
  json curve = json::array();
  for (const CoveragePoint& c : result.coverage_curve) curve.push_back(json::array({c.step, c.length, c.covered}));
  const auto optional_number = [](const std::optional<double>& v) { return v ? json(*v) : json(nullptr); };
  return {
      {"format", kPlanFormat},
      {"map_name", map_name},
      {"environment_wkt", to_wkt(environment.polygon())},
      {"robot_radius", options.robot_radius},
      {"theta_max_deg", theta_degrees(options.theta_max)},
      {"start", point(result.start)},
      {"steps", steps},
      {"ccr_area", result.ccr_area},
      {"free_area", result.free_area},
      {"coverage_ratio", result.coverage_ratio},
      {"envelope_area", result.envelope_area},
      {"envelope_ratio", result.envelope_area / result.free_area},
      {"plan_length", result.plan_length},
      {"lawnmower_ratio", result.lawnmower_ratio},
      {"length_to_90", result.length_to_90},
      {"length_to_99", result.length_to_99},
      {"graph", {{"builder", graph_kind_name(result.graph)},
                 {"nodes", result.nodes}, {"edges", result.edges},
                 {"nodes_with_edges", result.graph_report.sources},
                 {"focused", result.graph_report.focused},
                 {"layer_nodes", result.graph_report.layer_nodes},
                 {"face_nodes", result.graph_report.face_nodes},
                 {"corner_nodes", result.graph_report.corner_nodes},
                 {"gap_nodes", result.graph_report.gap_nodes},
                 {"landing_nodes", result.graph_report.landing_nodes},
                 {"arc_nodes", result.graph_report.arc_nodes},
                 {"landing_rounds", result.graph_report.landing_rounds},
                 {"start_node", result.start_node},
                 {"start_component_nodes", result.start_component_nodes},
                 {"start_rule", result.start_rule},
                 {"forays", result.forays},
                 {"regions_built", result.regions_built}}},
      {"route", {{"router", router_name(result.router)},
                 {"coverage_tolerance", options.route.coverage_tolerance},
                 {"max_length", optional_number(options.route.max_length)},
                 {"coverage_target", optional_number(options.route.coverage_target)},
                 {"chosen_edges", result.chosen_edges},
                 {"components_visited", result.components_visited}}},
      {"coverage_curve", curve},
      {"cspace", {{"area", result.cspace_area}, {"faces", result.cspace_faces},
                  {"arcs", result.cspace_arcs}, {"components", result.cspace_components}}},
      {"parameters", {{"layers", layers},
                      {"graph", graph_kind_name(options.graph.kind)},
                      {"node_budget", options.graph.adaptive.node_budget},
                      {"max_edges", options.graph.adaptive.max_edges},
                      {"route", router_name(options.route.router)},
                      {"min_gain", options.min_gain},
                      {"points_per_circle", options.points_per_circle},
                      {"envelope_points_per_circle", options.envelope_points_per_circle},
                      {"reference", options.reference}}},
      {"timings_s", timings},
      {"peak_rss_mib", peak_memory},
  };
}

// plan.json as text: the header indented by one space, the steps one per line, each
// formatted on its own (a plan of 100,000 steps never becomes one document in memory).
std::string plan_json_text(const std::string& map_name, const Environment& environment,
                           const PlannerOptions& options, const PlanResult& result) {
  std::string text = dump(plan_header_json(map_name, environment, options, result), 1);
  // A raw newline never occurs inside a JSON string, so this is the key, not map text.
  const std::string empty_steps = "\n \"steps\": [],";
  const std::size_t at = text.find(empty_steps);
  if (result.steps.empty()) return text;
  // Should the header ever be laid out otherwise, the whole document the slow way.
  if (at == std::string::npos) return dump(plan_to_json(map_name, environment, options, result), 1);
  std::string steps = "\n \"steps\": [";
  for (std::size_t i = 0; i < result.steps.size(); ++i) {
    steps += i == 0 ? "\n  " : ",\n  ";
    steps += step_to_json(result.steps[i]).dump(-1, ' ', false, json::error_handler_t::replace);
  }
  steps += "\n ],";
  text.replace(at, empty_steps.size(), steps);
  return text;
}

}  // namespace

double heading_degrees(double radians) {
  double d = std::fmod(degrees(radians), 360.0);
  if (d < 0) d += 360.0;
  if (d >= 360.0) d = 0.0;  // -1e-15 + 360 rounds to 360
  return d + 0.0;           // -0 -> 0
}

json plan_to_json(const std::string& map_name, const Environment& environment,
                  const PlannerOptions& options, const PlanResult& result) {
  json plan = plan_header_json(map_name, environment, options, result);
  json& steps = plan["steps"];
  for (const PlanStep& s : result.steps) steps.push_back(step_to_json(s));
  return plan;
}

json region_to_geojson(const MultiPolygon& region, const std::string& map_name,
                       double theta_max_deg) {
  json polygons = json::array();
  for (const Polygon& p : region) {
    if (p.outer.empty()) continue;
    json rings = json::array({ring_coordinates(p.outer)});
    for (const Ring& hole : p.holes)
      if (!hole.empty()) rings.push_back(ring_coordinates(hole));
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
  // Everything is formatted before the directory is touched, so a formatting failure
  // leaves nothing behind.
  const double theta_deg = theta_degrees(options.theta_max);
  const std::pair<const char*, std::string> files[] = {
      {"plan.json", plan_json_text(map_name, environment, options, result)},
      {"ccr.wkt", to_wkt(result.ccr) + "\n"},
      {"ccr.geojson", dump(region_to_geojson(result.ccr, map_name, theta_deg), -1)},
      {"envelope.wkt", to_wkt(result.envelope) + "\n"},
  };
  if (dir.empty()) throw InputError("output directory: the path is empty");
  // The folders this call creates, deepest first: removed again (when still empty) if the
  // files cannot be written, so a failure leaves no trace.
  std::vector<std::filesystem::path> created;
  std::error_code ec;
  for (std::filesystem::path p = dir; !p.empty() && !std::filesystem::exists(p, ec); p = p.parent_path()) {
    created.push_back(p);
    if (!p.has_relative_path() || p.parent_path() == p) break;
  }
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir.string() + ": cannot create output directory: " + ec.message());
  if (!std::filesystem::is_directory(dir, ec))
    throw InputError(dir.string() + ": cannot create output directory: not a directory");
  // All four or none: an earlier plan in `dir` stays whole when a write fails.
  std::vector<std::pair<std::filesystem::path, std::string>> contents;
  for (const auto& [name, content] : files) contents.emplace_back(dir / name, content);
  try {
    write_files_atomically(contents);
  } catch (...) {
    for (const std::filesystem::path& p : created) std::filesystem::remove(p, ec);  // only if empty
    throw;
  }
}

}  // namespace surecover::io
