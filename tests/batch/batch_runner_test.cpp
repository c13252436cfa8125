// Purpose: run_batch and merge_results on small configs written into a temporary folder:
// the result directory's files and manifest, determinism across thread counts, failing
// environments that do not lose the others' results, and merge refusing mixed inputs.
#include "batch/batch_runner.h"

#include "batch/batch_test_support.h"
#include "batch/hashing.h"
#include "batch/job_record.h"
#include "batch/version.h"
#include "io/input_error.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace surecover::batch {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using testing::repo_path;
using testing::slurp;
using testing::TempDir;

const std::set<std::string> kRunFiles = {"plan.json", "ccr.wkt", "ccr.geojson", "envelope.wkt", "job.json"};
const std::string kSquare = repo_path("maps/small/square.yaml");
const std::string kLShape = repo_path("maps/small/l_shape.yaml");

// A config file in `dir` with one environment per (name, map) and the given thetas.
const std::string kPapersPlanner = "graph: paper\nroute: paper\n";

fs::path write_config(const TempDir& dir, const std::string& file, const std::string& name,
                      const std::vector<std::pair<std::string, std::string>>& environments,
                      const std::string& thetas = "[2.0, 4.0]", const std::string& extra = "") {
  std::string text = "name: " + name + "\ntheta_max_deg: " + thetas + "\n" + extra + "environments:\n";
  for (const auto& [env, map] : environments) text += "  - { name: " + env + ", map: \"" + map + "\" }\n";
  return dir.write(file, text);
}

BatchOptions options(const fs::path& out, int jobs) {
  BatchOptions o;
  o.out = out;
  o.jobs = jobs;
  o.progress = ProgressMode::kQuiet;
  return o;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::vector<std::string> split_csv_simple(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) out.push_back(field);
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

TEST(Hashing, Sha256KnownVectors) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

// ---------------------------------------------------------------------------------------

class BatchRunner : public ::testing::Test {
 protected:
  TempDir dir_;
};

TEST_F(BatchRunner, ResultDirectoryHasEveryFile) {
  const fs::path config = write_config(dir_, "sweep.yaml", "files", {{"square", kSquare}, {"l_shape", kLShape}});
  const fs::path out = dir_ / "out";
  const BatchOutcome o = run_batch(read_batch_config(config), options(out, 2));
  EXPECT_EQ(o.jobs, 4u);
  EXPECT_EQ(o.ran, 4u);
  EXPECT_EQ(o.skipped, 0u);
  EXPECT_EQ(o.failed, 0u);
  EXPECT_GT(o.wall_s, 0.0);

  EXPECT_EQ(dir_.entries(out), (std::set<std::string>{"runs", "summary.csv", "timings.csv", "manifest.json"}));
  EXPECT_EQ(dir_.entries(out / "runs"), (std::set<std::string>{"square", "l_shape"}));
  const std::vector<std::string> summary = lines(slurp(out / "summary.csv"));
  ASSERT_EQ(summary.size(), 5u);
  const std::vector<std::string> timings = lines(slurp(out / "timings.csv"));
  ASSERT_EQ(timings.size(), 5u);
  std::size_t row = 1;
  for (const std::string env : {"square", "l_shape"}) {
    EXPECT_EQ(dir_.entries(out / "runs" / env), (std::set<std::string>{"theta_2.0", "theta_4.0"}));
    for (const double theta : {2.0, 4.0}) {
      SCOPED_TRACE(env + " " + std::to_string(theta));
      const fs::path run = out / "runs" / env / (theta == 2.0 ? "theta_2.0" : "theta_4.0");
      EXPECT_EQ(dir_.entries(run), kRunFiles);
      const json plan = json::parse(slurp(run / "plan.json"));
      EXPECT_EQ(plan["format"], "surecover-plan/1");
      EXPECT_EQ(plan["map_name"], env);
      EXPECT_EQ(plan["theta_max_deg"].get<double>(), theta);
      EXPECT_EQ(plan["robot_radius"].get<double>(), 0.3);
      EXPECT_FALSE(plan["steps"].empty());
      EXPECT_EQ(json::parse(slurp(run / "ccr.geojson"))["type"], "FeatureCollection");
      EXPECT_EQ(slurp(run / "ccr.wkt").rfind("MULTIPOLYGON", 0), 0u);
      EXPECT_EQ(slurp(run / "envelope.wkt").rfind("MULTIPOLYGON", 0), 0u);
      const JobRecord r = record_from_json(json::parse(slurp(run / "job.json")));
      EXPECT_EQ(r.environment, env);
      EXPECT_EQ(r.theta_max_deg, theta);
      EXPECT_EQ(r.status, "ok");
      EXPECT_EQ(r.error, "");
      EXPECT_TRUE(std::regex_match(r.input_sha256, std::regex("[0-9a-f]{64}"))) << r.input_sha256;
      // The record and the summary agree with plan.json.
      EXPECT_EQ(r.coverage_ratio, plan["coverage_ratio"].get<double>());
      EXPECT_EQ(r.ccr_area, plan["ccr_area"].get<double>());
      EXPECT_EQ(r.free_area, plan["free_area"].get<double>());
      EXPECT_EQ(r.envelope_ratio, plan["envelope_area"].get<double>() / plan["free_area"].get<double>());
      EXPECT_EQ(r.plan_length, plan["plan_length"].get<double>());
      EXPECT_EQ(r.steps, plan["steps"].size());
      EXPECT_EQ(r.nodes, plan["graph"]["nodes"].get<std::size_t>());
      EXPECT_EQ(r.edges, plan["graph"]["edges"].get<std::size_t>());
      EXPECT_TRUE(r.timings_s.count("wall"));
      EXPECT_TRUE(r.timings_s.count("total"));
      const std::vector<std::string> fields = split_csv_simple(summary[row]);
      ASSERT_EQ(fields.size(), 18u) << summary[row];
      EXPECT_EQ(fields[0], env);
      EXPECT_EQ(std::stod(fields[1]), theta);
      EXPECT_EQ(fields[3], "ok");
      EXPECT_EQ(std::stod(fields[4]), r.coverage_ratio);
      EXPECT_EQ(std::stoul(fields[10]), r.steps);
      EXPECT_EQ(std::stod(fields[12]), r.lawnmower_ratio);
      EXPECT_EQ(std::stod(fields[12]), plan["lawnmower_ratio"].get<double>());
      EXPECT_EQ(fields[15], "adaptive");
      EXPECT_EQ(fields[16], "tour");
      EXPECT_EQ(fields[17], "");
      EXPECT_EQ(timings[row].rfind(fields[0] + "," + fields[1] + ",ok,", 0), 0u) << timings[row];
      ++row;
    }
  }
}

TEST_F(BatchRunner, ManifestDescribesTheRun) {
  const fs::path config = write_config(dir_, "sweep.yaml", "manifest", {{"square", kSquare}, {"l_shape", kLShape}}, "[4.0]");
  const fs::path out = dir_ / "out";
  run_batch(read_batch_config(config), options(out, 2));
  const json m = json::parse(slurp(out / "manifest.json"));
  EXPECT_EQ(m["format"], "surecover-batch/1");
  EXPECT_EQ(m["tool_version"], tool_version());
  EXPECT_FALSE(tool_version().empty());
  EXPECT_EQ(m["config"]["name"], "manifest");
  EXPECT_EQ(fs::path(m["config"]["file"].get<std::string>()), config);
  EXPECT_EQ(m["config"]["sha256"], sha256_hex(slurp(config)));
  ASSERT_EQ(m["environments"].size(), 2u);
  EXPECT_EQ(m["environments"][0]["name"], "square");
  EXPECT_EQ(m["environments"][0]["map_sha256"], sha256_hex(slurp(kSquare)));
  EXPECT_EQ(m["environments"][1]["name"], "l_shape");
  EXPECT_EQ(m["environments"][1]["map_sha256"], sha256_hex(slurp(kLShape)));
  EXPECT_EQ(m["environments"][1]["radius"], 0.3);
  EXPECT_EQ(m["environments"][1]["theta_max_deg"], json::array({4.0}));
  EXPECT_EQ(m["environments"][1]["layers"].size(), 6u);
  EXPECT_EQ(m["threads"], 2);
  char host[256] = {};
  ASSERT_EQ(::gethostname(host, sizeof host - 1), 0);
  EXPECT_EQ(m["host"], std::string(host));
  // The allocator settings the timings were taken with (SURECOVER_HUGE_PAGES=1 adds one).
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  EXPECT_EQ(m["glibc_tunables"], tunables != nullptr ? json(tunables) : json(nullptr));
  const std::regex utc("\\d{4}-\\d\\d-\\d\\dT\\d\\d:\\d\\d:\\d\\dZ");
  const std::string started = m["started_at"].get<std::string>();
  const std::string finished = m["finished_at"].get<std::string>();
  EXPECT_TRUE(std::regex_match(started, utc)) << started;
  EXPECT_TRUE(std::regex_match(finished, utc)) << finished;
  EXPECT_LE(started, finished);
  EXPECT_EQ(m["shard"], "1/1");
  EXPECT_EQ(m["jobs"]["total"], 2);
  EXPECT_EQ(m["jobs"]["ran"], 2);
  EXPECT_EQ(m["jobs"]["failed"], 0);
}

// Every file of two result directories is the same, except timings.csv and manifest.json,
// and the "timings_s" objects of plan.json and job.json.
void expect_same_results(const fs::path& a, const fs::path& b) {
  const auto ta = testing::tree(a);
  const auto tb = testing::tree(b);
  std::vector<std::string> names_a, names_b;
  for (const auto& [k, v] : ta) names_a.push_back(k);
  for (const auto& [k, v] : tb) names_b.push_back(k);
  ASSERT_EQ(names_a, names_b);
  for (const auto& [name, content] : ta) {
    SCOPED_TRACE(name);
    if (name == "timings.csv" || name == "manifest.json") continue;
    const fs::path file = fs::path(name).filename();
    if (file == "plan.json" || file == "job.json")
      EXPECT_TRUE(testing::without_timings(content) == testing::without_timings(tb.at(name))) << "differs";
    else
      EXPECT_TRUE(content == tb.at(name)) << "differs";
  }
}

TEST_F(BatchRunner, ResultsDoNotDependOnTheThreadCount) {
  const fs::path config = write_config(dir_, "sweep.yaml", "threads", {{"square", kSquare}, {"l_shape", kLShape}});
  const BatchConfig c = read_batch_config(config);
  run_batch(c, options(dir_ / "one", 1));
  run_batch(c, options(dir_ / "two", 2));
  EXPECT_EQ(slurp(dir_ / "one/summary.csv"), slurp(dir_ / "two/summary.csv"));
  expect_same_results(dir_ / "one", dir_ / "two");
  // One job on two threads: the planner itself runs on two threads.
  const fs::path single = write_config(dir_, "single.yaml", "threads", {{"square", kSquare}}, "[2.0]");
  run_batch(read_batch_config(single), options(dir_ / "single", 2));
  const fs::path run = "runs/square/theta_2.0";
  for (const std::string f : {"ccr.wkt", "ccr.geojson", "envelope.wkt"})
    EXPECT_TRUE(slurp(dir_ / "single" / run / f) == slurp(dir_ / "one" / run / f)) << f;
  EXPECT_TRUE(testing::without_timings(slurp(dir_ / "single" / run / "plan.json")) ==
              testing::without_timings(slurp(dir_ / "one" / run / "plan.json")));
  EXPECT_TRUE(testing::without_timings(slurp(dir_ / "single" / run / "job.json")) ==
              testing::without_timings(slurp(dir_ / "one" / run / "job.json")));
}

TEST_F(BatchRunner, FailingEnvironmentsAreRecordedAndTheOthersComplete) {
  const std::string invalid = repo_path("maps/invalid/self_intersecting.yaml");
  const std::string missing = (dir_ / "no_such_map.yaml").string();
  const std::string narrow = repo_path("maps/small/too_narrow.yaml");
  const fs::path config = write_config(
      dir_, "sweep.yaml", "failing",
      {{"invalid", invalid}, {"square", kSquare}, {"missing", missing}, {"narrow", narrow}}, "[2.0, 4.0]");
  const fs::path out = dir_ / "out";
  const BatchOutcome o = run_batch(read_batch_config(config), options(out, 2));
  EXPECT_EQ(o.jobs, 8u);
  EXPECT_EQ(o.ran, 8u);
  EXPECT_EQ(o.failed, 6u);
  const std::vector<std::string> summary = lines(slurp(out / "summary.csv"));
  ASSERT_EQ(summary.size(), 9u);
  const std::vector<std::pair<std::string, std::string>> failing = {{"invalid", invalid}, {"missing", missing}, {"narrow", narrow}};
  const std::vector<std::size_t> failing_rows = {1, 2, 5, 6, 7, 8};
  for (std::size_t k = 0; k < failing_rows.size(); ++k) {
    const auto& [env, map] = failing[k / 2];
    const std::string& line = summary[failing_rows[k]];
    SCOPED_TRACE(line);
    EXPECT_EQ(line.rfind(env + "," + (k % 2 ? "4" : "2") + ",0.3,failed,,,,,,,,,", 0), 0u);
    EXPECT_NE(line.find(map), std::string::npos) << "error does not name " << map;
    const fs::path run = out / "runs" / env / (k % 2 ? "theta_4.0" : "theta_2.0");
    const JobRecord r = record_from_json(json::parse(slurp(run / "job.json")));
    EXPECT_EQ(r.status, "failed");
    EXPECT_EQ(r.error.find('\n'), std::string::npos);
    EXPECT_EQ(r.error.rfind(map, 0), 0u) << r.error;
    EXPECT_FALSE(fs::exists(run / "plan.json"));
  }
  EXPECT_NE(summary[5].find("cannot read"), std::string::npos) << summary[5];
  EXPECT_NE(summary[7].find("empty"), std::string::npos) << summary[7];
  // The good environment's results are complete.
  for (const std::size_t row : {3, 4}) EXPECT_EQ(summary[row].rfind("square,", 0), 0u) << summary[row];
  EXPECT_NE(summary[3].find(",ok,"), std::string::npos) << summary[3];
  EXPECT_NE(summary[4].find(",ok,"), std::string::npos) << summary[4];
  for (const char* theta : {"theta_2.0", "theta_4.0"}) EXPECT_EQ(dir_.entries(out / "runs/square" / theta), kRunFiles);
  const json m = json::parse(slurp(out / "manifest.json"));
  EXPECT_EQ(m["jobs"]["failed"], 6);
  EXPECT_EQ(m["environments"][2]["map_sha256"], "");
  EXPECT_NE(m["environments"][2]["map_error"].get<std::string>().find(missing), std::string::npos);
}

TEST_F(BatchRunner, ErrorsThatAreNotValidUtf8StillGiveARecord) {
  // A map path with a byte that is not UTF-8 ends up in the error message and job.json.
  const std::string bad = (dir_ / "caf\xe9.yaml").string();
  const fs::path config = write_config(dir_, "sweep.yaml", "utf8", {{"latin1", bad}, {"square", kSquare}}, "[4.0]");
  const fs::path out = dir_ / "out";
  BatchOutcome o;
  ASSERT_NO_THROW(o = run_batch(read_batch_config(config), options(out, 2)));
  EXPECT_EQ(o.failed, 1u);
  const JobRecord r = record_from_json(json::parse(slurp(out / "runs/latin1/theta_4.0/job.json")));
  EXPECT_EQ(r.status, "failed");
  EXPECT_NE(r.error.find("cannot read"), std::string::npos) << r.error;
  EXPECT_NO_THROW(json::parse(slurp(out / "manifest.json")));
  EXPECT_EQ(dir_.entries(out / "runs/square/theta_4.0"), kRunFiles);
}

TEST_F(BatchRunner, UnwritableResultDirectoryIsAnInputError) {
  dir_.write("file", "x");
  const fs::path config = write_config(dir_, "sweep.yaml", "unwritable", {{"square", kSquare}}, "[4.0]");
  try {
    run_batch(read_batch_config(config), options(dir_ / "file/out", 1));
    FAIL() << "no error";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find((dir_ / "file/out").string()), std::string::npos) << e.what();
  }
}

TEST_F(BatchRunner, ShardsMergeIntoTheUnshardedResult) {
  // The paper's planner: quick, and what is tested is which jobs a shard runs and the merge.
  const fs::path config =
      write_config(dir_, "sweep.yaml", "shards", {{"square", kSquare}, {"l_shape", kLShape}}, "[3.0, 4.0]", kPapersPlanner);
  const BatchConfig c = read_batch_config(config);
  run_batch(c, options(dir_ / "whole", 2));
  std::vector<fs::path> shards;
  std::size_t total = 0;
  for (int k = 1; k <= 3; ++k) {
    BatchOptions o = options(dir_ / ("shard" + std::to_string(k)), 2);
    o.shard = Shard{k, 3};
    total += run_batch(c, o).jobs;
    shards.push_back(o.out);
  }
  EXPECT_EQ(total, 4u);
  const BatchOutcome merged = merge_results(shards, dir_ / "merged");
  EXPECT_EQ(merged.jobs, 4u);
  EXPECT_EQ(merged.failed, 0u);
  EXPECT_EQ(slurp(dir_ / "merged/summary.csv"), slurp(dir_ / "whole/summary.csv"));
  expect_same_results(dir_ / "whole", dir_ / "merged");
  const json m = json::parse(slurp(dir_ / "merged/manifest.json"));
  EXPECT_EQ(m["shard"], "merged");
  EXPECT_EQ(m["merged_from"].size(), 3u);
  // Shards given in another order merge to the same.
  merge_results({shards[2], shards[0], shards[1]}, dir_ / "merged2");
  EXPECT_EQ(slurp(dir_ / "merged2/summary.csv"), slurp(dir_ / "whole/summary.csv"));
}

TEST_F(BatchRunner, MergeCountsMissingJobsAndTakesOnlyEachShardsOwn) {
  const fs::path config =
      write_config(dir_, "sweep.yaml", "partial", {{"square", kSquare}, {"l_shape", kLShape}}, "[3.5, 4.0]", kPapersPlanner);
  const BatchConfig c = read_batch_config(config);
  std::vector<fs::path> shards;
  for (int k = 1; k <= 3; ++k) {
    BatchOptions o = options(dir_ / ("shard" + std::to_string(k)), 2);
    o.shard = Shard{k, 3};
    run_batch(c, o);
    shards.push_back(o.out);
  }
  // Shards 1 and 2 only: jobs 0 and 3, and 1; job 2 is missing.
  BatchOutcome m = merge_results({shards[0], shards[1]}, dir_ / "partial");
  EXPECT_EQ(m.jobs, 4u);
  EXPECT_EQ(m.ran, 3u);
  EXPECT_EQ(m.missing, 1u);
  EXPECT_EQ(lines(slurp(dir_ / "partial/summary.csv")).size(), 4u);
  EXPECT_EQ(json::parse(slurp(dir_ / "partial/manifest.json"))["jobs"]["missing"], 1);
  // A directory reused for another shard still holds the first shard's run folders: merge
  // takes only the jobs of the shard its manifest names.
  BatchOptions reused = options(dir_ / "shard1", 2);
  reused.shard = Shard{2, 3};
  run_batch(c, reused);  // shard1/ now says 2/3 but also holds the runs of jobs 0 and 3
  EXPECT_EQ(testing::run_folders(dir_ / "shard1").size(), 3u);
  BatchOptions redo = options(dir_ / "shard2", 2);
  redo.shard = Shard{1, 3};
  run_batch(c, redo);  // and shard2/ now holds shard 1 (plus job 1 of before)
  m = merge_results({shards[0], shards[1], shards[2]}, dir_ / "merged");
  EXPECT_EQ(m.ran, 4u);
  EXPECT_EQ(m.missing, 0u);
  run_batch(c, options(dir_ / "whole", 2));
  EXPECT_EQ(slurp(dir_ / "merged/summary.csv"), slurp(dir_ / "whole/summary.csv"));
}

TEST_F(BatchRunner, ShardsRunFromOtherFoldersMerge) {
  // The config names its map relative to itself; one shard reads it by absolute path, the
  // other by a path relative to the working directory: the manifests' map paths differ.
  fs::create_directories(dir_ / "maps");
  fs::copy_file(kSquare, dir_ / "maps/square.yaml");
  const fs::path config = write_config(dir_, "sweep.yaml", "paths", {{"square", "maps/square.yaml"}}, "[3.5, 4.0]");
  BatchOptions first = options(dir_ / "shard1", 1);
  first.shard = Shard{1, 2};
  run_batch(read_batch_config(config), first);
  const fs::path cwd = fs::current_path();
  fs::current_path(dir_.path());
  BatchOptions second = options(dir_ / "shard2", 1);
  second.shard = Shard{2, 2};
  try {
    run_batch(read_batch_config("sweep.yaml"), second);
  } catch (...) {
    fs::current_path(cwd);
    throw;
  }
  fs::current_path(cwd);
  EXPECT_NE(json::parse(slurp(dir_ / "shard1/manifest.json"))["environments"][0]["map"],
            json::parse(slurp(dir_ / "shard2/manifest.json"))["environments"][0]["map"]);
  const BatchOutcome m = merge_results({dir_ / "shard1", dir_ / "shard2"}, dir_ / "merged");
  EXPECT_EQ(m.ran, 2u);
  EXPECT_EQ(m.missing, 0u);
}

TEST_F(BatchRunner, MergeRefusesMixedOrForeignDirectories) {
  const fs::path a = write_config(dir_, "a.yaml", "a", {{"square", kSquare}}, "[4.0]");
  const fs::path b = write_config(dir_, "b.yaml", "b", {{"square", kSquare}}, "[3.5]");
  run_batch(read_batch_config(a), options(dir_ / "ra", 1));
  run_batch(read_batch_config(b), options(dir_ / "rb", 1));
  const auto expect_refused = [&](const std::vector<fs::path>& dirs, const std::string& word) {
    try {
      merge_results(dirs, dir_ / "merged");
      ADD_FAILURE() << "merged";
    } catch (const io::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    }
  };
  expect_refused({dir_ / "ra", dir_ / "rb"}, (dir_ / "rb").string());
  expect_refused({dir_ / "ra", dir_ / "ra"}, "two shards");
  fs::create_directories(dir_ / "empty");
  expect_refused({dir_ / "ra", dir_ / "empty"}, (dir_ / "empty").string());
  dir_.write("empty/manifest.json", "{\"format\": \"something else\"}");
  expect_refused({dir_ / "empty"}, "manifest");
  dir_.write("empty/manifest.json", "not json");
  expect_refused({dir_ / "empty"}, "manifest");
  expect_refused({}, "merge");
}

}  // namespace
}  // namespace surecover::batch
