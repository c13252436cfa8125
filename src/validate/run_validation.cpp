// Purpose: reading saved plans for the simulator, and running it on them.
#include "validate/run_validation.h"

#include "io/atomic_file.h"
#include "io/input_error.h"
#include "io/wkt.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace surecover::validate {
namespace {

namespace fs = std::filesystem;

std::vector<sim::Point> to_sim(const Ring& ring) {
  std::vector<sim::Point> out;
  for (const Vec2& v : ring) out.push_back({v.x(), v.y()});
  return out;
}

sim::Point point(const nlohmann::json& j) { return {j.at(0).get<double>(), j.at(1).get<double>()}; }

sim::Segment segment(const nlohmann::json& j) { return {point(j.at(0)), point(j.at(1))}; }

}  // namespace

std::vector<fs::path> find_runs(const fs::path& dir) {
  std::error_code ec;
  if (fs::exists(dir / "plan.json", ec)) return {dir};
  std::vector<fs::path> runs;
  if (fs::is_directory(dir / "runs", ec)) {
    for (const auto& env : fs::directory_iterator(dir / "runs", ec)) {
      if (!env.is_directory()) continue;
      for (const auto& run : fs::directory_iterator(env.path(), ec)) {
        const std::string name = run.path().filename().string();
        if (run.is_directory() && name.rfind("theta_", 0) == 0 && fs::exists(run.path() / "plan.json", ec))
          runs.push_back(run.path());
      }
    }
  }
  if (runs.empty())
    throw io::InputError(dir.string() + ": no plan.json here nor under runs/<env>/theta_<v>/");
  std::sort(runs.begin(), runs.end());
  return runs;
}

sim::ClaimedPlan load_claimed_plan(const fs::path& run_dir) {
  const fs::path plan_file = run_dir / "plan.json";
  const fs::path ccr_file = run_dir / "ccr.wkt";
  const std::string plan_text = io::read_file(plan_file);
  return parse_claimed_plan(plan_text, io::read_file(ccr_file), plan_file.string(), ccr_file.string());
}

sim::ClaimedPlan parse_claimed_plan(const std::string& plan_json, const std::string& ccr_wkt,
                                    const std::string& plan_origin, const std::string& ccr_origin) {
  sim::ClaimedPlan plan;
  try {
    const nlohmann::json j = nlohmann::json::parse(plan_json);
    if (j.value("format", "") != "surecover-plan/1") throw std::runtime_error("format is not surecover-plan/1");
    const Polygon w = io::polygon_from_wkt(j.at("environment_wkt").get<std::string>());
    plan.world.rings.push_back(to_sim(w.outer));
    for (const Ring& h : w.holes) plan.world.rings.push_back(to_sim(h));
    plan.radius = j.at("robot_radius").get<double>();
    plan.theta_max = j.at("theta_max_deg").get<double>() * std::numbers::pi / 180.0;
    plan.start = point(j.at("start"));
    for (const auto& s : j.at("steps")) {
      sim::PlanStep step{s.at("u_deg").get<double>() * std::numbers::pi / 180.0, segment(s.at("from")),
                         segment(s.at("to"))};
      if (s.contains("from_arc_centre")) step.from.arc_centre = point(s.at("from_arc_centre"));
      if (s.contains("to_arc_centre")) step.to.arc_centre = point(s.at("to_arc_centre"));
      plan.steps.push_back(step);
    }
  } catch (const std::exception& e) {
    throw io::InputError(plan_origin + ": not a readable plan: " + io::one_line(e.what()));
  }
  try {
    for (const Polygon& p : io::multipolygon_from_wkt(ccr_wkt)) {
      sim::RegionPolygon r;
      r.outer = to_sim(p.outer);
      for (const Ring& h : p.holes) r.holes.push_back(to_sim(h));
      plan.region.push_back(std::move(r));
    }
  } catch (const std::exception& e) {
    throw io::InputError(ccr_origin + ": " + io::one_line(e.what()));
  }
  return plan;
}

RunValidation validate_run(const fs::path& run_dir, const sim::ValidationOptions& options) {
  RunValidation v;
  v.dir = run_dir;
  const sim::ClaimedPlan plan = load_claimed_plan(run_dir);
  try {
    const nlohmann::json j = nlohmann::json::parse(io::read_file(run_dir / "plan.json"));
    v.map_name = j.value("map_name", run_dir.parent_path().filename().string());
    v.theta_max_deg = j.at("theta_max_deg").get<double>();
  } catch (const std::exception&) {
  }
  try {
    v.report = sim::validate_plan(plan, options);
  } catch (const std::runtime_error& e) {  // a step's ray never touched W: the plan is broken
    throw io::InputError(run_dir.string() + ": " + io::one_line(e.what()));
  }
  return v;
}

int random_trials_for(int trials) { return std::max(0, (trials - 4 + 1) / 2); }

sim::ValidationOptions validation_options(int trials, int points, std::uint64_t seed, const std::string& trials_name,
                                          const std::string& points_name) {
  if (trials < 4) throw io::InputError(trials_name + ": must be >= 4 (the fixed-disturbance trials)");
  if (points < 0) throw io::InputError(points_name + ": must be >= 0");
  sim::ValidationOptions options;
  options.random_trials = random_trials_for(trials);
  options.region_points = points;
  options.seed = seed;
  return options;
}

}  // namespace surecover::validate
