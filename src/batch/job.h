// Purpose: the jobs of a batch, one per (environment, theta_max), in a fixed order, and
// the deterministic split of that list into shards.
#pragma once

#include "batch/batch_config.h"

#include <string>
#include <vector>

namespace surecover::batch {

struct Job {
  std::size_t index = 0;        // position in the batch's job list
  std::size_t environment = 0;  // index into BatchConfig::environments
  double theta_max_deg = 0.0;
};

// Environment order, then ascending theta.
std::vector<Job> enumerate_jobs(const BatchConfig& config);

struct Shard {
  int index = 1;  // K, 1-based
  int count = 1;  // N
};

// Parses "K/N" (1 <= K <= N); throws io::InputError naming --shard.
Shard parse_shard(const std::string& text);

// Job i belongs to shard (i mod N) + 1: shards partition the jobs and each gets a spread
// of cheap and expensive ones.
std::vector<Job> jobs_of_shard(const std::vector<Job>& jobs, const Shard& shard);

// "theta_1.0", "theta_0.5", "theta_2.25": the run folder of an error bound.
std::string theta_folder(double theta_max_deg);

}  // namespace surecover::batch
