// Purpose: reading plan.json for playback, the steps converted as they are parsed.
#include "render/saved_plan.h"

#include "io/atomic_file.h"
#include "io/input_error.h"
#include "io/wkt.h"
#include "planner/coverage/step_region.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <system_error>

namespace surecover::render {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

[[noreturn]] void fail(const fs::path& file, const std::string& what) { throw io::InputError(file.string() + ": " + what); }

double number(const json& j, const char* key, const fs::path& file) {
  if (!j.is_object() || !j.contains(key)) fail(file, std::string("missing field '") + key + "'");
  const json& v = j[key];
  if (!v.is_number() || !std::isfinite(v.get<double>())) fail(file, std::string("field '") + key + "' is not a finite number");
  return v.get<double>();
}

Vec2 point(const json& p, const fs::path& file, const char* field) {
  if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number() || !std::isfinite(p[0].get<double>()) ||
      !std::isfinite(p[1].get<double>()))
    fail(file, std::string("field '") + field + "': expected a point [x, y]");
  return {p[0].get<double>(), p[1].get<double>()};
}

void segment(const json& s, const fs::path& file, const char* field, Vec2& a, Vec2& b) {
  if (!s.is_array() || s.size() != 2) fail(file, std::string("field '") + field + "': expected a segment [[px, py], [qx, qy]]");
  a = point(s[0], file, field);
  b = point(s[1], file, field);
}

SavedStep step_of(const json& s, std::size_t index, const fs::path& file) {
  const std::string where = "steps[" + std::to_string(index) + "]";
  if (!s.is_object() || !s.contains("u_deg") || !s.contains("from") || !s.contains("to"))
    fail(file, "field '" + where + "': expected {u_deg, from, to}");
  SavedStep step;
  if (!s["u_deg"].is_number() || !std::isfinite(s["u_deg"].get<double>()))
    fail(file, "field '" + where + ".u_deg' is not a finite number");
  step.u_deg = s["u_deg"].get<double>();
  segment(s["from"], file, (where + ".from").c_str(), step.from_p, step.from_q);
  segment(s["to"], file, (where + ".to").c_str(), step.to_p, step.to_q);
  if (s.contains("from_arc_centre")) step.from_arc_centre = point(s["from_arc_centre"], file, (where + ".from_arc_centre").c_str());
  if (s.contains("to_arc_centre")) step.to_arc_centre = point(s["to_arc_centre"], file, (where + ".to_arc_centre").c_str());
  return step;
}

}  // namespace

double SavedStep::region_radius(double rho) const {
  return arc_step_radius(rho, (from_q - from_p).norm(), from_arc_centre.has_value(), (to_q - to_p).norm(),
                         to_arc_centre.has_value());
}

SavedPlan read_saved_plan(const fs::path& run_dir) {
  const fs::path file = run_dir / "plan.json";
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) fail(file, "no such file (not a run folder of `surecover plan` or `batch`)");
  const std::string text = io::read_file(file);

  SavedPlan plan;
  plan.dir = run_dir;
  // Each step object is converted when its closing brace is parsed and then dropped from
  // the tree: only the small header stays as JSON. Steps are the objects at depth 2 under
  // the top-level key "steps"; any other key (known or not) is kept or ignored as a whole.
  std::string top_key;
  bool saw_steps = false;
  const json::parser_callback_t keep = [&](int depth, json::parse_event_t event, json& parsed) {
    if (depth == 1 && event == json::parse_event_t::key) {
      top_key = parsed.get<std::string>();
      if (top_key == "steps") saw_steps = true;
    }
    const bool element_end = event == json::parse_event_t::object_end || event == json::parse_event_t::array_end ||
                             event == json::parse_event_t::value;
    if (top_key == "steps" && depth == 2 && element_end) {
      if (event != json::parse_event_t::object_end)
        fail(file, "field 'steps[" + std::to_string(plan.steps.size()) + "]': expected {u_deg, from, to}");
      plan.steps.push_back(step_of(parsed, plan.steps.size(), file));
      return false;
    }
    return true;
  };
  json header;
  try {
    header = json::parse(text, keep);
  } catch (const json::exception& e) {
    fail(file, "malformed JSON: " + io::one_line(e.what()));
  }
  if (!header.is_object()) fail(file, "expected a JSON object");
  if (!header.contains("format") || header["format"] != "surecover-plan/1")
    fail(file, "field 'format': expected \"surecover-plan/1\"");
  if (!saw_steps || !header.contains("steps") || !header["steps"].is_array()) fail(file, "field 'steps': expected a list");

  if (header.contains("map_name") && header["map_name"].is_string()) plan.map_name = header["map_name"].get<std::string>();
  if (!header.contains("environment_wkt") || !header["environment_wkt"].is_string())
    fail(file, "missing field 'environment_wkt'");
  try {
    plan.environment = io::polygon_from_wkt(header["environment_wkt"].get<std::string>());
  } catch (const io::WktError& e) {
    fail(file, std::string("field 'environment_wkt': ") + e.what());
  }
  if (plan.environment.outer.size() < 3) fail(file, "field 'environment_wkt': W is empty");
  plan.robot_radius = number(header, "robot_radius", file);
  if (!(plan.robot_radius > 0)) fail(file, "field 'robot_radius' must be > 0");
  plan.theta_max_deg = number(header, "theta_max_deg", file);
  if (!header.contains("start")) fail(file, "missing field 'start'");
  plan.start = point(header["start"], file, "start");
  plan.ccr_area = number(header, "ccr_area", file);
  plan.free_area = number(header, "free_area", file);
  if (!(plan.free_area > 0)) fail(file, "field 'free_area' must be > 0");
  plan.plan_length = number(header, "plan_length", file);
  if (header.contains("parameters") && header["parameters"].is_object() &&
      header["parameters"].contains("points_per_circle")) {
    const json& n = header["parameters"]["points_per_circle"];
    if (!n.is_number_integer() || n.get<long long>() < 8 || n.get<long long>() > 1 << 20)
      fail(file, "field 'parameters.points_per_circle': expected a whole number >= 8");
    plan.points_per_circle = n.get<int>();
  }
  return plan;
}

}  // namespace surecover::render
