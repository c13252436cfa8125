// Purpose: `surecover plan` end to end, run as a subprocess: a good map writes the four
// output files and exits 0; every bad input exits 2 with one line on stderr naming the
// culprit and leaves no output behind; results on two small maps match tests/golden/.
#include "batch/batch_test_support.h"
#include "batch/hashing.h"
#include "batch/version.h"
#include "io/temp_dir.h"
#include "io/wkt.h"
#include "support/claimed_plan.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace surecover {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using testing::repo_path;
using testing::TempDir;

const std::set<std::string> kOutputs = {"plan.json", "ccr.wkt", "ccr.geojson", "envelope.wkt"};

using testing::line_count;
using testing::Outcome;

// Runs build/surecover with `args`, capturing stdout and stderr in files of `scratch`.
Outcome run_surecover(const std::vector<std::string>& args, const TempDir& scratch) {
  return testing::run_surecover(args, scratch.path());
}

// Exit 2, exactly one line on stderr, containing every one of `words`, nothing on stdout.
void expect_bad_input(const Outcome& r, const std::vector<std::string>& words) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(line_count(r.err), 1u) << "stderr: " << r.err;
  EXPECT_TRUE(!r.err.empty() && r.err.back() == '\n') << r.err;
  for (const std::string& w : words) EXPECT_NE(r.err.find(w), std::string::npos) << "'" << w << "' not in: " << r.err;
  EXPECT_TRUE(r.out.empty()) << "stdout: " << r.out;
}

// ---------------------------------------------------------------------------------------
// Successful runs, shared by the tests below (each map is planned once).

class PlanCommand : public ::testing::Test {
 protected:
  struct Planned {
    Outcome run;
    fs::path dir;
  };
  static void SetUpTestSuite() { scratch_ = std::make_unique<TempDir>(); }
  static void TearDownTestSuite() {
    runs_.clear();
    scratch_.reset();
  }
  // `surecover plan MAP --theta-max 1 --threads 2 --out DIR`, run once per map.
  static const Planned& planned(const std::string& map) {
    auto it = runs_.find(map);
    if (it == runs_.end()) {
      const fs::path dir = *scratch_ / ("out_" + std::to_string(runs_.size()));
      Outcome r = run_surecover({"plan", repo_path(map), "--theta-max", "1", "--threads", "2", "--out", dir.string()}, *scratch_);
      it = runs_.emplace(map, Planned{r, dir}).first;
    }
    return it->second;
  }

  TempDir dir_;  // per test

 private:
  static inline std::unique_ptr<TempDir> scratch_;
  static inline std::map<std::string, Planned> runs_;
};

TEST_F(PlanCommand, SquareWritesTheFourFilesAndExitsZero) {
  const Planned& p = planned("maps/small/square.yaml");
  ASSERT_EQ(p.run.exit_code, 0) << p.run.err;
  EXPECT_TRUE(p.run.err.empty()) << p.run.err;
  EXPECT_EQ(line_count(p.run.out), 1u) << p.run.out;
  EXPECT_EQ(p.run.out.rfind("square theta_max 1 deg: coverage ", 0), 0u) << p.run.out;
  EXPECT_NE(p.run.out.find("-> " + p.dir.string()), std::string::npos) << p.run.out;
  EXPECT_EQ(dir_.entries(p.dir), kOutputs);  // and no temporary left
  const json plan = json::parse(testing::slurp(p.dir / "plan.json"));
  EXPECT_EQ(plan["format"], "surecover-plan/1");
  EXPECT_EQ(plan["map_name"], "square");
  EXPECT_EQ(plan["theta_max_deg"].get<double>(), 1.0);
  EXPECT_EQ(plan["robot_radius"].get<double>(), 0.3);
  const MultiPolygon ccr = io::multipolygon_from_wkt(testing::slurp(p.dir / "ccr.wkt"));
  EXPECT_NEAR(area(ccr), plan["ccr_area"].get<double>(), 1e-9 * plan["ccr_area"].get<double>());
  const MultiPolygon envelope = io::multipolygon_from_wkt(testing::slurp(p.dir / "envelope.wkt"));
  EXPECT_NEAR(area(envelope), plan["envelope_area"].get<double>(), 1e-9 * plan["envelope_area"].get<double>());
  EXPECT_EQ(json::parse(testing::slurp(p.dir / "ccr.geojson"))["type"], "FeatureCollection");
}

// ---------------------------------------------------------------------------------------
// Golden results (tests/golden/README.md). SURECOVER_UPDATE_GOLDEN=1 rewrites them.

json golden_summary(const std::string& map, const json& plan) {
  json g;
  g["what"] = "Golden result of surecover plan on " + map +
              " at 1 degree: exact counts, floats within relative_tolerance. Regenerate with "
              "SURECOVER_UPDATE_GOLDEN=1 build/tests/cli/cli_test --gtest_filter='PlanCommand.Golden*' "
              "(tests/golden/README.md).";
  g["map"] = map;
  g["command"] = "surecover plan " + map + " --theta-max 1 --threads 2 --out DIR";
  g["exact"] = {{"format", plan["format"]},
                {"robot_radius", plan["robot_radius"]},
                {"theta_max_deg", plan["theta_max_deg"]},
                {"steps", plan["steps"].size()},
                {"graph_nodes", plan["graph"]["nodes"]},
                {"graph_edges", plan["graph"]["edges"]},
                {"graph_builder", plan["graph"]["builder"]},
                {"router", plan["route"]["router"]}};
  g["relative_tolerance"] = 1e-9;
  g["approx"] = {{"ccr_area", plan["ccr_area"]},
                 {"free_area", plan["free_area"]},
                 {"coverage_ratio", plan["coverage_ratio"]},
                 {"envelope_area", plan["envelope_area"]},
                 {"start_x", plan["start"][0]},
                 {"start_y", plan["start"][1]},
                 {"plan_length", plan["plan_length"]}};
  return g;
}

void check_golden(const std::string& map, const std::string& golden_name, const fs::path& out_dir) {
  const json plan = json::parse(testing::slurp(out_dir / "plan.json"));
  const json actual = golden_summary(map, plan);
  const std::string golden_path = repo_path("tests/golden/" + golden_name);
  const char* update = std::getenv("SURECOVER_UPDATE_GOLDEN");
  if (update && std::string(update) == "1") {
    std::ofstream(golden_path) << actual.dump(2) << "\n";
    GTEST_SKIP() << "rewrote " << golden_path;
  }
  const std::string text = testing::slurp(golden_path);
  ASSERT_FALSE(text.empty()) << golden_path << " is missing: run with SURECOVER_UPDATE_GOLDEN=1";
  const json golden = json::parse(text);
  EXPECT_EQ(golden["map"], map);
  ASSERT_TRUE(golden["exact"].is_object());
  for (const auto& [key, value] : golden["exact"].items()) EXPECT_EQ(actual["exact"][key], value) << key;
  const double tolerance = golden["relative_tolerance"].get<double>();
  EXPECT_LE(tolerance, 1e-9);
  ASSERT_TRUE(golden["approx"].is_object());
  for (const auto& [key, value] : golden["approx"].items()) {
    const double expected = value.get<double>();
    const double got = actual["approx"][key].get<double>();
    EXPECT_LE(std::abs(got - expected), tolerance * std::max(std::abs(expected), 1.0))
        << key << ": got " << got << ", golden " << expected;
  }
  // The summary's own consistency.
  EXPECT_EQ(plan["coverage_ratio"].get<double>(), plan["ccr_area"].get<double>() / plan["free_area"].get<double>());
}

TEST_F(PlanCommand, GoldenSquareAtOneDegree) {
  const Planned& p = planned("maps/small/square.yaml");
  ASSERT_EQ(p.run.exit_code, 0) << p.run.err;
  check_golden("maps/small/square.yaml", "plan_square_1deg.json", p.dir);
}

TEST_F(PlanCommand, GoldenLShapeAtOneDegree) {
  const Planned& p = planned("maps/small/l_shape.yaml");
  ASSERT_EQ(p.run.exit_code, 0) << p.run.err;
  check_golden("maps/small/l_shape.yaml", "plan_l_shape_1deg.json", p.dir);
}

// The paper's literal variant is the fidelity baseline: its plans stay byte-identical to the
// planner's before the pipeline of stages (tests/golden/reference_plans.json).
TEST(PlanCommandReference, ReferencePlansAreByteIdenticalToThePapersImplementation) {
  const json recorded = json::parse(testing::slurp(repo_path("tests/golden/reference_plans.json")));
  ASSERT_EQ(recorded["plans"].size(), 5u);
  for (const json& r : recorded["plans"]) {
    const std::string map = r["map"].get<std::string>();
    const std::string theta = r["theta_max_deg"].get<std::string>();
    SCOPED_TRACE(map + " at " + theta);
    TempDir dir;
    const Outcome run = testing::run_surecover(
        {"plan", repo_path(map), "--theta-max", theta, "--reference", "--threads", "2", "--out", (dir / "out").string()}, dir.path());
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const std::string text = testing::slurp(dir / "out" / "plan.json");
    const std::size_t from = text.find("\n \"steps\": [");
    ASSERT_NE(from, std::string::npos);
    const std::size_t to = text.find("\n ],", from);
    ASSERT_NE(to, std::string::npos);
    EXPECT_EQ(batch::sha256_hex(text.substr(from, to - from)), r["steps"].get<std::string>());
    EXPECT_EQ(batch::sha256_hex(testing::slurp(dir / "out" / "ccr.wkt")), r["ccr_wkt"].get<std::string>());
    const json plan = json::parse(text);
    EXPECT_EQ(plan["graph"]["builder"], "paper");
    EXPECT_EQ(plan["route"]["router"], "paper");
  }
}

// ---------------------------------------------------------------------------------------
// Known start near the boundary of C: accepted and snapped onto it.

TEST_F(PlanCommand, StartWithinATenthOfAMicrometreOfTheBoundaryIsSnapped) {
  for (const char* start : {"1.8,0.30000005", "1.8,0.29999995"}) {
    SCOPED_TRACE(start);
    const fs::path out = dir_ / ("out_" + std::string(start));
    const Outcome r = run_surecover({"plan", repo_path("maps/small/square.yaml"), "--theta-max", "1", "--threads", "2",
                                 "--start", start, "--out", out.string()}, dir_);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json plan = json::parse(testing::slurp(out / "plan.json"));
    EXPECT_NEAR(plan["start"][0].get<double>(), 1.8, 1e-12);
    EXPECT_NEAR(plan["start"][1].get<double>(), 0.3, 1e-12);
    EXPECT_FALSE(plan["steps"].empty());
  }
}

// ---------------------------------------------------------------------------------------
// Bad inputs: exit 2, one line, no output directory.

class PlanCommandBadInput : public ::testing::Test {
 protected:
  // Runs plan with `args` (the output directory is appended) and checks the failure.
  void expect_rejected(std::vector<std::string> args, const std::vector<std::string>& words) {
    args.insert(args.begin(), "plan");
    args.push_back("--out");
    args.push_back(out_.string());
    const Outcome r = run_surecover(args, dir_);
    expect_bad_input(r, words);
    EXPECT_FALSE(fs::exists(out_)) << "output directory created on failure";
  }
  std::string square() const { return repo_path("maps/small/square.yaml"); }

  TempDir dir_;
  fs::path out_ = dir_ / "out";
};

TEST_F(PlanCommandBadInput, MissingMapFile) {
  const std::string missing = (dir_ / "no_such_map.yaml").string();
  expect_rejected({missing, "--theta-max", "1"}, {"surecover plan: error: " + missing + ": cannot read"});
}

TEST_F(PlanCommandBadInput, InvalidMap) {
  const std::string map = repo_path("maps/invalid/self_intersecting.yaml");
  expect_rejected({map, "--theta-max", "1"}, {"surecover plan: error: " + map + ":8:3: outer: "});
}

TEST_F(PlanCommandBadInput, EveryInvalidMap) {
  for (const auto& e : fs::directory_iterator(repo_path("maps/invalid"))) {
    SCOPED_TRACE(e.path().string());
    expect_rejected({e.path().string(), "--theta-max", "1"}, {"surecover plan: error: " + e.path().string() + ":"});
  }
}

TEST_F(PlanCommandBadInput, MapWithEmptyConfigurationSpace) {
  // 0.5 m wide, robot diameter 0.6 m: C is empty, and the message says why.
  const std::string map = repo_path("maps/small/too_narrow.yaml");
  expect_rejected({map, "--theta-max", "1"},
                  {"surecover plan: error: " + map + ": ", "narrower than the robot", "--radius 0.3 m"});
}

TEST_F(PlanCommandBadInput, ThetaMaxOutOfRange) {
  for (const char* theta : {"0", "90", "-1", "90.5", "nan", "inf"}) {
    SCOPED_TRACE(theta);
    expect_rejected({square(), "--theta-max", theta}, {"--theta-max"});
  }
}

TEST_F(PlanCommandBadInput, ThetaMaxNotANumber) {
  expect_rejected({square(), "--theta-max", "one"}, {"--theta-max"});
}

TEST_F(PlanCommandBadInput, StartOffTheBoundary) {
  expect_rejected({square(), "--theta-max", "1", "--start", "100,100"}, {square() + ": ", "start"});
  expect_rejected({square(), "--theta-max", "1", "--start", "2,2"}, {square() + ": ", "start"});
}

TEST_F(PlanCommandBadInput, StartNotAPoint) {
  for (const char* start : {"garbage", "1", "1,2,3", "1;2", "1,", ",2", "nan,1", "1,2x"}) {
    SCOPED_TRACE(start);
    expect_rejected({square(), "--theta-max", "1", "--start", start}, {"--start", start});
  }
}

TEST_F(PlanCommandBadInput, BadRadiusAndLayers) {
  expect_rejected({square(), "--theta-max", "1", "--radius", "0"}, {"--radius"});
  expect_rejected({square(), "--theta-max", "1", "--radius", "-0.3"}, {"--radius"});
  expect_rejected({square(), "--theta-max", "1", "--layer", "0.5"}, {"--layer"});
  expect_rejected({square(), "--theta-max", "1", "--layer", "0.5:0.1:3"}, {"--layer"});
}

TEST_F(PlanCommandBadInput, MissingOrUnknownArguments) {
  expect_bad_input(run_surecover({"plan", square(), "--theta-max", "1"}, dir_), {"--out"});
  expect_bad_input(run_surecover({"plan", square(), "--out", out_.string()}, dir_), {"--theta-max"});
  expect_bad_input(run_surecover({"plan", "--theta-max", "1", "--out", out_.string()}, dir_), {"map"});
  expect_bad_input(run_surecover({"plan", square(), "--theta-max", "1", "--out", out_.string(), "--bogus"}, dir_),
                   {"--bogus"});
  expect_bad_input(run_surecover({}, dir_), {"subcommand"});
  expect_bad_input(run_surecover({"frobnicate"}, dir_), {"frobnicate"});
  EXPECT_FALSE(fs::exists(out_));
}

TEST_F(PlanCommandBadInput, UnwritableOutputDirectory) {
  const fs::path file = dir_.write("regular_file", "keep");
  const fs::path out = file / "out";
  const Outcome r = run_surecover({"plan", square(), "--theta-max", "1", "--out", out.string()}, dir_);
  expect_bad_input(r, {out.string() + ": ", "not a directory"});
  EXPECT_EQ(testing::slurp(file), "keep");
  // --out naming the regular file itself.
  expect_bad_input(run_surecover({"plan", square(), "--theta-max", "1", "--out", file.string()}, dir_),
                   {file.string() + ": "});
  expect_bad_input(run_surecover({"plan", square(), "--theta-max", "1", "--out", ""}, dir_), {"--out"});
  EXPECT_EQ(testing::slurp(file), "keep");
}

TEST_F(PlanCommandBadInput, FailureLeavesAnExistingOutputUntouched) {
  fs::create_directory(out_);
  dir_.write("out/plan.json", "old");
  const Outcome r = run_surecover({"plan", repo_path("maps/invalid/two_points.yaml"), "--theta-max", "1", "--out",
                               out_.string()}, dir_);
  expect_bad_input(r, {repo_path("maps/invalid/two_points.yaml") + ":"});
  EXPECT_EQ(dir_.entries(out_), std::set<std::string>{"plan.json"});
  EXPECT_EQ(testing::slurp(out_ / "plan.json"), "old");
}

TEST(PlanCommandHelp, HelpExitsZero) {
  TempDir dir;
  const Outcome r = run_surecover({"plan", "--help"}, dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("--theta-max"), std::string::npos) << r.out;
}

// `surecover --version` and `surecover version`: one line, "surecover MAJOR.MINOR.PATCH"
// then the build's git description in parentheses when it differs, exit 0.
TEST(VersionCommand, FlagAndSubcommandPrintTheVersion) {
  TempDir dir;
  const std::string package = batch::package_version();
  EXPECT_TRUE(std::regex_match(package, std::regex("[0-9]+\\.[0-9]+\\.[0-9]+"))) << package;
  const std::string build = batch::tool_version();
  const std::string expected = "surecover " + package + (build == package ? "" : " (" + build + ")") + "\n";
  for (const std::vector<std::string>& args : {std::vector<std::string>{"--version"}, std::vector<std::string>{"version"}}) {
    const Outcome r = run_surecover(args, dir);
    EXPECT_EQ(r.exit_code, 0) << args[0] << ": " << r.err;
    EXPECT_EQ(r.out, expected) << args[0];
    EXPECT_TRUE(r.err.empty()) << args[0] << ": " << r.err;
  }
  // Arguments after the subcommand are refused like anywhere else.
  const Outcome extra = run_surecover({"version", "extra"}, dir);
  EXPECT_EQ(extra.exit_code, 2) << extra.out;
  EXPECT_EQ(line_count(extra.err), 1u) << extra.err;
}

}  // namespace
}  // namespace surecover
