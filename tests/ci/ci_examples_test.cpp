// Purpose: the examples under ci/ work as documented: the Slurm array script, run for
// every task and merged, equals one unsharded run; the GitHub Actions workflows (matrix,
// nightly) are valid YAML whose commands exist.
#include "io/atomic_file.h"
#include "reports/csv_table.h"
#include "support/claimed_plan.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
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
  // Only the tables are compared: the figures and reports of merged and unsharded runs
  // have tests of their own (tests/batch/batch_command_test.cpp).
  ASSERT_EQ(run(cd + "build/surecover merge shards/shard-1 shards/shard-2 shards/shard-3 --out merged --no-figures "
                     "--no-report > /dev/null"),
            0);
  ASSERT_EQ(run(cd + "build/surecover batch configs/smoke.yaml --out single --quiet --no-figures --no-report"), 0);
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

TEST(CiExamples, NightlyWorkflowRunsThePaperBatchAndDiffsAgainstTheBaseline) {
  const YAML::Node wf = YAML::LoadFile(testing::repo_path("ci/github/nightly.yml"));
  // Nightly cron (five fields) and the manual trigger.
  const YAML::Node on = wf["on"];
  ASSERT_TRUE(on.IsMap());
  ASSERT_TRUE(on["schedule"].IsSequence());
  const std::string cron = on["schedule"][0]["cron"].as<std::string>();
  EXPECT_EQ(std::count(cron.begin(), cron.end(), ' '), 4) << cron;
  EXPECT_TRUE(on["workflow_dispatch"]);
  std::string commands;
  std::vector<std::string> artifacts;
  for (const auto& step : wf["jobs"]["paper"]["steps"]) {
    if (step["run"]) commands += step["run"].as<std::string>() + "\n";
    if (step["uses"] && step["uses"].as<std::string>().rfind("actions/upload-artifact", 0) == 0)
      artifacts.push_back(step["with"]["path"].as<std::string>());
  }
  EXPECT_NE(commands.find("ci/setup && ci/build"), std::string::npos);
  EXPECT_NE(commands.find("build/surecover batch configs/paper.yaml --out out/paper"), std::string::npos);
  const std::string diff = "build/surecover diff reports/baselines/summary.csv out/paper --markdown out/diff.md";
  EXPECT_NE(commands.find(diff), std::string::npos);
  EXPECT_NE(commands.find("--html out/diff.html --length-tolerance 0.1;"), std::string::npos);  // short plans stay short
  EXPECT_NE(commands.find("cat out/diff.md >> \"$GITHUB_STEP_SUMMARY\""), std::string::npos);
  EXPECT_NE(commands.find("exit $status"), std::string::npos);  // a regression fails the job
  EXPECT_NE(std::find(artifacts.begin(), artifacts.end(), "out/paper"), artifacts.end());
  EXPECT_NE(std::find(artifacts.begin(), artifacts.end(), "out/paper/index.html"), artifacts.end());
  // The fidelity runs: the paper's graph and router, against their own baseline, strictly.
  EXPECT_NE(commands.find("build/surecover batch configs/paper-reference.yaml --out out/paper-reference"),
            std::string::npos);
  EXPECT_NE(commands.find("build/surecover diff reports/baselines/paper-reference.csv out/paper-reference --tolerance 1e-6"),
            std::string::npos);
  EXPECT_NE(std::find(artifacts.begin(), artifacts.end(), "out/paper-reference"), artifacts.end());
  // The real maps, against theirs.
  EXPECT_NE(commands.find("build/surecover batch configs/real-maps.yaml --out out/real-maps"), std::string::npos);
  EXPECT_NE(commands.find("build/surecover diff reports/baselines/real-maps.csv out/real-maps --markdown out/diff-real-maps.md "
                          "--html out/diff-real-maps.html --length-tolerance 0.1;"),
            std::string::npos);
  EXPECT_NE(std::find(artifacts.begin(), artifacts.end(), "out/real-maps"), artifacts.end());
  // The held-out maps, against theirs.
  EXPECT_NE(commands.find("build/surecover batch configs/held-out.yaml --out out/held-out"), std::string::npos);
  EXPECT_NE(commands.find("build/surecover diff reports/baselines/held-out.csv out/held-out --markdown out/diff-held-out.md "
                          "--html out/diff-held-out.html --length-tolerance 0.1;"),
            std::string::npos);
  EXPECT_NE(std::find(artifacts.begin(), artifacts.end(), "out/held-out"), artifacts.end());
  EXPECT_TRUE(fs::exists(testing::repo_path("ci/setup")));
  EXPECT_TRUE(fs::exists(testing::repo_path("configs/paper.yaml")));
  EXPECT_TRUE(fs::exists(testing::repo_path("configs/paper-reference.yaml")));
  EXPECT_TRUE(fs::exists(testing::repo_path("configs/real-maps.yaml")));
  EXPECT_TRUE(fs::exists(testing::repo_path("configs/held-out.yaml")));
  // Each committed baseline reads, compares equal to itself, and was made by the planner its
  // config names (the graph and route columns of every run).
  const struct {
    const char* file;
    const char* graph;  // the graph and route columns of each row
    const char* route;
    std::size_t runs;
  } baselines[] = {{"reports/baselines/summary.csv", "adaptive", "tour", 36},
                   {"reports/baselines/paper-reference.csv", "paper", "paper", 36},
                   {"reports/baselines/real-maps.csv", "adaptive", "tour", 24},
                   {"reports/baselines/held-out.csv", "adaptive", "tour", 10}};
  for (const auto& b : baselines) {
    SCOPED_TRACE(b.file);
    const std::string baseline = testing::repo_path(b.file);
    const fs::path md = fs::temp_directory_path() / ("surecover-nightly-" + std::to_string(::getpid()) + ".md");
    EXPECT_EQ(run(std::string(SURECOVER_BINARY) + " diff '" + baseline + "' '" + baseline + "' --quiet --markdown '" +
                  md.string() + "'"), 0);
    EXPECT_NE(io::read_file(md).find("**OK: no changes (" + std::to_string(b.runs) + " runs matched)**"), std::string::npos);
    fs::remove(md);
    const std::vector<reports::CsvRow> rows = reports::parse_csv(io::read_file(baseline), baseline);
    ASSERT_EQ(rows.size(), b.runs + 1);  // the header and one row per run
    const auto column = [&](const std::string& name) {
      const auto& header = rows.front().fields;
      return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
    };
    const std::size_t graph = column("graph"), route = column("route");
    ASSERT_LT(graph, rows.front().fields.size());
    ASSERT_LT(route, rows.front().fields.size());
    for (std::size_t i = 1; i < rows.size(); ++i) {
      SCOPED_TRACE("line " + std::to_string(rows[i].line));
      ASSERT_EQ(rows[i].fields.size(), rows.front().fields.size());
      EXPECT_EQ(rows[i].fields[graph], b.graph);
      EXPECT_EQ(rows[i].fields[route], b.route);
    }
  }
}

}  // namespace
}  // namespace surecover
