// Purpose: job enumeration order, shards that partition the jobs, --shard parsing and the
// run folder names.
#include "batch/job.h"

#include "batch/batch_config.h"
#include "batch/batch_test_support.h"
#include "io/input_error.h"

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>
#include <utility>

namespace surecover::batch {
namespace {

using testing::repo_path;

TEST(Jobs, EnvironmentOrderThenAscendingTheta) {
  const BatchConfig c = parse_batch_config(
      "name: t\ntheta_max_deg: [3, 1, 2]\nenvironments:\n"
      "  - { name: zeta, map: z.yaml }\n"
      "  - { name: alpha, map: a.yaml, theta_max_deg: [4.5, 0.5] }\n"
      "  - { name: mid, map: m.yaml }\n",
      "/c/t.yaml");
  const std::vector<Job> jobs = enumerate_jobs(c);
  const std::vector<std::pair<std::size_t, double>> expected = {{0, 1}, {0, 2}, {0, 3}, {1, 0.5},
                                                                {1, 4.5}, {2, 1}, {2, 2}, {2, 3}};
  ASSERT_EQ(jobs.size(), expected.size());
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    EXPECT_EQ(jobs[i].index, i);
    EXPECT_EQ(jobs[i].environment, expected[i].first) << i;
    EXPECT_EQ(jobs[i].theta_max_deg, expected[i].second) << i;
  }
}

TEST(Jobs, PaperConfigHasThirtySixJobs) {
  const std::vector<Job> jobs = enumerate_jobs(read_batch_config(repo_path("configs/paper.yaml")));
  ASSERT_EQ(jobs.size(), 36u);
  EXPECT_EQ(jobs.front().environment, 0u);
  EXPECT_EQ(jobs.front().theta_max_deg, 0.5);
  EXPECT_EQ(jobs[8].theta_max_deg, 4.5);
  EXPECT_EQ(jobs[9].environment, 1u);
  EXPECT_EQ(jobs.back().environment, 3u);
  EXPECT_EQ(jobs.back().theta_max_deg, 4.5);
}

TEST(Jobs, ShardsPartitionThePaperJobs) {
  const std::vector<Job> all = enumerate_jobs(read_batch_config(repo_path("configs/paper.yaml")));
  for (int n = 1; n <= 7; ++n) {
    SCOPED_TRACE("N = " + std::to_string(n));
    std::map<std::size_t, int> owner;  // job index -> shard
    std::size_t smallest = all.size(), largest = 0;
    for (int k = 1; k <= n; ++k) {
      const std::vector<Job> part = jobs_of_shard(all, {k, n});
      smallest = std::min(smallest, part.size());
      largest = std::max(largest, part.size());
      for (std::size_t i = 0; i < part.size(); ++i) {
        const Job& j = part[i];
        ASSERT_LT(j.index, all.size());
        // The job is the one of the full list (same environment and theta), in list order.
        EXPECT_EQ(j.environment, all[j.index].environment);
        EXPECT_EQ(j.theta_max_deg, all[j.index].theta_max_deg);
        if (i > 0) {
          EXPECT_LT(part[i - 1].index, j.index);
        }
        EXPECT_TRUE(owner.emplace(j.index, k).second) << "job " << j.index << " in shards " << owner[j.index] << " and " << k;
      }
      // Deterministic: the same call gives the same jobs.
      const std::vector<Job> again = jobs_of_shard(all, {k, n});
      ASSERT_EQ(again.size(), part.size());
      for (std::size_t i = 0; i < part.size(); ++i) EXPECT_EQ(again[i].index, part[i].index);
    }
    EXPECT_EQ(owner.size(), all.size()) << "some job is in no shard";
    EXPECT_LE(largest - smallest, 1u) << "shards are unbalanced";
  }
  // One shard is everything.
  EXPECT_EQ(jobs_of_shard(all, {1, 1}).size(), all.size());
}

TEST(Jobs, ParseShard) {
  const Shard s = parse_shard("2/3");
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 3);
  const Shard one = parse_shard("1/1");
  EXPECT_EQ(one.index, 1);
  EXPECT_EQ(one.count, 1);
  const Shard last = parse_shard("7/7");
  EXPECT_EQ(last.index, 7);
}

TEST(Jobs, ParseShardRejectsBadText) {
  for (const char* text : {"0/3", "4/3", "a/b", "1/0", "2", "", "/3", "1/", "1/3x", "1.5/3", "-1/3", "1/-3", "1/3/3",
                           "1:3", "99999999999/3"}) {
    SCOPED_TRACE(text);
    try {
      parse_shard(text);
      ADD_FAILURE() << "accepted";
    } catch (const io::InputError& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind("--shard: ", 0), 0u) << m;
      EXPECT_NE(m.find("'" + std::string(text) + "'"), std::string::npos) << m;
    }
  }
}

TEST(Jobs, ThetaFolder) {
  EXPECT_EQ(theta_folder(1.0), "theta_1.0");
  EXPECT_EQ(theta_folder(0.5), "theta_0.5");
  EXPECT_EQ(theta_folder(2.25), "theta_2.25");
  EXPECT_EQ(theta_folder(4.0), "theta_4.0");
  EXPECT_EQ(theta_folder(10.0), "theta_10.0");
  EXPECT_EQ(theta_folder(0.1), "theta_0.1");
  EXPECT_EQ(theta_folder(89.5), "theta_89.5");
  // Distinct thetas get distinct folders.
  std::set<std::string> names;
  for (int i = 1; i < 900; ++i) names.insert(theta_folder(i * 0.1));
  EXPECT_EQ(names.size(), 899u);
}

}  // namespace
}  // namespace surecover::batch
