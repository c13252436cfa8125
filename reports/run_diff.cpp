// Purpose: matching and comparing the runs of two results.
#include "reports/run_diff.h"

#include "batch/job.h"
#include "io/atomic_file.h"
#include "io/input_error.h"
#include "io/wkt.h"

#include <algorithm>
#include <map>

namespace surecover::reports {
namespace {

namespace fs = std::filesystem;
using Key = std::pair<std::string, double>;

Side side_of(const ResultInput& in) {
  Side s;
  s.label = in.path.string();
  s.bare_summary = in.bare_summary;
  if (in.manifest) s.tool_version = in.manifest->value("tool_version", "");
  return s;
}

MultiPolygon read_region(const fs::path& file) {
  try {
    return io::multipolygon_from_wkt(io::read_file(file));
  } catch (const io::WktError& e) {
    throw io::InputError(file.string() + ": " + e.what());
  }
}

// W as planned (plan.json environment_wkt), skipping the steps (plan.json can be tens of MB).
Polygon read_environment(const fs::path& plan_file) {
  const nlohmann::json::parser_callback_t skip_steps = [](int depth, nlohmann::json::parse_event_t event,
                                                          nlohmann::json& parsed) {
    return !(event == nlohmann::json::parse_event_t::key && depth == 1 && parsed == "steps");
  };
  try {
    const nlohmann::json plan = nlohmann::json::parse(io::read_file(plan_file), skip_steps);
    return io::polygon_from_wkt(plan.at("environment_wkt").get<std::string>());
  } catch (const io::InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw io::InputError(plan_file.string() + ": environment_wkt: " + io::one_line(e.what()));
  }
}

bool same(const std::optional<double>& a, const std::optional<double>& b) { return a == b; }

}  // namespace

std::string run_name(const SummaryRow& row) { return row.environment + ", \u03B8max " + row.theta_text + "\u00B0"; }

std::size_t DiffResult::regressions() const {
  return static_cast<std::size_t>(std::count_if(runs.begin(), runs.end(), [](const RunDiff& r) { return r.regression; }));
}

std::size_t DiffResult::changed() const {
  return static_cast<std::size_t>(std::count_if(runs.begin(), runs.end(), [](const RunDiff& r) { return r.changed; }));
}

bool DiffResult::identical() const {
  return changed() == 0 && only_old.empty() && only_new.empty() && environments.empty();
}

DiffResult diff_results(const ResultInput& old_in, const ResultInput& new_in, const DiffOptions& options) {
  DiffResult d;
  d.old_side = side_of(old_in);
  d.new_side = side_of(new_in);
  d.tolerance = options.tolerance;
  d.length_tolerance = options.length_tolerance;

  for (const auto* in : {&old_in, &new_in}) {
    const std::string which = in == &old_in ? "OLD" : "NEW";
    if (in->bare_summary)
      d.notes.push_back(which + " is a bare summary.csv: no certainly covered regions (no gained/lost area or "
                                "picture), no runtimes, no map or parameter hashes on that side");
    else if (!in->manifest)
      d.notes.push_back(which + " has no manifest.json: map and parameter hashes are not compared");
    else if (in->wall_s.empty())
      d.notes.push_back(which + " has no timings.csv: no runtime ratio");
  }

  const bool areas = options.areas && !old_in.bare_summary && !new_in.bare_summary;

  std::map<Key, const SummaryRow*> old_rows;
  for (const SummaryRow& r : old_in.summary.rows) old_rows[{r.environment, r.theta_max_deg}] = &r;
  std::map<Key, bool> matched;
  for (const SummaryRow& n : new_in.summary.rows) {
    const Key key{n.environment, n.theta_max_deg};
    const auto it = old_rows.find(key);
    if (it == old_rows.end()) {
      d.only_new.push_back(n);
      continue;
    }
    matched[key] = true;
    const SummaryRow& o = *it->second;
    RunDiff r;
    r.old_row = o;
    r.new_row = n;
    const double old_ratio = o.ok() ? o.coverage_ratio.value_or(0.0) : 0.0;
    const double new_ratio = n.ok() ? n.coverage_ratio.value_or(0.0) : 0.0;
    if (o.ok() || n.ok()) r.ratio_change = new_ratio - old_ratio;
    if (o.steps && n.steps) r.steps_change = *n.steps - *o.steps;
    if (o.plan_length && n.plan_length) r.length_change = *n.plan_length - *o.plan_length;
    const auto wo = old_in.wall_s.find(key), wn = new_in.wall_s.find(key);
    if (wo != old_in.wall_s.end() && wn != new_in.wall_s.end() && wo->second > 0.0)
      r.runtime_ratio = wn->second / wo->second;
    r.coverage_regression = o.ok() && (!n.ok() || new_ratio - old_ratio < -options.tolerance);
    r.length_regression = options.length_tolerance && o.ok() && n.ok() && o.plan_length && n.plan_length &&
                          *o.plan_length > 0.0 && *n.plan_length > *o.plan_length * (1.0 + *options.length_tolerance);
    r.regression = r.coverage_regression || r.length_regression;
    r.changed = o.status != n.status || !same(o.coverage_ratio, n.coverage_ratio) || o.steps != n.steps ||
                !same(o.plan_length, n.plan_length) || o.nodes != n.nodes || o.edges != n.edges ||
                !same(o.ccr_area, n.ccr_area) || !same(o.free_area, n.free_area) ||
                !same(o.envelope_ratio, n.envelope_ratio) || o.radius != n.radius;

    if (!options.areas) {
      r.area_note = "not computed (--no-area)";
    } else if (!areas) {
      r.area_note = "bare summary.csv";
    } else if (!o.ok() || !n.ok()) {
      r.area_note = "failed run";
    } else {
      const fs::path fo = old_in.run_dir(o) / "ccr.wkt", fn = new_in.run_dir(n) / "ccr.wkt";
      std::error_code ec;
      if (!fs::exists(fo, ec) || !fs::exists(fn, ec)) {
        r.area_note = "ccr.wkt missing";
      } else if (io::read_file(fo) == io::read_file(fn)) {
        // Byte-identical regions (the usual case for an unchanged planner) need no geometry.
        r.area = AreaChange{};
      } else {
        try {
          r.area = area_change(read_region(fo), r.new_region = read_region(fn));
        } catch (const GeometryError& e) {
          throw io::InputError(fo.string() + " / " + fn.string() + ": " + e.what());
        }
        if (r.area->gained_area > 0.0 || r.area->lost_area > 0.0) r.changed = true;
        const fs::path plan = new_in.run_dir(n) / "plan.json";
        r.environment = read_environment(fs::exists(plan, ec) ? plan : old_in.run_dir(o) / "plan.json");
      }
    }
    d.runs.push_back(std::move(r));
  }
  for (const SummaryRow& o : old_in.summary.rows)
    if (!matched.count({o.environment, o.theta_max_deg})) d.only_old.push_back(o);

  // Environments both manifests describe, with a different map or parameters.
  for (const EnvironmentInfo& n : new_in.environments) {
    const EnvironmentInfo* o = old_in.environment(n.name);
    if (o == nullptr) continue;
    EnvironmentDiff e;
    e.name = n.name;
    e.old_map_sha256 = o->map_sha256;
    e.new_map_sha256 = n.map_sha256;
    e.old_parameters = o->parameters.dump();
    e.new_parameters = n.parameters.dump();
    if (e.map_changed() || e.parameters_changed()) d.environments.push_back(std::move(e));
  }
  return d;
}

}  // namespace surecover::reports
