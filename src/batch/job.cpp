// Purpose: job enumeration, sharding and run folder names.
#include "batch/job.h"

#include "io/input_error.h"
#include "io/number_format.h"

#include <cmath>
#include <sstream>

namespace surecover::batch {

std::vector<Job> enumerate_jobs(const BatchConfig& config) {
  std::vector<Job> jobs;
  for (std::size_t e = 0; e < config.environments.size(); ++e)
    for (const double theta : config.environments[e].theta_max_deg)
      jobs.push_back({jobs.size(), e, theta});
  return jobs;
}

Shard parse_shard(const std::string& text) {
  std::istringstream in(text);
  Shard s;
  char slash = 0;
  if (!(in >> s.index >> slash >> s.count) || slash != '/' || !(in >> std::ws).eof() ||
      s.count < 1 || s.index < 1 || s.index > s.count)
    throw io::InputError("--shard: expected K/N with 1 <= K <= N, got '" + text + "'");
  return s;
}

std::vector<Job> jobs_of_shard(const std::vector<Job>& jobs, const Shard& shard) {
  std::vector<Job> out;
  for (const Job& j : jobs)
    if (static_cast<int>(j.index % static_cast<std::size_t>(shard.count)) == shard.index - 1) out.push_back(j);
  return out;
}

std::string theta_folder(double theta_max_deg) {
  std::string v = io::format_double(theta_max_deg);
  if (v.find_first_of(".e") == std::string::npos) v += ".0";
  return "theta_" + v;
}

}  // namespace surecover::batch
