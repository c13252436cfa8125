// Purpose: reading result directories.
#include "render/result_set.h"

#include "io/atomic_file.h"
#include "io/input_error.h"
#include "io/number_format.h"
#include "io/wkt.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <map>
#include <set>

namespace surecover::render {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

json parse_json(const fs::path& file, bool skip_steps) {
  const std::string text = io::read_file(file);
  // The steps of a plan are most of its bytes: drop them while parsing unless wanted.
  const json::parser_callback_t skip = [](int depth, json::parse_event_t event, json& parsed) {
    return !(depth == 1 && event == json::parse_event_t::key && parsed == "steps");
  };
  try {
    return skip_steps ? json::parse(text, skip) : json::parse(text);
  } catch (const json::exception& e) {
    throw io::InputError(file.string() + ": malformed JSON: " + io::one_line(e.what()));
  }
}

template <typename T>
T field(const json& j, const char* key, const fs::path& file) {
  try {
    return j.at(key).get<T>();
  } catch (const json::exception&) {
    throw io::InputError(file.string() + ": missing or malformed field '" + key + "'");
  }
}

const json& member(const json& j, const char* key, const fs::path& file) {
  if (!j.is_object() || !j.contains(key)) throw io::InputError(file.string() + ": missing field '" + key + "'");
  return j[key];
}

Vec2 point(const json& p, const fs::path& file) {
  if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
    throw io::InputError(file.string() + ": expected a point [x, y]");
  return {p[0].get<double>(), p[1].get<double>()};
}

MultiPolygon read_region(const fs::path& file) {
  try {
    return io::multipolygon_from_wkt(io::read_file(file));
  } catch (const io::WktError& e) {
    throw io::InputError(file.string() + ": " + e.what());
  }
}

// One run folder with a plan.json, ccr.wkt and envelope.wkt. Returns W through `environment`.
RunResult read_run(const fs::path& dir, bool nominal_path, Polygon* environment, std::string* map_name) {
  const fs::path plan_file = dir / "plan.json";
  const json plan = parse_json(plan_file, !nominal_path);
  RunResult run;
  run.folder = dir.filename().string();
  run.theta_max_deg = field<double>(plan, "theta_max_deg", plan_file);
  run.robot_radius = field<double>(plan, "robot_radius", plan_file);
  run.coverage_ratio = field<double>(plan, "coverage_ratio", plan_file);
  run.ccr_area = field<double>(plan, "ccr_area", plan_file);
  run.start = point(member(plan, "start", plan_file), plan_file);
  if (nominal_path) {
    run.nominal_path.push_back(run.start);
    const json& steps = member(plan, "steps", plan_file);
    if (!steps.is_array()) throw io::InputError(plan_file.string() + ": 'steps' is not a list");
    run.nominal_path.reserve(steps.size() + 1);
    for (const json& step : steps) {
      const json& to = member(step, "to", plan_file);
      if (!to.is_array() || to.size() != 2) throw io::InputError(plan_file.string() + ": a step's 'to' is not a segment");
      run.nominal_path.push_back((point(to[0], plan_file) + point(to[1], plan_file)) / 2.0);
    }
  }
  try {
    *environment = io::polygon_from_wkt(field<std::string>(plan, "environment_wkt", plan_file));
  } catch (const io::WktError& e) {
    throw io::InputError(plan_file.string() + ": environment_wkt: " + e.what());
  }
  if (map_name != nullptr) *map_name = field<std::string>(plan, "map_name", plan_file);
  run.ccr = read_region(dir / "ccr.wkt");
  run.envelope = read_region(dir / "envelope.wkt");
  return run;
}

// Environment names in config order from the manifest, if there is one.
std::vector<std::string> manifest_order(const fs::path& dir) {
  std::vector<std::string> names;
  const fs::path file = dir / "manifest.json";
  if (!fs::exists(file)) return names;
  const json manifest = parse_json(file, false);
  if (manifest.contains("environments") && manifest["environments"].is_array())
    for (const json& e : manifest["environments"])
      if (e.is_object() && e.contains("name") && e["name"].is_string()) names.push_back(e["name"].get<std::string>());
  return names;
}

}  // namespace

std::vector<double> ResultSet::thetas() const {
  std::set<double> all;
  for (const EnvironmentResult& e : environments)
    for (const RunResult& r : e.runs) all.insert(r.theta_max_deg);
  return {all.begin(), all.end()};
}

std::string theta_text(double theta_max_deg) {
  std::string v = io::format_double(theta_max_deg);
  if (v.find_first_of(".e") == std::string::npos) v += ".0";
  return v;
}

ResultSet read_result_dir(const fs::path& dir, bool nominal_paths) {
  ResultSet set;
  set.dir = dir;
  if (!fs::is_directory(dir)) throw io::InputError(dir.string() + ": not a directory");
  if (!fs::is_directory(dir / "runs")) {
    if (!fs::exists(dir / "plan.json"))
      throw io::InputError(dir.string() + ": not a result directory (no runs/ folder of `surecover batch`, no "
                                          "plan.json of `surecover plan`)");
    EnvironmentResult env;
    std::string map_name;
    RunResult run = read_run(dir, nominal_paths, &env.environment, &map_name);
    run.folder = "theta_" + theta_text(run.theta_max_deg);
    env.name = map_name.empty() ? dir.filename().string() : map_name;
    env.runs.push_back(std::move(run));
    set.single_plan = true;
    set.environments.push_back(std::move(env));
    return set;
  }
  // Environment folders: manifest order first, then any others by name (e.g. merged runs).
  std::vector<std::string> order = manifest_order(dir);
  std::set<std::string> on_disk;
  for (const auto& entry : fs::directory_iterator(dir / "runs"))
    if (entry.is_directory()) on_disk.insert(entry.path().filename().string());
  std::erase_if(order, [&](const std::string& n) { return !on_disk.contains(n); });
  for (const std::string& n : on_disk)
    if (std::find(order.begin(), order.end(), n) == order.end()) order.push_back(n);

  for (const std::string& env_name : order) {
    EnvironmentResult env;
    env.name = env_name;
    bool have_environment = false;
    std::vector<fs::path> folders;
    for (const auto& entry : fs::directory_iterator(dir / "runs" / env_name))
      if (entry.is_directory() && entry.path().filename().string().starts_with("theta_")) folders.push_back(entry.path());
    std::sort(folders.begin(), folders.end());
    for (const fs::path& folder : folders) {
      const fs::path job_file = folder / "job.json";
      if (fs::exists(job_file)) {
        const json job = parse_json(job_file, false);
        if (field<std::string>(job, "status", job_file) != "ok") {
          env.failed_thetas.push_back(field<double>(job, "theta_max_deg", job_file));
          continue;
        }
      }
      Polygon w;
      env.runs.push_back(read_run(folder, nominal_paths, &w, nullptr));
      if (!have_environment) env.environment = std::move(w), have_environment = true;
    }
    if (env.runs.empty() && env.failed_thetas.empty()) continue;
    std::sort(env.runs.begin(), env.runs.end(),
              [](const RunResult& a, const RunResult& b) { return a.theta_max_deg < b.theta_max_deg; });
    std::sort(env.failed_thetas.begin(), env.failed_thetas.end());
    set.environments.push_back(std::move(env));
  }
  if (set.environments.empty()) throw io::InputError(dir.string() + ": the result directory holds no runs");
  return set;
}

}  // namespace surecover::render
