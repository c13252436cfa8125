// Purpose: one side of a report or diff, read back from disk: a batch result directory
// (summary.csv, manifest.json, timings.csv, run folders, figures) or a bare summary.csv.
#pragma once

#include "reports/summary_table.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace surecover::reports {

// What the manifest says of one environment: its map's content hash and a hash of the
// planner parameters (radius, layers, start, grid settings, other map sources' hashes;
// not the map's path nor the theta list), so two results can tell a changed map from a
// changed planner.
struct EnvironmentInfo {
  std::string name;
  std::string map;              // path as the manifest records it
  std::string map_sha256;
  std::string parameters_sha256;
  nlohmann::json parameters;    // what parameters_sha256 covers
};

struct ResultInput {
  std::filesystem::path path;   // as given: a directory or a summary.csv
  std::filesystem::path dir;    // the result directory; for a bare summary.csv its folder
  bool bare_summary = false;    // only summary.csv: no manifest, runs or timings
  SummaryTable summary;
  std::optional<nlohmann::json> manifest;
  std::vector<EnvironmentInfo> environments;                // manifest order
  std::map<std::pair<std::string, double>, double> wall_s;  // timings.csv, when present

  const EnvironmentInfo* environment(const std::string& name) const;
  // DIR/runs/<env>/theta_<v> of a row (whether or not it exists).
  std::filesystem::path run_dir(const SummaryRow& row) const;
};

// Reads a result directory (summary.csv required; manifest.json read when present) or a
// file (taken as a bare summary.csv). Throws io::InputError naming the file that is missing
// or malformed.
ResultInput read_result_input(const std::filesystem::path& path);

}  // namespace surecover::reports
