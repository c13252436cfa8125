// Purpose: the sharding examples under ci/ work as documented: the Slurm array script,
// run for every task and merged, equals one unsharded run; the GitHub Actions matrix
// workflow is valid YAML whose commands exist.
#include "io/atomic_file.h"
#include "support/claimed_plan.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <filesystem>

namespace surecover {
namespace {

namespace fs = std::filesystem;

int run(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(CiExamples, SlurmArrayScriptShardsAndMergesLikeOneRun) {
  const fs::path dir = fs::temp_directory_path() / ("surecover-slurm-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "build");
  // The script runs from a repository root: give it one with our binary, configs and maps.
  fs::create_symlink(SURECOVER_BINARY, dir / "build" / "surecover");
  fs::create_directory_symlink(testing::repo_path("configs"), dir / "configs");
  fs::create_directory_symlink(testing::repo_path("maps"), dir / "maps");
  const std::string cd = "cd '" + dir.string() + "' && ";
  for (int k = 1; k <= 3; ++k) {
    ASSERT_EQ(run(cd + "CONFIG=configs/smoke.yaml RESULTS=shards SLURM_ARRAY_TASK_COUNT=3 SLURM_ARRAY_TASK_ID=" +
                  std::to_string(k) + " SLURM_CPUS_PER_TASK=1 bash '" +
                  testing::repo_path("ci/slurm/paper-array.sbatch") + "' > /dev/null 2>&1"), 0) << k;
  }
  ASSERT_EQ(run(cd + "build/surecover merge shards/shard-1 shards/shard-2 shards/shard-3 --out merged > /dev/null"), 0);
  ASSERT_EQ(run(cd + "build/surecover batch configs/smoke.yaml --out single --quiet"), 0);
  const std::string merged = io::read_file(dir / "merged" / "summary.csv");
  EXPECT_EQ(merged, io::read_file(dir / "single" / "summary.csv"));
  EXPECT_GT(std::count(merged.begin(), merged.end(), '\n'), 8);
  fs::remove_all(dir);
}

TEST(CiExamples, GithubMatrixWorkflowIsValidAndUsesRealCommands) {
  const YAML::Node wf = YAML::LoadFile(testing::repo_path("ci/github/paper-sharded.yml"));
  const YAML::Node matrix = wf["jobs"]["shard"]["strategy"]["matrix"]["shard"];
  ASSERT_TRUE(matrix.IsSequence());
  const std::size_t shards = matrix.size();
  EXPECT_EQ(shards, 4u);
  std::string commands;
  for (const char* job : {"shard", "merge"})
    for (const auto& step : wf["jobs"][job]["steps"])
      if (step["run"]) commands += step["run"].as<std::string>() + "\n";
  EXPECT_NE(commands.find("ci/setup && ci/build"), std::string::npos);
  EXPECT_NE(commands.find("build/surecover batch configs/paper.yaml --shard ${{ matrix.shard }}/" + std::to_string(shards)),
            std::string::npos);
  EXPECT_NE(commands.find("build/surecover merge"), std::string::npos);
  EXPECT_TRUE(fs::exists(testing::repo_path("configs/paper.yaml")));
  EXPECT_EQ(run(std::string(SURECOVER_BINARY) + " batch --help > /dev/null"), 0);
  EXPECT_EQ(run(std::string(SURECOVER_BINARY) + " merge --help > /dev/null"), 0);
}

}  // namespace
}  // namespace surecover
