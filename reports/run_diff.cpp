// Purpose: matching and comparing the runs of two results.
#include "reports/run_diff.h"

#include "batch/job.h"
#include "io/atomic_file.h"
#include "io/input_error.h"
#include "render/result_set.h"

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

// Regions of a directory's successful runs, by (environment, theta), with W.
struct Regions {
  std::map<Key, const render::RunResult*> runs;
  std::map<std::string, const Polygon*> environments;
  render::ResultSet set;
};

void load_regions(const ResultInput& in, Regions& out) {
  std::error_code ec;
  if (in.bare_summary || !fs::is_directory(in.dir / "runs", ec)) return;
  out.set = render::read_result_dir(in.dir, false);
  for (const render::EnvironmentResult& e : out.set.environments) {
    out.environments[e.name] = &e.environment;
    for (const render::RunResult& r : e.runs) out.runs[{e.name, r.theta_max_deg}] = &r;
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

  Regions old_regions, new_regions;
  const bool areas = options.areas && !old_in.bare_summary && !new_in.bare_summary;
  if (areas) {
    load_regions(old_in, old_regions);
    load_regions(new_in, new_regions);
  }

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
    r.regression = o.ok() && (!n.ok() || new_ratio - old_ratio < -options.tolerance);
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
      const auto ro = old_regions.runs.find(key), rn = new_regions.runs.find(key);
      if (ro == old_regions.runs.end() || rn == new_regions.runs.end()) {
        r.area_note = "ccr.wkt missing";
      } else {
        // Byte-identical regions (the usual case for an unchanged planner) need no geometry.
        const fs::path fo = old_in.run_dir(o) / "ccr.wkt", fn = new_in.run_dir(n) / "ccr.wkt";
        if (io::read_file(fo) == io::read_file(fn)) {
          r.area = AreaChange{};
        } else {
          try {
            r.area = area_change(ro->second->ccr, rn->second->ccr);
          } catch (const GeometryError& e) {
            throw io::InputError(fo.string() + " / " + fn.string() + ": " + e.what());
          }
          if (r.area->gained_area > 0.0 || r.area->lost_area > 0.0) r.changed = true;
          r.new_region = rn->second->ccr;
        }
      }
    }
    if (const auto w = new_regions.environments.find(n.environment); w != new_regions.environments.end())
      r.environment = *w->second;
    else if (const auto w2 = old_regions.environments.find(n.environment); w2 != old_regions.environments.end())
      r.environment = *w2->second;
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
