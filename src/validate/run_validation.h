// Purpose: validate saved results: load a run folder's plan.json and ccr.wkt into the
// independent simulator's terms and check every claim (positions, coverage, bounds).
#pragma once

#include "sim/plan_validator.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace surecover::validate {

// The run folders under `dir`: `dir` itself when it holds plan.json, else every
// dir/runs/<env>/theta_<v>/ with a plan.json, sorted by path. Throws io::InputError when
// there is none.
std::vector<std::filesystem::path> find_runs(const std::filesystem::path& dir);

// What a run claims: W from plan.json's environment_wkt, its steps and start, the region
// from ccr.wkt. Throws io::InputError naming the file for unreadable or malformed files.
sim::ClaimedPlan load_claimed_plan(const std::filesystem::path& run_dir);

// The same from the two files' text; `plan_origin` and `ccr_origin` name them in messages.
// Throws io::InputError for malformed text (the fuzz target's entry point).
sim::ClaimedPlan parse_claimed_plan(const std::string& plan_json, const std::string& ccr_wkt,
                                    const std::string& plan_origin, const std::string& ccr_origin);

struct RunValidation {
  std::filesystem::path dir;
  std::string map_name;
  double theta_max_deg = 0.0;
  sim::ValidationReport report;
};

RunValidation validate_run(const std::filesystem::path& run_dir, const sim::ValidationOptions& options);

// Random trials per random policy so that a run gets at least `trials` trials in all
// (the four fixed-disturbance trials included).
int random_trials_for(int trials);

// The simulator's options for at least `trials` trials in all and `points` sampled region
// points, from `seed`. Throws io::InputError "TRIALS_NAME: must be >= 4 (the
// fixed-disturbance trials)" or "POINTS_NAME: must be >= 0"; each front end names the two
// settings its own way ("--trials", "trials").
sim::ValidationOptions validation_options(int trials, int points, std::uint64_t seed, const std::string& trials_name,
                                          const std::string& points_name);

}  // namespace surecover::validate
