// Purpose: the OMPL benchmark log of a result directory. Format: OMPL's "benchmark log
// file format" (EBNF in OMPL's doc/markdown/benchmark.md), as ompl::tools::Benchmark::
// saveResultsToStream writes it: preamble, then per planner its name, common properties,
// run property names, runs ("value; " per property) and a "." line.
#include "reports/ompl_log.h"

#include "batch/job_record.h"
#include "io/atomic_file.h"
#include "io/input_error.h"
#include "io/number_format.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <map>

namespace surecover::reports {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// One token: OMPL reads the experiment name and host as the last word of their lines.
std::string token(const std::string& text) {
  std::string out;
  for (const char c : text) out += (static_cast<unsigned char>(c) <= ' ' || c == 0x7F) ? '_' : c;
  return out.empty() ? "unknown" : out;
}

// One line: names and values may hold spaces but no line breaks.
std::string one_line(const std::string& text) { return io::one_line(text); }

std::string number(const json& j, const char* key) {
  return j.contains(key) && j[key].is_number() ? io::format_double(j[key].get<double>()) : "0";
}

}  // namespace

const std::vector<std::string>& ompl_run_properties() {
  static const std::vector<std::string> p = [] {
    std::vector<std::string> v = {
        "ccr area REAL",         "coverage ratio REAL",  "cspace time REAL",  "edges INTEGER",
        "envelope ratio REAL",   "forays time REAL",     "free area REAL",    "graph time REAL",
        "nodes INTEGER",         "plan length REAL",     "route time REAL",   "solved BOOLEAN",    "steps INTEGER",
        "time REAL",             "union time REAL",      "violations INTEGER"};
    std::sort(v.begin(), v.end());
    return v;
  }();
  return p;
}

std::string ompl_log(const ResultInput& result) {
  if (!result.manifest) throw io::InputError((result.dir / "manifest.json").string() + ": not found: an OMPL log needs the manifest");
  const json& m = *result.manifest;
  const json config = m.value("config", json::object());
  std::string out;
  out += "surecover version " + token(m.value("tool_version", "unknown")) + "\n";
  out += "Experiment " + token(config.value("name", "surecover")) + "\n";
  // Experiment properties: numbers only (the EBNF's `name type "=" num`).
  std::size_t failed = 0;
  for (const SummaryRow& r : result.summary.rows) failed += r.ok() ? 0 : 1;
  const std::vector<std::pair<std::string, std::string>> props = {
      {"failed_jobs INTEGER", std::to_string(failed)},
      {"jobs INTEGER", std::to_string(result.summary.rows.size())},
      {"peak_rss_mb REAL", number(m, "peak_rss_mb")},
      {"threads INTEGER", number(m, "threads")}};
  out += std::to_string(props.size()) + " experiment properties\n";
  for (const auto& [k, v] : props) out += k + " = " + v + "\n";
  out += "Running on " + token(m.value("host", "unknown")) + "\n";
  out += "Starting at " + one_line(m.value("started_at", "unknown")) + "\n";
  out += "<<<|\n";
  out += "surecover batch result " + one_line(result.dir.string()) + "\n";
  out += "config " + one_line(config.value("name", "")) + " file " + one_line(config.value("file", "")) + " sha256 " +
         one_line(config.value("sha256", "")) + "\n";
  out += "shard " + one_line(m.value("shard", "1/1")) + "\n";
  for (const EnvironmentInfo& e : result.environments)
    out += "environment " + one_line(e.name) + " map " + one_line(e.map) + " sha256 " + e.map_sha256 + " parameters " +
           one_line(e.parameters.dump()) + "\n";
  out += "|>>>\n";
  // The planner is deterministic and has no time or memory limit.
  out += "0 is the random seed\n";
  out += "0 seconds per run\n";
  out += "0 MB per run\n";
  out += "1 runs per planner\n";
  out += number(m, "wall_s") + " seconds spent to collect the data\n";
  out += "0 enum type\n";
  out += std::to_string(result.summary.rows.size()) + " planners\n";
  for (const SummaryRow& r : result.summary.rows) {
    out += "surecover_" + token(r.environment) + "_theta_" + token(r.theta_text) + "\n";
    std::map<std::string, std::string> common = {{"environment", one_line(r.environment)},
                                                 {"theta_max_deg", r.theta_text},
                                                 {"radius", io::format_double(r.radius)}};
    if (const EnvironmentInfo* e = result.environment(r.environment)) {
      common["map_sha256"] = e->map_sha256;
      common["parameters_sha256"] = e->parameters_sha256;
      if (e->parameters.contains("layers")) common["layers"] = e->parameters["layers"].dump();
    }
    out += std::to_string(common.size()) + " common properties\n";
    for (const auto& [k, v] : common) out += k + " = " + v + "\n";
    // Times of the planner phases, from job.json.
    std::map<std::string, double> timings;
    std::error_code ec;
    const fs::path job = result.run_dir(r) / "job.json";
    if (fs::exists(job, ec)) {
      try {
        timings = batch::record_from_json(json::parse(io::read_file(job))).timings_s;
      } catch (const io::InputError&) {
        throw;
      } catch (const std::exception& e) {
        throw io::InputError(job.string() + ": not a job record: " + e.what());
      }
    }
    const auto time = [&](const char* phase) {
      const auto it = timings.find(phase);
      return it == timings.end() ? std::string() : io::format_double(it->second);
    };
    const auto opt = [](const auto& v) { return v ? io::format_double(static_cast<double>(*v)) : std::string(); };
    const std::map<std::string, std::string> values = {
        {"ccr area REAL", opt(r.ccr_area)},
        {"coverage ratio REAL", opt(r.coverage_ratio)},
        {"cspace time REAL", time("cspace")},
        {"edges INTEGER", r.edges ? std::to_string(*r.edges) : ""},
        {"envelope ratio REAL", opt(r.envelope_ratio)},
        {"forays time REAL", time("forays")},
        {"free area REAL", opt(r.free_area)},
        {"graph time REAL", time("graph")},
        {"nodes INTEGER", r.nodes ? std::to_string(*r.nodes) : ""},
        {"plan length REAL", opt(r.plan_length)},
        {"route time REAL", time("route")},  // the tour router; the paper's is "forays time"
        {"solved BOOLEAN", r.ok() ? "1" : "0"},
        {"steps INTEGER", r.steps ? std::to_string(*r.steps) : ""},
        {"time REAL", time("wall")},
        {"union time REAL", time("union")},
        {"violations INTEGER", r.violations ? std::to_string(*r.violations) : ""}};
    out += std::to_string(ompl_run_properties().size()) + " properties for each run\n";
    for (const std::string& p : ompl_run_properties()) out += p + "\n";
    out += "1 runs\n";
    for (const std::string& p : ompl_run_properties()) out += values.at(p) + "; ";
    out += "\n.\n";
  }
  return out;
}

fs::path write_ompl_log(const fs::path& dir) {
  const ResultInput result = read_result_input(dir);
  if (result.bare_summary) throw io::InputError(dir.string() + ": not a directory: an OMPL log needs a batch result directory");
  const fs::path file = dir / "ompl.log";
  io::write_file_atomically(file, ompl_log(result));
  return file;
}

}  // namespace surecover::reports
