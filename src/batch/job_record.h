// Purpose: what a finished job leaves in DIR/runs/<env>/theta_<v>/job.json, and the
// summary.csv and timings.csv built from those records (byte-identical for the same jobs,
// whatever the threads, shards or resumes).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace surecover::batch {

inline constexpr const char* kJobFormat = "surecover-job/1";

// What `batch --validate` found when the independent simulator ran the plan.
struct JobValidation {
  int trials = 0;            // trials requested per run
  int points = 0;            // region points sampled
  std::uint64_t seed = 1;
  int trials_run = 0;
  long steps_simulated = 0;
  int violations = 0;
  double worst_position_error = 0.0;  // metres
  double coverage_margin = 0.0;       // metres: rho minus the largest point-to-path distance
  bool same_request(const JobValidation& o) const {
    return trials == o.trials && points == o.points && seed == o.seed;
  }
};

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
  double lawnmower_ratio = 0.0;       // plan_length / (ccr_area / 2 rho)
  double length_to_90 = 0.0;          // metres until 90 % of the final CCR is covered
  double length_to_99 = 0.0;
  std::string graph;                  // the graph builder used: "paper" or "adaptive"
  std::string route;                  // the router used: "paper" or "tour"
  std::map<std::string, double> timings_s;  // planner phases, plus "wall"
  std::optional<JobValidation> validation;  // with batch --validate
};

nlohmann::ordered_json to_json(const JobRecord& record);
// Throws std::runtime_error when the JSON is not a job record.
JobRecord record_from_json(const nlohmann::json& json);

// Sorted by environment order, then theta. The header row is always written; when any
// record was validated, the columns validation_trials, validation_points and violations
// follow `error`.
std::string summary_csv(std::vector<JobRecord> records);
std::string timings_csv(std::vector<JobRecord> records);

// RFC 4180 field: quoted when it holds a comma, quote or line break.
std::string csv_field(const std::string& text);

// `text` with every byte that is not part of a well-formed UTF-8 sequence replaced by
// U+FFFD: error messages echo file names and file content, and JSON needs UTF-8.
std::string valid_utf8(const std::string& text);

}  // namespace surecover::batch
