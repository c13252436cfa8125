// Purpose: the batch runner: job inputs and hashes, the worker pool, run folders, resume,
// summary/timings/manifest, and merging shards.
#include "batch/batch_runner.h"

#include "batch/hashing.h"
#include "batch/job_record.h"
#include "batch/version.h"
#include "validate/run_validation.h"
#include "io/atomic_file.h"
#include "io/input_error.h"
#include "io/map_reader.h"
#include "io/number_format.h"
#include "io/plan_writer.h"
#include "planner/plan/planner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <mutex>
#include <numbers>
#include <set>
#include <sys/resource.h>
#include <thread>
#include <unistd.h>

namespace surecover::batch {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;
constexpr const char* kManifestFormat = "surecover-batch/1";
// What a successful run folder holds besides job.json (io::write_plan_outputs).
constexpr const char* kRunOutputs[] = {"plan.json", "ccr.wkt", "ccr.geojson", "envelope.wkt"};

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buffer;
}

std::string host_name() {
  char buffer[256] = {};
  if (::gethostname(buffer, sizeof buffer - 1) != 0) return "unknown";
  return buffer;
}

// glibc's allocator settings this process runs with (GLIBC_TUNABLES; null when unset):
// they move the timings (huge pages: docs/PERFORMANCE.md), never the results.
json glibc_tunables() {
  const char* value = std::getenv("GLIBC_TUNABLES");
  return value != nullptr ? json(value) : json(nullptr);
}

double peak_rss_mb() {
  rusage usage{};
  ::getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

// An environment's map, read once: parsed (or the error it gave) and its content hash.
struct LoadedMap {
  std::optional<io::MapFile> map;
  std::string error;
  std::string sha256;  // of the map file's bytes
  // Every further file the map was read from (a ROS map's image), with its SHA-256.
  std::vector<std::pair<std::string, std::string>> other_sources;
};

LoadedMap load_map(const EnvironmentSpec& spec) {
  LoadedMap loaded;
  try {
    loaded.sha256 = sha256_hex(io::read_file(spec.map));
    // Checked when the config was read.
    const io::MapReadOptions options = io::map_read_options(spec.grid, spec.radius);
    io::ImportedMap imported = io::import_map(spec.map, options);
    for (const fs::path& source : imported.sources) {
      std::error_code ec;
      if (fs::equivalent(source, spec.map, ec)) continue;
      loaded.other_sources.emplace_back(source.filename().string(), sha256_hex(io::read_file(source)));
    }
    loaded.map = std::move(imported.map);
  } catch (const std::exception& e) {
    loaded.error = e.what();
  }
  return loaded;
}

PlannerOptions planner_options(const EnvironmentSpec& spec, const LoadedMap& map, double theta_deg) {
  PlannerOptions o;
  o.robot_radius = spec.radius;
  o.theta_max = theta_deg * std::numbers::pi / 180.0;
  o.graph.layers = spec.layers;
  o.graph.kind = spec.graph;
  o.graph.adaptive.node_budget = spec.node_budget;
  o.graph.adaptive.max_edges = spec.max_edges;
  o.route = spec.route;
  o.start = spec.start ? spec.start : (map.map ? map.map->start : std::nullopt);
  return o;
}

// Everything a job's result depends on, hashed: tool version, map bytes, parameters.
std::string input_hash(const EnvironmentSpec& spec, const LoadedMap& map, double theta_deg) {
  const PlannerOptions o = planner_options(spec, map, theta_deg);
  // The map's name is in plan.json; it is the file's stem when the map does not name itself.
  // Built piecewise: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string.
  std::string text = kJobFormat;
  const auto line = [&text](const char* key, const std::string& value) {
    text += '\n';
    text += key;
    text += ' ';
    text += value;
  };
  line("version", tool_version());
  line("map", map.sha256);
  for (const auto& [file, sha] : map.other_sources) line("source", file + " " + sha);
  line("map_name", map.map ? map.map->name : std::string());
  // Grid import settings change W; they are hashed only when given, so that hashes of
  // polygon maps stay as they were.
  if (spec.grid.cell_size) line("cell_size", io::format_double(*spec.grid.cell_size));
  if (spec.grid.simplify) line("simplify", io::format_double(*spec.grid.simplify));
  if (spec.grid.component != "largest") line("component", spec.grid.component);
  line("radius", io::format_double(o.robot_radius));
  line("theta_deg", io::format_double(theta_deg));
  line("min_gain", io::format_double(o.min_gain));
  line("coverage_grid", io::format_double(o.coverage_grid));
  line("points", std::to_string(o.points_per_circle) + " " + std::to_string(o.envelope_points_per_circle));
  text += "\nlayers";
  for (const Layer& l : o.graph.layers) {
    text += ' ';
    text += io::format_double(l.length);
    text += ':';
    text += io::format_double(l.max_offset);
  }
  if (o.start) line("start", io::format_double(o.start->x()) + "," + io::format_double(o.start->y()));
  line("graph", graph_kind_name(o.graph.kind) + " " + io::format_double(o.graph.adaptive.node_budget) + " " +
                    std::to_string(o.graph.adaptive.max_edges));
  line("route", router_name(o.route.router) + " " + io::format_double(o.route.coverage_tolerance) + " " +
                    (o.route.max_length ? io::format_double(*o.route.max_length) : "-") + " " +
                    (o.route.coverage_target ? io::format_double(*o.route.coverage_target) : "-"));
  return sha256_hex(text);
}

// JSON text of a record or manifest. Strings that are not UTF-8 (paths from the command
// line or the config) get U+FFFD instead of making nlohmann throw.
std::string json_text(const json& j) {
  return j.dump(1, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

fs::path run_dir(const fs::path& out, const std::string& env, double theta) {
  return out / "runs" / env / theta_folder(theta);
}

std::optional<JobRecord> read_record(const fs::path& dir) {
  std::error_code ec;
  if (!fs::exists(dir / "job.json", ec)) return std::nullopt;
  try {
    return record_from_json(nlohmann::json::parse(io::read_file(dir / "job.json")));
  } catch (const std::exception&) {
    return std::nullopt;  // unreadable: treated as missing, the job runs again
  }
}

// Replaces `final_dir` by the completed `temp_dir` (both in the same folder).
void publish(const fs::path& temp_dir, const fs::path& final_dir) {
  std::error_code ec;
  fs::remove_all(final_dir, ec);
  fs::rename(temp_dir, final_dir, ec);
  if (ec) throw io::InputError(final_dir.string() + ": cannot move the run into place: " + ec.message());
}

fs::path temporary_dir(const fs::path& final_dir) {
  static std::atomic<unsigned> counter{0};
  return final_dir.parent_path() /
         ("." + final_dir.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
          std::to_string(counter++));
}

// Removes run folders that a killed batch left half-written, and the temporaries of the
// top-level files (".summary.csv.tmp.PID.N" from io::write_file_atomically), of the
// figures and of the files written into run folders after planning (viewer, animation).
void remove_stale_temporaries(const fs::path& out) {
  std::error_code ec;
  // io::write_file_atomically's temporaries (".NAME.tmp.PID.N") of the tables, manifest,
  // report (index.html, ompl.log) and, in figures/, of the figures.
  const auto remove_file_temporaries = [&ec](const fs::path& dir) {
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      const std::string name = entry.path().filename().string();
      if (name.size() > 1 && name[0] == '.' && name.find(".tmp.") != std::string::npos && entry.is_regular_file(ec))
        fs::remove(entry.path(), ec);
    }
  };
  remove_file_temporaries(out);
  if (fs::is_directory(out / "figures", ec)) remove_file_temporaries(out / "figures");
  const fs::path runs = out / "runs";
  if (!fs::is_directory(runs, ec)) return;
  for (const auto& env : fs::directory_iterator(runs, ec)) {
    if (!env.is_directory()) continue;
    for (const auto& entry : fs::directory_iterator(env.path(), ec)) {
      const std::string name = entry.path().filename().string();
      if (name.rfind(".theta_", 0) == 0 && name.find(".tmp-") != std::string::npos) fs::remove_all(entry.path(), ec);
      // ... and in finished run folders, those of the step viewer and the animation.
      else if (name.rfind("theta_", 0) == 0 && entry.is_directory(ec)) remove_file_temporaries(entry.path());
    }
  }
}

// Runs the independent simulator on a run folder's plan.
JobValidation validate_folder(const fs::path& dir, const JobValidation& request) {
  sim::ValidationOptions options;
  options.random_trials = validate::random_trials_for(request.trials);
  options.region_points = request.points;
  options.seed = request.seed;
  const validate::RunValidation v = validate::validate_run(dir, options);
  JobValidation out = request;
  out.trials_run = v.report.trials;
  out.steps_simulated = v.report.steps_simulated;
  out.violations = v.report.violation_count;
  out.worst_position_error = v.report.worst_position_error;
  out.coverage_margin = -v.report.worst_coverage_gap;
  return out;
}

// A run's files could not be written (disk full, unwritable folder): fatal for the batch,
// unlike a job's own failure, which is recorded.
struct OutputError : io::InputError {
  using io::InputError::InputError;
};

JobRecord run_job(const BatchConfig& config, const Job& job, const LoadedMap& map,
                  const std::string& hash, const fs::path& out, int planner_threads,
                  const std::optional<JobValidation>& validation) {
  const EnvironmentSpec& spec = config.environments[job.environment];
  JobRecord r;
  r.environment = spec.name;
  r.environment_index = job.environment;
  r.theta_max_deg = job.theta_max_deg;
  r.radius = spec.radius;
  r.input_sha256 = hash;
  const auto t0 = std::chrono::steady_clock::now();
  const fs::path final_dir = run_dir(out, spec.name, job.theta_max_deg);
  std::error_code ec;
  fs::create_directories(final_dir.parent_path(), ec);
  if (ec) throw io::InputError(final_dir.parent_path().string() + ": cannot create: " + ec.message());
  const fs::path temp = temporary_dir(final_dir);
  fs::create_directories(temp, ec);
  if (ec) throw io::InputError(temp.string() + ": cannot create: " + ec.message());
  try {
    if (!map.map) throw io::InputError(map.error);
    PlannerOptions options = planner_options(spec, map, job.theta_max_deg);
    options.threads = planner_threads;
    PlanResult result;
    try {
      result = plan_coverage(map.map->environment, options);
    } catch (const GeometryError& e) {
      throw io::InputError(spec.map.string() + ": " + e.what());
    }
    try {
      io::write_plan_outputs(temp, map.map->name, map.map->environment, options, result);
    } catch (const io::InputError& e) {
      throw OutputError(e.what());
    }
    r.status = "ok";
    r.coverage_ratio = result.coverage_ratio;
    r.ccr_area = result.ccr_area;
    r.free_area = result.free_area;
    r.envelope_ratio = result.envelope_area / result.free_area;
    r.nodes = result.nodes;
    r.edges = result.edges;
    r.steps = result.steps.size();
    r.plan_length = result.plan_length;
    r.lawnmower_ratio = result.lawnmower_ratio;
    r.length_to_90 = result.length_to_90;
    r.length_to_99 = result.length_to_99;
    r.graph = graph_kind_name(result.graph);
    r.route = router_name(result.router);
    r.timings_s = result.timings_s;
    if (validation) {
      const auto tv = std::chrono::steady_clock::now();
      r.validation = validate_folder(temp, *validation);
      r.timings_s["validation"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - tv).count();
    }
  } catch (const OutputError&) {
    fs::remove_all(temp, ec);
    throw;  // the disk, not the job, failed: stop the batch, keep the earlier run folder
  } catch (const std::exception& e) {
    r.status = "failed";
    r.error = valid_utf8(io::one_line(e.what()));
  }
  r.timings_s["wall"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  try {
    io::write_file_atomically(temp / "job.json", json_text(to_json(r)));
  } catch (...) {
    fs::remove_all(temp, ec);
    throw;
  }
  publish(temp, final_dir);
  return r;
}

json environment_json(const EnvironmentSpec& spec, const LoadedMap& map) {
  json layers = json::array();
  for (const Layer& l : spec.layers) layers.push_back(json::array({l.length, l.max_offset}));
  json env = {{"name", spec.name}, {"map", spec.map.string()}, {"map_sha256", map.sha256},
              {"radius", spec.radius}, {"layers", layers}, {"theta_max_deg", spec.theta_max_deg}};
  if (spec.start) env["start"] = json::array({spec.start->x(), spec.start->y()});
  // The planner's stages: a change here is a change of parameters for merge and diff.
  env["graph"] = {{"builder", graph_kind_name(spec.graph)}, {"node_budget", spec.node_budget}, {"max_edges", spec.max_edges}};
  const auto optional_number = [](const std::optional<double>& v) { return v ? json(*v) : json(nullptr); };
  env["route"] = {{"router", router_name(spec.route.router)},
                  {"coverage_tolerance", spec.route.coverage_tolerance},
                  {"max_length", optional_number(spec.route.max_length)},
                  {"coverage_target", optional_number(spec.route.coverage_target)}};
  if (!map.other_sources.empty()) {
    json sources = json::array();
    for (const auto& [file, sha] : map.other_sources) sources.push_back({{"file", file}, {"sha256", sha}});
    env["other_sources"] = sources;
  }
  if (spec.grid.cell_size) env["cell_size"] = *spec.grid.cell_size;
  if (spec.grid.simplify) env["simplify"] = *spec.grid.simplify;
  if (spec.grid.component != "largest") env["component"] = spec.grid.component;
  if (!map.error.empty()) env["map_error"] = map.error;
  return env;
}

json figures_json(const FigureSettings& f) {
  return {{"enabled", f.enabled}, {"formats", f.formats}, {"backend", f.backend}, {"width", f.width_px},
          {"dpi", f.dpi},         {"runs", f.run_figures}, {"envelope", f.envelope}, {"path", f.path}};
}

json animations_json(const AnimationSettings& a) {
  return {{"enabled", a.enabled}, {"format", a.format}, {"fps", a.fps}, {"duration", a.duration_s}, {"width", a.width_px}};
}

void write_tables(const fs::path& out, const std::vector<JobRecord>& records) {
  io::write_file_atomically(out / "summary.csv", summary_csv(records));
  io::write_file_atomically(out / "timings.csv", timings_csv(records));
}

// Two manifests' environments describe the same jobs: names, map contents and parameters
// agree. Map paths may differ (shards run from other folders or machines).
bool same_environments(const json& a, const json& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    json x = a[i], y = b[i];
    for (const char* local : {"map", "map_error"}) {
      x.erase(local);
      y.erase(local);
    }
    if (x != y) return false;
  }
  return true;
}

void make_output_dir(const fs::path& out) {
  std::error_code ec;
  fs::create_directories(out / "runs", ec);
  if (ec) throw io::InputError(out.string() + ": cannot create the result directory: " + ec.message());
  // Fail now, not after hours of planning, if it cannot be written.
  io::write_file_atomically(out / ".writable", "");
  fs::remove(out / ".writable", ec);
}

}  // namespace

BatchOutcome run_batch(const BatchConfig& config, const BatchOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string started = utc_now();
  make_output_dir(options.out);
  remove_stale_temporaries(options.out);

  std::vector<LoadedMap> maps;
  for (const EnvironmentSpec& spec : config.environments) maps.push_back(load_map(spec));
  const std::vector<Job> all = enumerate_jobs(config);
  const std::vector<Job> jobs = options.shard ? jobs_of_shard(all, *options.shard) : all;

  BatchOutcome outcome;
  outcome.jobs = jobs.size();
  std::vector<std::optional<JobRecord>> records(jobs.size());
  std::vector<std::string> hashes(jobs.size());
  std::vector<std::size_t> pending;
  std::vector<bool> validate_only(jobs.size(), false);  // kept by --resume, validated now
  Progress progress(options.progress, jobs.size());
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const EnvironmentSpec& spec = config.environments[jobs[i].environment];
    hashes[i] = input_hash(spec, maps[jobs[i].environment], jobs[i].theta_max_deg);
    if (options.resume) {
      const fs::path dir = run_dir(options.out, spec.name, jobs[i].theta_max_deg);
      std::optional<JobRecord> old = read_record(dir);
      std::error_code ec;
      const bool complete = std::all_of(std::begin(kRunOutputs), std::end(kRunOutputs),
                                        [&](const char* f) { return fs::is_regular_file(dir / f, ec); });
      if (old && old->status == "ok" && old->input_sha256 == hashes[i] && complete) {
        if (old->environment_index != jobs[i].environment) {  // the config was reordered
          old->environment_index = jobs[i].environment;
          io::write_file_atomically(dir / "job.json", json_text(to_json(*old)));
        }
        const bool needs_validation =
            options.validate && (!old->validation || !old->validation->same_request(*options.validate));
        records[i] = std::move(old);
        ++outcome.skipped;
        if (needs_validation) {
          validate_only[i] = true;
          pending.push_back(i);
        } else {
          progress.finished(*records[i], true);
        }
        continue;
      }
    }
    pending.push_back(i);
  }

  const int jobs_threads = std::max(1, options.jobs);
  const int workers = std::max(1, std::min<int>(jobs_threads, static_cast<int>(pending.size())));
  const int planner_threads = std::max(1, jobs_threads / workers);
  std::atomic<std::size_t> next{0};
  std::mutex error_mutex;
  // An output error stops the batch. Anything else escaping a job (it should not) is kept
  // too: an exception leaving a worker thread would terminate the process.
  std::exception_ptr fatal;
  const auto worker = [&] {
    for (std::size_t k = next++; k < pending.size(); k = next++) {
      {
        const std::lock_guard lock(error_mutex);
        if (fatal) return;
      }
      const std::size_t i = pending[k];
      try {
        if (validate_only[i]) {
          JobRecord r = *records[i];
          const fs::path dir = run_dir(options.out, r.environment, r.theta_max_deg);
          r.validation = validate_folder(dir, *options.validate);
          io::write_file_atomically(dir / "job.json", json_text(to_json(r)));
          records[i] = std::move(r);
        } else {
          records[i] = run_job(config, jobs[i], maps[jobs[i].environment], hashes[i], options.out,
                               planner_threads, options.validate);
        }
        progress.finished(*records[i], false);
      } catch (...) {
        const std::lock_guard lock(error_mutex);
        if (!fatal) fatal = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < workers; ++w) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  progress.done();
  if (fatal) std::rethrow_exception(fatal);

  std::vector<JobRecord> done;
  for (auto& r : records) {
    if (!r) continue;
    if (r->status != "ok") ++outcome.failed;
    if (r->validation && r->validation->violations > 0) ++outcome.violated;
    done.push_back(std::move(*r));
  }
  outcome.ran = static_cast<std::size_t>(
      std::count_if(pending.begin(), pending.end(), [&](std::size_t i) { return !validate_only[i]; }));
  write_tables(options.out, done);
  outcome.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  json environments = json::array();
  for (std::size_t e = 0; e < config.environments.size(); ++e)
    environments.push_back(environment_json(config.environments[e], maps[e]));
  const json manifest = {
      {"format", kManifestFormat},
      {"tool_version", tool_version()},
      {"config", {{"name", config.name}, {"file", config.file.string()},
                  {"sha256", config.sha256.empty() ? sha256_hex(io::read_file(config.file)) : config.sha256}}},
      {"environments", environments},
      {"shard", options.shard ? std::to_string(options.shard->index) + "/" + std::to_string(options.shard->count) : "1/1"},
      {"jobs", {{"total", all.size()}, {"this_run", outcome.jobs}, {"ran", outcome.ran},
                {"skipped", outcome.skipped}, {"failed", outcome.failed}}},
      {"started_at", started},
      {"finished_at", utc_now()},
      {"wall_s", outcome.wall_s},
      {"host", host_name()},
      {"threads", jobs_threads},
      {"peak_rss_mb", peak_rss_mb()},
      {"glibc_tunables", glibc_tunables()},
      {"figures", figures_json(config.figures)},
      {"animations", animations_json(config.animations)},
      {"viewers", config.viewers},
  };
  io::write_file_atomically(options.out / "manifest.json", json_text(manifest));
  return outcome;
}

BatchOutcome merge_results(const std::vector<fs::path>& shards, const fs::path& out) {
  const auto t0 = std::chrono::steady_clock::now();
  if (shards.empty()) throw io::InputError("merge: no shard directories given");
  // Every manifest is read and checked before anything is written.
  std::vector<json> manifests;
  for (const fs::path& dir : shards) {
    const fs::path file = dir / "manifest.json";
    json manifest;
    try {
      manifest = json::parse(io::read_file(file));
    } catch (const io::InputError&) {
      throw;
    } catch (const std::exception& e) {
      throw io::InputError(file.string() + ": not a batch manifest: " + e.what());
    }
    if (!manifest.is_object() || !manifest.contains("format") || manifest["format"] != kManifestFormat ||
        !manifest.contains("environments") || !manifest["environments"].is_array() || !manifest.contains("config"))
      throw io::InputError(file.string() + ": not a " + kManifestFormat + " manifest");
    if (!manifests.empty()) {
      const json& first = manifests.front();
      if (manifest["config"].value("sha256", "") != first["config"].value("sha256", "") ||
          !same_environments(manifest["environments"], first["environments"]))
        throw io::InputError(dir.string() + ": comes from a different config or maps than " + shards.front().string());
      if (manifest.value("tool_version", "") != first.value("tool_version", ""))
        throw io::InputError(dir.string() + ": made by surecover " + manifest.value("tool_version", "?") + ", " +
                             shards.front().string() + " by " + first.value("tool_version", "?"));
    }
    manifests.push_back(std::move(manifest));
  }
  make_output_dir(out);
  remove_stale_temporaries(out);

  // The config's jobs, in order, from the (common) environments of the manifests.
  struct MergeJob {
    std::size_t environment;
    std::string name;
    double theta;
  };
  std::vector<MergeJob> all;
  try {
    const json& envs = manifests.front()["environments"];
    for (std::size_t e = 0; e < envs.size(); ++e)
      for (const auto& theta : envs[e].at("theta_max_deg")) all.push_back({e, envs[e].at("name").get<std::string>(), theta.get<double>()});
  } catch (const std::exception& e) {
    throw io::InputError((shards.front() / "manifest.json").string() + ": environments: " + e.what());
  }

  std::vector<JobRecord> records;
  std::vector<bool> seen(all.size(), false);
  BatchOutcome outcome;
  std::vector<std::string> sources;
  for (std::size_t s = 0; s < shards.size(); ++s) {
    const fs::path& dir = shards[s];
    // Only the jobs of the shard the directory says it holds: a folder reused for another
    // shard, or an older config, may hold runs of other jobs.
    Shard shard;
    const std::string shard_text = manifests[s].value("shard", "1/1");
    if (shard_text != "merged") {
      try {
        shard = parse_shard(shard_text);
      } catch (const io::InputError&) {
        throw io::InputError((dir / "manifest.json").string() + ": shard: expected K/N, got '" + shard_text + "'");
      }
    }
    sources.push_back(dir.string());
    for (std::size_t i = 0; i < all.size(); ++i) {
      if (static_cast<int>(i % static_cast<std::size_t>(shard.count)) != shard.index - 1) continue;
      const fs::path run = dir / "runs" / all[i].name / theta_folder(all[i].theta);
      std::optional<JobRecord> r = read_record(run);
      if (!r || r->environment != all[i].name || r->theta_max_deg != all[i].theta) continue;  // not run
      if (seen[i]) throw io::InputError(run.string() + ": the same job is in two shards");
      seen[i] = true;
      r->environment_index = all[i].environment;
      std::error_code ec;
      const fs::path final_dir = run_dir(out, all[i].name, all[i].theta);
      fs::create_directories(final_dir.parent_path(), ec);
      if (ec) throw io::InputError(final_dir.parent_path().string() + ": cannot create: " + ec.message());
      const fs::path temp = temporary_dir(final_dir);
      fs::copy(run, temp, fs::copy_options::recursive, ec);
      if (ec) throw io::InputError(temp.string() + ": cannot copy the run: " + ec.message());
      publish(temp, final_dir);
      if (r->status != "ok") ++outcome.failed;
      records.push_back(std::move(*r));
    }
  }
  outcome.jobs = all.size();
  outcome.ran = records.size();
  outcome.missing = all.size() - records.size();
  write_tables(out, records);
  outcome.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  json manifest = manifests.front();
  manifest["shard"] = "merged";
  manifest["merged_from"] = sources;
  manifest["jobs"] = {{"total", all.size()}, {"this_run", records.size()}, {"failed", outcome.failed},
                      {"missing", outcome.missing}};
  manifest["finished_at"] = utc_now();
  io::write_file_atomically(out / "manifest.json", json_text(manifest));
  return outcome;
}

FigureSettings figure_settings_of(const fs::path& dir) {
  FigureSettings f;
  try {
    const json manifest = json::parse(io::read_file(dir / "manifest.json"));
    if (!manifest.contains("figures")) return f;
    const json& j = manifest.at("figures");
    f.enabled = j.at("enabled").get<bool>();
    f.formats = j.at("formats").get<std::vector<std::string>>();
    f.backend = j.at("backend").get<std::string>();
    f.width_px = j.at("width").get<int>();
    f.dpi = j.at("dpi").get<double>();
    f.run_figures = j.at("runs").get<bool>();
    f.envelope = j.at("envelope").get<bool>();
    f.path = j.at("path").get<bool>();
  } catch (const io::InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw io::InputError((dir / "manifest.json").string() + ": figures: " + e.what());
  }
  return f;
}

bool viewers_setting_of(const fs::path& dir) {
  std::error_code ec;
  if (!fs::exists(dir / "manifest.json", ec)) return true;
  try {
    const json manifest = json::parse(io::read_file(dir / "manifest.json"));
    return !manifest.contains("viewers") || manifest.at("viewers").get<bool>();
  } catch (const io::InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw io::InputError((dir / "manifest.json").string() + ": viewers: " + e.what());
  }
}

AnimationSettings animation_settings_of(const fs::path& dir) {
  AnimationSettings a;
  try {
    const json manifest = json::parse(io::read_file(dir / "manifest.json"));
    if (!manifest.contains("animations")) return a;
    const json& j = manifest.at("animations");
    a.enabled = j.at("enabled").get<bool>();
    a.format = j.at("format").get<std::string>();
    a.fps = j.at("fps").get<int>();
    a.duration_s = j.at("duration").get<double>();
    a.width_px = j.at("width").get<int>();
  } catch (const io::InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw io::InputError((dir / "manifest.json").string() + ": animations: " + e.what());
  }
  return a;
}

}  // namespace surecover::batch
