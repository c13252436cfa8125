// Purpose: what a finished job leaves in DIR/runs/<env>/theta_<v>/job.json, and the
// summary.csv and timings.csv built from those records (byte-identical for the same jobs,
// whatever the threads, shards or resumes).
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace surecover::batch {

inline constexpr const char* kJobFormat = "surecover-job/1";

struct JobRecord {
  std::string environment;
  std::size_t environment_index = 0;  // order in the config
  double theta_max_deg = 0.0;
  double radius = 0.0;
  std::string status;                 // "ok" or "failed"
  std::string error;                  // one line, for failed jobs
  std::string input_sha256;           // map, parameters and tool version
  double coverage_ratio = 0.0;
  double ccr_area = 0.0;
  double free_area = 0.0;
  double envelope_ratio = 0.0;
  std::size_t nodes = 0;
  std::size_t edges = 0;
  std::size_t steps = 0;
  double plan_length = 0.0;
  std::map<std::string, double> timings_s;  // planner phases, plus "wall"
};

nlohmann::ordered_json to_json(const JobRecord& record);
// Throws std::runtime_error when the JSON is not a job record.
JobRecord record_from_json(const nlohmann::json& json);

// Sorted by environment order, then theta. The header row is always written.
std::string summary_csv(std::vector<JobRecord> records);
std::string timings_csv(std::vector<JobRecord> records);

// RFC 4180 field: quoted when it holds a comma, quote or line break.
std::string csv_field(const std::string& text);

// `text` with every byte that is not part of a well-formed UTF-8 sequence replaced by
// U+FFFD: error messages echo file names and file content, and JSON needs UTF-8.
std::string valid_utf8(const std::string& text);

}  // namespace surecover::batch
