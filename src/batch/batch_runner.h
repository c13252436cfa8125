// Purpose: `surecover batch`: plan every job of a config (or of one shard of it) on a pool
// of threads and leave a result directory:
//   DIR/runs/<env>/theta_<v>/{plan.json, ccr.wkt, ccr.geojson, envelope.wkt, job.json}
//   DIR/summary.csv, DIR/timings.csv, DIR/manifest.json
// Each run folder appears whole or not at all (written under a temporary name, renamed).
#pragma once

#include "batch/batch_config.h"
#include "batch/job.h"
#include "batch/job_record.h"
#include "batch/progress.h"

#include <filesystem>
#include <optional>

namespace surecover::batch {

struct BatchOptions {
  std::filesystem::path out;   // result directory
  int jobs = 1;                // worker threads (>= 1); results do not depend on it
  std::optional<Shard> shard;  // run only this shard's jobs
  bool resume = false;         // keep finished runs whose inputs hash the same
  ProgressMode progress = ProgressMode::kAuto;
  // With a value: run each plan in the independent simulator (trials, points, seed of the
  // request) and record the result in job.json and summary.csv. Runs kept by --resume are
  // validated too when their record lacks this request.
  std::optional<JobValidation> validate;
};

struct BatchOutcome {
  std::size_t jobs = 0;     // jobs of this run (the shard's, if sharded)
  std::size_t ran = 0;
  std::size_t skipped = 0;  // up to date (resume)
  std::size_t failed = 0;
  std::size_t missing = 0;  // merge: jobs of the config found in none of the shards
  std::size_t violated = 0;  // validated runs with at least one violation
  double wall_s = 0.0;
};

// Throws io::InputError when the result directory cannot be created or written. A job
// that fails (bad map, empty C, ...) is recorded with its error; the others go on.
BatchOutcome run_batch(const BatchConfig& config, const BatchOptions& options);

// `surecover merge`: combines shard result directories of one config into `out`, which
// then equals the result directory of one unsharded run (summary.csv byte for byte) when
// the shards hold every job (else `missing` counts the absent ones). Only the jobs of the
// shard named in each directory's manifest are taken. Throws io::InputError, before
// writing anything, when a directory is not a batch result or the configs, maps or tool
// versions differ.
BatchOutcome merge_results(const std::vector<std::filesystem::path>& shards,
                           const std::filesystem::path& out);

// The figure settings a result directory's manifest.json records (those of its config;
// a merged directory keeps its shards'), or the defaults when it records none. Throws
// io::InputError naming the manifest when it is unreadable or malformed.
FigureSettings figure_settings_of(const std::filesystem::path& dir);

// The same for the animation settings (output.animations): off when none are recorded.
AnimationSettings animation_settings_of(const std::filesystem::path& dir);

// Whether the report writes the runs' step viewers (output.viewers): true unless the
// manifest (if any) says false.
bool viewers_setting_of(const std::filesystem::path& dir);

}  // namespace surecover::batch
