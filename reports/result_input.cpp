// Purpose: reading one side of a report or diff.
#include "reports/result_input.h"

#include "batch/hashing.h"
#include "batch/job.h"
#include "io/atomic_file.h"
#include "io/input_error.h"

namespace surecover::reports {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

EnvironmentInfo environment_info(const json& env, const fs::path& manifest_file) {
  EnvironmentInfo info;
  try {
    info.name = env.at("name").get<std::string>();
    info.map = env.value("map", "");
    info.map_sha256 = env.value("map_sha256", "");
    json parameters = env;
    for (const char* key : {"name", "map", "map_sha256", "map_error", "theta_max_deg"}) parameters.erase(key);
    if (parameters.contains("other_sources")) {  // their paths may differ, their bytes matter
      json hashes = json::array();
      for (const json& s : parameters["other_sources"]) hashes.push_back(s.value("sha256", ""));
      parameters["other_sources"] = hashes;
    }
    info.parameters = parameters;
    info.parameters_sha256 = batch::sha256_hex(parameters.dump());
  } catch (const std::exception& e) {
    throw io::InputError(manifest_file.string() + ": environments: " + e.what());
  }
  return info;
}

}  // namespace

const EnvironmentInfo* ResultInput::environment(const std::string& name) const {
  for (const EnvironmentInfo& e : environments)
    if (e.name == name) return &e;
  return nullptr;
}

fs::path ResultInput::run_dir(const SummaryRow& row) const {
  return dir / "runs" / row.environment / batch::theta_folder(row.theta_max_deg);
}

ResultInput read_result_input(const fs::path& path) {
  ResultInput in;
  in.path = path;
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    in.dir = path;
    if (!fs::exists(path / "summary.csv", ec))
      throw io::InputError((path / "summary.csv").string() + ": not found: not a batch result directory");
  } else if (fs::exists(path, ec)) {
    in.bare_summary = true;
    in.dir = path.parent_path();
  } else {
    throw io::InputError(path.string() + ": no such file or directory");
  }
  in.summary = read_summary_csv(in.bare_summary ? path : path / "summary.csv");
  if (in.bare_summary) return in;

  const fs::path manifest_file = path / "manifest.json";
  if (fs::exists(manifest_file, ec)) {
    json manifest;
    try {
      manifest = json::parse(io::read_file(manifest_file));
    } catch (const io::InputError&) {
      throw;
    } catch (const std::exception& e) {
      throw io::InputError(manifest_file.string() + ": not JSON: " + e.what());
    }
    if (!manifest.is_object() || !manifest.contains("environments") || !manifest["environments"].is_array())
      throw io::InputError(manifest_file.string() + ": environments: missing: not a batch manifest");
    for (const json& env : manifest["environments"]) in.environments.push_back(environment_info(env, manifest_file));
    in.manifest = std::move(manifest);
  }
  if (fs::exists(path / "timings.csv", ec)) in.wall_s = read_wall_times(path / "timings.csv");
  return in;
}

}  // namespace surecover::reports
