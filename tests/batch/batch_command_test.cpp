// Purpose: `surecover batch` and `surecover merge` end to end, run as subprocesses: exit
// codes and one-line errors, --resume (what it keeps and what it reruns), shards merged into
// the unsharded result, and a batch really killed with SIGKILL then resumed.
#include "batch/batch_test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <fstream>
#include <map>
#include <random>
#include <regex>
#include <set>
#include <string>
#include <thread>
#include <vector>

namespace surecover {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using testing::Outcome;
using testing::repo_path;
using testing::run_surecover;
using testing::slurp;
using testing::TempDir;

const std::set<std::string> kRunFiles = {"plan.json", "ccr.wkt", "ccr.geojson", "envelope.wkt", "job.json"};
// ... and once the report is written, the run's step viewer.
const std::set<std::string> kReportedRunFiles = {"plan.json", "ccr.wkt", "ccr.geojson", "envelope.wkt", "job.json",
                                                 "viewer.html"};
const std::string kSquare = repo_path("maps/small/square.yaml");
const std::string kLShape = repo_path("maps/small/l_shape.yaml");

struct Counts {
  int jobs = -1, ran = -1, skipped = -1, failed = -1;
};

// The counts of "surecover batch: N jobs (R ran, S up to date, F failed) in T s -> DIR",
// stdout's first line; then where the figures, the animations and the report went.
Counts counts(const Outcome& r) {
  std::smatch m;
  Counts c;
  const std::regex line(
      "^surecover (batch|merge): (\\d+) jobs \\((\\d+) ran, (\\d+) up to date, (\\d+) failed\\) in [^ ]+ s -> [^\n]+\n"
      "(surecover (batch|merge): \\d+ figures in [^ ]+ s -> [^\n]+\n)?"
      "(surecover (batch|merge): \\d+ animations \\([^\n]+\\) in [^ ]+ s -> [^\n]+\n)?"
      "(surecover (batch|merge): report \\(\\d+ figures inlined, \\d+ KB\\), \\d+ step viewers \\(\\d+ KB\\) and OMPL log "
      "in [^ ]+ s -> [^\n]+\n)?$");
  if (!std::regex_match(r.out, m, line)) {
    ADD_FAILURE() << "unexpected stdout: " << r.out << "\nstderr: " << r.err;
    return c;
  }
  return {std::stoi(m[2]), std::stoi(m[3]), std::stoi(m[4]), std::stoi(m[5])};
}

void expect_counts(const Outcome& r, int jobs, int ran, int skipped, int failed) {
  const Counts c = counts(r);
  EXPECT_EQ(c.jobs, jobs) << r.out;
  EXPECT_EQ(c.ran, ran) << r.out;
  EXPECT_EQ(c.skipped, skipped) << r.out;
  EXPECT_EQ(c.failed, failed) << r.out;
}

// Exit 2, exactly one line on stderr starting with `prefix` and containing `words`, nothing on stdout.
void expect_bad_input(const Outcome& r, const std::string& prefix, const std::vector<std::string>& words = {}) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(testing::line_count(r.err), 1u) << "stderr: " << r.err;
  EXPECT_TRUE(!r.err.empty() && r.err.back() == '\n') << r.err;
  EXPECT_EQ(r.err.rfind(prefix, 0), 0u) << "'" << prefix << "' does not start: " << r.err;
  for (const std::string& w : words) EXPECT_NE(r.err.find(w), std::string::npos) << "'" << w << "' not in: " << r.err;
  EXPECT_TRUE(r.out.empty()) << "stdout: " << r.out;
}

// The kill-and-resume tests run many batches: the paper's graph and route plan these maps
// in a fraction of the default's time, and resuming does not depend on the planner.
const std::string kPapersPlanner = "graph: paper\nroute: paper\n";

std::string config_text(const std::string& name, const std::vector<std::pair<std::string, std::string>>& environments,
                        const std::string& thetas) {
  std::string text = "name: " + name + "\ntheta_max_deg: " + thetas + "\nenvironments:\n";
  for (const auto& [env, map] : environments) text += "  - { name: " + env + ", map: \"" + map + "\" }\n";
  return text;
}

// No temporary run folder (".theta_*.tmp-*") or temporary file (".*.tmp.*") anywhere below `out`.
void expect_no_temporaries(const fs::path& out) {
  for (const std::string& e : testing::entries_below(out)) {
    const std::string name = fs::path(e).filename().string();
    EXPECT_FALSE(name.rfind(".theta_", 0) == 0 && name.find(".tmp-") != std::string::npos) << "temporary folder " << e;
    EXPECT_FALSE(name[0] == '.' && name.find(".tmp") != std::string::npos) << "temporary " << e;
  }
}

// Every run folder holds its five files (only job.json when the job failed), and maybe the
// step viewer and the clip written after planning. Right after a kill (`after_kill`) it may
// also hold a temporary of those later files (".viewer.html.tmp.PID.N"): the batch was
// killed while writing one; --resume removes it.
void expect_complete_runs(const fs::path& out, bool after_kill = false) {
  const auto is_later_temporary = [](const std::string& name) {
    for (const char* later : {".viewer.html.tmp.", ".animation.mp4.tmp.", ".animation.gif.tmp."})
      if (name.rfind(later, 0) == 0) return true;
    return false;
  };
  for (const fs::path& run : testing::run_folders(out)) {
    SCOPED_TRACE(run.string());
    std::set<std::string> names;
    for (const auto& e : fs::directory_iterator(run)) {
      const std::string name = e.path().filename().string();
      if (!(after_kill && is_later_temporary(name))) names.insert(name);
    }
    for (const char* later : {"viewer.html", "animation.mp4", "animation.gif"}) names.erase(later);
    const json job = json::parse(slurp(run / "job.json"));
    if (job["status"] == "ok") EXPECT_EQ(names, kRunFiles);
    else EXPECT_EQ(names, std::set<std::string>{"job.json"});
  }
}

class BatchCommand : public ::testing::Test {
 protected:
  Outcome surecover(const std::vector<std::string>& args) { return run_surecover(args, dir_.path()); }
  TempDir dir_;
};

// ---------------------------------------------------------------------------------------
// Exit codes.

TEST_F(BatchCommand, FailingEnvironmentsExitOneAndTheOthersAreComplete) {
  const std::string invalid = repo_path("maps/invalid/self_intersecting.yaml");
  const std::string missing = (dir_ / "gone.yaml").string();
  const std::string narrow = repo_path("maps/small/too_narrow.yaml");
  const fs::path config = dir_.write(
      "sweep.yaml", config_text("failing", {{"square", kSquare}, {"invalid", invalid}, {"missing", missing}, {"narrow", narrow}}, "[4.0]"));
  const fs::path out = dir_ / "out";
  const Outcome r = surecover({"batch", config.string(), "--out", out.string(), "--jobs", "2"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  expect_counts(r, 4, 4, 0, 3);
  // One plain progress line per job (stderr is not a terminal); failures name their map.
  EXPECT_EQ(testing::line_count(r.err), 4u) << r.err;
  for (const std::string& map : {invalid, missing, narrow})
    EXPECT_NE(r.err.find("FAILED: " + map), std::string::npos) << map << " not in: " << r.err;
  const std::string summary = slurp(out / "summary.csv");
  EXPECT_NE(summary.find("\nsquare,4,0.3,ok,"), std::string::npos) << summary;
  for (const std::string env : {"invalid", "missing", "narrow"})
    EXPECT_NE(summary.find("\n" + env + ",4,0.3,failed,"), std::string::npos) << summary;
  EXPECT_EQ(dir_.entries(out / "runs/square/theta_4.0"), kReportedRunFiles);
  expect_complete_runs(out);
  expect_no_temporaries(out);

  // --quiet hides progress and the report, not failures: one line per failed job on
  // stderr, naming the environment and the map, none for the job that succeeded.
  const Outcome q = surecover({"batch", config.string(), "--out", (dir_ / "quiet").string(), "--jobs", "2", "--quiet"});
  EXPECT_EQ(q.exit_code, 1);
  EXPECT_EQ(testing::line_count(q.err), 3u) << q.err;
  for (const auto& [env, map] : {std::pair<std::string, std::string>{"invalid", invalid}, {"missing", missing}, {"narrow", narrow}})
    EXPECT_NE(q.err.find("surecover batch: " + env + " theta 4: FAILED: " + map), std::string::npos) << map << " not in: " << q.err;
  EXPECT_EQ(q.err.find("square"), std::string::npos) << q.err;
  EXPECT_EQ(q.err.find('['), std::string::npos) << "progress counter with --quiet: " << q.err;
  EXPECT_TRUE(q.out.empty()) << q.out;
  EXPECT_EQ(slurp(dir_ / "quiet/summary.csv"), summary);
}

TEST_F(BatchCommand, GoodRunExitsZeroAndUsesTheConfigsOutputDir) {
  dir_.write("sweep.yaml", config_text("good", {{"square", kSquare}}, "[4.0]") + "output: { dir: results/here }\n");
  const Outcome r = surecover({"batch", (dir_ / "sweep.yaml").string(), "--jobs", "2"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  expect_counts(r, 1, 1, 0, 0);
  EXPECT_NE(r.out.find("-> " + (dir_ / "results/here").string()), std::string::npos) << r.out;
  EXPECT_EQ(dir_.entries(dir_ / "results/here/runs/square/theta_4.0"), kReportedRunFiles);
  // The figures of output.figures (default PNG and SVG) are drawn after planning.
  EXPECT_NE(r.out.find("figures in"), std::string::npos) << r.out;
  EXPECT_EQ(dir_.entries(dir_ / "results/here/figures"),
            (std::set<std::string>{"coverage_ratio.png", "coverage_ratio.svg", "heatmap_square.png", "heatmap_square.svg",
                                   "run_square_theta_4.0.png", "run_square_theta_4.0.svg"}));
}

TEST_F(BatchCommand, FiguresFollowTheConfigAndAreLeftOutOfShards) {
  const std::string envs = "environments:\n  - { name: square, map: " + kSquare + " }\n";
  const fs::path config = dir_.write(
      "sweep.yaml", "name: figs\ntheta_max_deg: [3.0, 4.0]\n" + envs +
                        "output: { figures: { formats: [pdf], runs: false, width: 400 } }\n");
  Outcome r = surecover({"batch", config.string(), "--out", (dir_ / "pdf").string(), "--jobs", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(dir_.entries(dir_ / "pdf/figures"), (std::set<std::string>{"coverage_ratio.pdf", "heatmap_square.pdf"}));
  EXPECT_EQ(slurp(dir_ / "pdf/figures/heatmap_square.pdf").rfind("%PDF-", 0), 0u);

  // A shard draws nothing; the merge draws what the config asks for.
  for (const char* k : {"1", "2"}) {
    r = surecover({"batch", config.string(), "--out", (dir_ / ("s" + std::string(k))).string(), "--shard",
                   std::string(k) + "/2"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / ("s" + std::string(k)) / "figures"));
  }
  r = surecover({"merge", (dir_ / "s1").string(), (dir_ / "s2").string(), "--out", (dir_ / "m").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(dir_.entries(dir_ / "m/figures"), (std::set<std::string>{"coverage_ratio.pdf", "heatmap_square.pdf"}));

  // --no-figures, and figures: false.
  r = surecover({"batch", config.string(), "--out", (dir_ / "none").string(), "--no-figures"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "none/figures"));
  const fs::path off = dir_.write("off.yaml", "name: off\ntheta_max_deg: [4.0]\n" + envs + "output: { figures: false }\n");
  r = surecover({"batch", off.string(), "--out", (dir_ / "off").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "off/figures"));
}

TEST_F(BatchCommand, AnimationsFollowTheConfigAreLinkedAndLeftOutOfShards) {
  const std::string envs = "environments:\n  - { name: square, map: " + kSquare + " }\n";
  const fs::path config = dir_.write(
      "clips.yaml", "name: clips\ntheta_max_deg: [3.0, 4.0]\n" + envs +
                        "output: { figures: false, animations: { format: gif, fps: 5, duration: 1, width: 240 } }\n");
  Outcome r = surecover({"batch", config.string(), "--out", (dir_ / "a").string(), "--jobs", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_counts(r, 2, 2, 0, 0);
  EXPECT_NE(r.out.find("2 animations (gif"), std::string::npos) << r.out;
  const std::string index = slurp(dir_ / "a/index.html");
  for (const char* theta : {"theta_3.0", "theta_4.0"}) {
    const fs::path clip = dir_ / "a/runs/square" / theta / "animation.gif";
    ASSERT_TRUE(fs::is_regular_file(clip)) << clip;
    EXPECT_EQ(slurp(clip).rfind("GIF89a", 0), 0u);
    EXPECT_NE(index.find("runs/square/" + std::string(theta) + "/animation.gif"), std::string::npos) << "linked";
  }
  expect_complete_runs(dir_ / "a");  // the clip aside
  expect_no_temporaries(dir_ / "a");

  // A shard writes none; the merge writes those its manifest records.
  for (const char* k : {"1", "2"}) {
    r = surecover({"batch", config.string(), "--out", (dir_ / ("s" + std::string(k))).string(), "--shard",
                   std::string(k) + "/2"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (const auto& e : testing::entries_below(dir_ / ("s" + std::string(k))))
      EXPECT_EQ(e.find("animation."), std::string::npos) << e;
  }
  r = surecover({"merge", (dir_ / "s1").string(), (dir_ / "s2").string(), "--out", (dir_ / "m").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(dir_ / "m/runs/square/theta_4.0/animation.gif"), slurp(dir_ / "a/runs/square/theta_4.0/animation.gif"))
      << "the same clip, deterministic";

  // --no-animations, and the default: off.
  r = surecover({"batch", config.string(), "--out", (dir_ / "none").string(), "--no-animations"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "none/runs/square/theta_4.0/animation.gif"));
  const fs::path plain = dir_.write("plain.yaml", "name: plain\ntheta_max_deg: [4.0]\n" + envs + "output: { figures: false }\n");
  r = surecover({"batch", plain.string(), "--out", (dir_ / "plain").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(dir_.entries(dir_ / "plain/runs/square/theta_4.0"), kReportedRunFiles);

  // output.viewers: false writes the report without them, and so does `report` later.
  const fs::path bare = dir_.write("bare.yaml", "name: bare\ntheta_max_deg: [4.0]\n" + envs +
                                                    "output: { figures: false, viewers: false }\n");
  r = surecover({"batch", bare.string(), "--out", (dir_ / "bare").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(dir_.entries(dir_ / "bare/runs/square/theta_4.0"), kRunFiles);
  EXPECT_NE(r.out.find("0 step viewers"), std::string::npos) << r.out;
  r = surecover({"report", (dir_ / "bare").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(dir_.entries(dir_ / "bare/runs/square/theta_4.0"), kRunFiles);
  EXPECT_TRUE(fs::exists(dir_ / "bare/index.html"));
}

TEST_F(BatchCommand, ValidateAddsSimulatorFindingsAndResumeValidatesWithoutReplanning) {
  dir_.write("sweep.yaml", config_text("checked", {{"square", kSquare}, {"l", kLShape}}, "[3.0]"));
  const std::string out = (dir_ / "out").string();
  const Outcome r = surecover({"batch", (dir_ / "sweep.yaml").string(), "--out", out, "--validate",
                               "--validate-trials", "10", "--validate-points", "200"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string summary = slurp(dir_ / "out" / "summary.csv");
  EXPECT_NE(summary.find(",error,validation_trials,validation_points,violations\n"), std::string::npos) << summary;
  EXPECT_NE(summary.find(",10,200,0\n"), std::string::npos) << summary;  // 4 fixed + 2 x 3 random
  const json job = json::parse(slurp(dir_ / "out/runs/square/theta_3.0/job.json"));
  EXPECT_EQ(job["validation"]["violations"], 0);
  EXPECT_GT(job["validation"]["steps_simulated"].get<long>(), 0);
  const std::string plan_before = slurp(dir_ / "out/runs/square/theta_3.0/plan.json");
  // A different request validates the kept runs again without planning them again.
  const Outcome again = surecover({"batch", (dir_ / "sweep.yaml").string(), "--out", out, "--resume",
                                   "--validate", "--validate-trials", "20", "--validate-points", "200"});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  expect_counts(again, 2, 0, 2, 0);
  EXPECT_EQ(slurp(dir_ / "out/runs/square/theta_3.0/plan.json"), plan_before);
  EXPECT_NE(slurp(dir_ / "out" / "summary.csv").find(",20,200,0\n"), std::string::npos);
  // Without --validate the columns are absent.
  const Outcome plain = surecover({"batch", (dir_ / "sweep.yaml").string(), "--out", (dir_ / "plain").string()});
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_EQ(slurp(dir_ / "plain" / "summary.csv").find("validation"), std::string::npos);
}

TEST_F(BatchCommand, BadConfigExitsTwoWithOneLine) {
  const fs::path config = dir_.write("sweep.yaml", "name: bad\nnmae: x\ntheta_max_deg: [1]\nenvironments:\n  - { name: a, map: a.yaml }\n");
  const fs::path out = dir_ / "out";
  expect_bad_input(surecover({"batch", config.string(), "--out", out.string()}),
                   "surecover batch: error: " + config.string() + ":2:1: nmae: unknown key");
  EXPECT_FALSE(fs::exists(out));
  const fs::path range = dir_.write("range.yaml", "name: bad\ntheta_max_deg: [1, 90]\nenvironments:\n  - { name: a, map: a.yaml }\n");
  expect_bad_input(surecover({"batch", range.string(), "--out", out.string()}),
                   "surecover batch: error: " + range.string() + ":2:20: theta_max_deg");
  const fs::path malformed = dir_.write("malformed.yaml", "name: bad\ntheta_max_deg: [1\n");
  expect_bad_input(surecover({"batch", malformed.string(), "--out", out.string()}),
                   "surecover batch: error: " + malformed.string() + ":");
  const fs::path empty = dir_.write("empty.yaml", "");
  expect_bad_input(surecover({"batch", empty.string(), "--out", out.string()}),
                   "surecover batch: error: " + empty.string() + ":1:1: ", {"empty"});
  const std::string missing = (dir_ / "no_such.yaml").string();
  expect_bad_input(surecover({"batch", missing, "--out", out.string()}), "surecover batch: error: " + missing + ": cannot read");
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(BatchCommand, BadOptionsExitTwo) {
  const fs::path config = dir_.write("sweep.yaml", config_text("opts", {{"square", kSquare}}, "[4.0]"));
  const fs::path out = dir_ / "out";
  for (const char* shard : {"0/3", "4/3", "a/b", "1/0", "2"}) {
    SCOPED_TRACE(shard);
    expect_bad_input(surecover({"batch", config.string(), "--out", out.string(), "--shard", shard}),
                     "surecover batch: error: --shard", {shard});
  }
  // No --out and no output.dir in the config.
  expect_bad_input(surecover({"batch", config.string()}), "surecover batch: error: " + config.string() + ": output.dir");
  expect_bad_input(surecover({"batch", config.string(), "--out", out.string(), "--jobs", "many"}), "surecover: error: ");
  expect_bad_input(surecover({"batch", config.string(), "--out", out.string(), "--jobs", "-1"}), "surecover batch: error: --jobs");
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(BatchCommand, UnwritableOutExitsTwoWithOneLine) {
  const fs::path config = dir_.write("sweep.yaml", config_text("unwritable", {{"square", kSquare}}, "[4.0]"));
  dir_.write("regular_file", "not a folder");
  const std::string out = (dir_ / "regular_file/out").string();
  expect_bad_input(surecover({"batch", config.string(), "--out", out}), "surecover batch: error: " + out + ": ");
  const std::string out2 = (dir_ / "regular_file").string();
  expect_bad_input(surecover({"batch", config.string(), "--out", out2}), "surecover batch: error: " + out2);
}

// ---------------------------------------------------------------------------------------
// --resume.

TEST_F(BatchCommand, ResumeSkipsUpToDateRunsAndRerunsChangedOnes) {
  // The square map is a copy in the temporary folder (so it can change), referenced relative
  // to the config; l_shape by absolute path.
  fs::copy_file(kSquare, dir_ / "square.yaml");
  // The paper's planner: quick, and what is tested is which jobs run again.
  const std::string config_base =
      config_text("resume", {{"square", "square.yaml"}, {"l_shape", kLShape}}, "[3.0, 4.0]") + kPapersPlanner;
  const fs::path config = dir_.write("sweep.yaml", config_base);
  const std::string out = (dir_ / "out").string();
  const std::vector<std::string> args = {"batch", config.string(), "--out", out, "--jobs", "2", "--resume"};
  const auto job = [&](const std::string& env, const std::string& theta) {
    return fs::path(out) / "runs" / env / ("theta_" + theta) / "job.json";
  };
  const auto stamps = [&] {
    std::map<std::string, testing::FileStamp> s;
    for (const std::string env : {"square", "l_shape"})
      for (const std::string theta : {"3.0", "4.0"}) s[env + theta] = testing::stamp(job(env, theta));
    return s;
  };

  // --resume on a fresh directory runs everything.
  Outcome r = surecover(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_counts(r, 4, 4, 0, 0);
  const std::string summary = slurp(fs::path(out) / "summary.csv");
  auto before = stamps();
  // Make a rewrite visible in the modification time even on coarse clocks.
  std::this_thread::sleep_for(std::chrono::milliseconds(20));

  // Nothing changed: nothing runs, no run folder is rewritten, the summary is the same.
  r = surecover(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_counts(r, 4, 0, 4, 0);
  EXPECT_EQ(testing::line_count(r.err), 4u) << r.err;
  EXPECT_NE(r.err.find("up to date"), std::string::npos) << r.err;
  EXPECT_TRUE(stamps() == before) << "a job.json was rewritten";
  EXPECT_EQ(slurp(fs::path(out) / "summary.csv"), summary);
  expect_no_temporaries(out);

  // The square map changes: only square's jobs run again.
  dir_.write("square.yaml", "name: square\nunits: m\nouter: [[0, 0], [4, 0], [4, 3.5], [0, 3.5]]\n");
  r = surecover(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_counts(r, 4, 2, 2, 0);
  auto after = stamps();
  EXPECT_FALSE(after["square3.0"] == before["square3.0"]);
  EXPECT_FALSE(after["square4.0"] == before["square4.0"]);
  EXPECT_TRUE(after["l_shape3.0"] == before["l_shape3.0"]);
  EXPECT_TRUE(after["l_shape4.0"] == before["l_shape4.0"]);
  const std::string summary2 = slurp(fs::path(out) / "summary.csv");
  EXPECT_NE(summary2, summary);
  // Only the square rows changed (free area 14 instead of 16).
  EXPECT_NE(summary2.find("\nsquare,3,0.3,ok,"), std::string::npos);
  EXPECT_NE(summary2.find(",14,"), std::string::npos) << summary2;
  // And it equals a fresh run.
  ASSERT_EQ(surecover({"batch", config.string(), "--out", (dir_ / "fresh").string(), "--jobs", "2", "--quiet"}).exit_code, 0);
  EXPECT_EQ(summary2, slurp(dir_ / "fresh/summary.csv"));
  before = after;
  std::this_thread::sleep_for(std::chrono::milliseconds(20));

  // A parameter of l_shape changes (radius override): only l_shape runs again.
  dir_.write("sweep.yaml", "name: resume\ntheta_max_deg: [3.0, 4.0]\nenvironments:\n"
                           "  - { name: square, map: square.yaml }\n"
                           "  - { name: l_shape, map: \"" + kLShape + "\", radius: 0.25 }\n" + kPapersPlanner);
  r = surecover(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_counts(r, 4, 2, 2, 0);
  after = stamps();
  EXPECT_TRUE(after["square3.0"] == before["square3.0"]);
  EXPECT_TRUE(after["square4.0"] == before["square4.0"]);
  EXPECT_FALSE(after["l_shape3.0"] == before["l_shape3.0"]);
  EXPECT_FALSE(after["l_shape4.0"] == before["l_shape4.0"]);
  EXPECT_NE(slurp(fs::path(out) / "summary.csv").find("\nl_shape,3,0.25,ok,"), std::string::npos);
  before = after;
  std::this_thread::sleep_for(std::chrono::milliseconds(20));

  // A missing output file or a damaged job.json: that job runs again.
  fs::remove(fs::path(out) / "runs/square/theta_4.0/ccr.geojson");
  {
    std::ofstream(job("l_shape", "4.0")) << "{ truncated";
  }
  before["l_shape4.0"] = testing::stamp(job("l_shape", "4.0"));
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  r = surecover(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_counts(r, 4, 2, 2, 0);
  after = stamps();
  EXPECT_TRUE(after["square3.0"] == before["square3.0"]);
  EXPECT_FALSE(after["square4.0"] == before["square4.0"]);
  EXPECT_FALSE(after["l_shape4.0"] == before["l_shape4.0"]);
  expect_complete_runs(out);

  // Without --resume everything runs again.
  r = surecover({"batch", config.string(), "--out", out, "--jobs", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_counts(r, 4, 4, 0, 0);
}

TEST_F(BatchCommand, ResumeRerunsFailedJobs) {
  const std::string map = (dir_ / "late.yaml").string();
  const fs::path config = dir_.write("sweep.yaml", config_text("late", {{"late", map}}, "[4.0]"));
  const std::string out = (dir_ / "out").string();
  Outcome r = surecover({"batch", config.string(), "--out", out, "--resume"});
  EXPECT_EQ(r.exit_code, 1);
  expect_counts(r, 1, 1, 0, 1);
  fs::copy_file(kSquare, map);  // the map appears
  r = surecover({"batch", config.string(), "--out", out, "--resume"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  expect_counts(r, 1, 1, 0, 0);
  EXPECT_EQ(dir_.entries(fs::path(out) / "runs/late/theta_4.0"), kReportedRunFiles);
}

// ---------------------------------------------------------------------------------------
// Shards and merge.

TEST_F(BatchCommand, ThreeShardsMergeIntoTheUnshardedRun) {
  // The paper's planner: quick (the default planner's shards are CiExamples' Slurm test).
  const fs::path config = dir_.write(
      "sweep.yaml", config_text("shards", {{"square", kSquare}, {"l_shape", kLShape}}, "[2.5, 3.0, 4.0]") + kPapersPlanner);
  Outcome r = surecover({"batch", config.string(), "--out", (dir_ / "whole").string(), "--jobs", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::vector<std::string> merge = {"merge"};
  int total = 0;
  for (int k = 1; k <= 3; ++k) {
    const std::string out = (dir_ / ("shard" + std::to_string(k))).string();
    r = surecover({"batch", config.string(), "--out", out, "--jobs", "2", "--shard", std::to_string(k) + "/3"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Counts c = counts(r);
    EXPECT_EQ(c.jobs, 2) << r.out;  // 6 jobs in 3 shards
    total += c.jobs;
    EXPECT_EQ(json::parse(slurp(fs::path(out) / "manifest.json"))["shard"], std::to_string(k) + "/3");
    merge.push_back(out);
  }
  EXPECT_EQ(total, 6);
  merge.push_back("--out");
  merge.push_back((dir_ / "merged").string());
  r = surecover(merge);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_counts(r, 6, 6, 0, 0);
  EXPECT_EQ(slurp(dir_ / "merged/summary.csv"), slurp(dir_ / "whole/summary.csv"));
  EXPECT_EQ(testing::run_folders(dir_ / "merged").size(), 6u);
  for (const fs::path& run : testing::run_folders(dir_ / "whole")) {
    const fs::path rel = fs::relative(run, dir_ / "whole");
    SCOPED_TRACE(rel.string());
    for (const std::string f : {"ccr.wkt", "ccr.geojson", "envelope.wkt"})
      EXPECT_TRUE(slurp(run / f) == slurp(dir_ / "merged" / rel / f)) << f;
    EXPECT_TRUE(testing::without_timings(slurp(run / "plan.json")) ==
                testing::without_timings(slurp(dir_ / "merged" / rel / "plan.json")));
  }
  expect_complete_runs(dir_ / "merged");
  expect_no_temporaries(dir_ / "merged");

  // A shard left out: the merge says how many jobs are missing and exits 1.
  r = surecover({"merge", merge[1], merge[3], "--out", (dir_ / "partial").string()});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  expect_counts(r, 6, 4, 0, 0);
  EXPECT_EQ(testing::line_count(r.err), 1u) << r.err;
  EXPECT_EQ(r.err.rfind("surecover merge: warning: 2 of 6 jobs", 0), 0u) << r.err;
}

TEST_F(BatchCommand, MergeOfDifferentConfigsIsRefused) {
  const fs::path a = dir_.write("a.yaml", config_text("a", {{"square", kSquare}}, "[4.0]"));
  const fs::path b = dir_.write("b.yaml", config_text("a", {{"square", kSquare}}, "[3.5, 4.0]"));
  ASSERT_EQ(surecover({"batch", a.string(), "--out", (dir_ / "ra").string(), "--quiet"}).exit_code, 0);
  ASSERT_EQ(surecover({"batch", b.string(), "--out", (dir_ / "rb").string(), "--quiet", "--shard", "2/2"}).exit_code, 0);
  const std::string merged = (dir_ / "merged").string();
  expect_bad_input(surecover({"merge", (dir_ / "ra").string(), (dir_ / "rb").string(), "--out", merged}),
                   "surecover merge: error: " + (dir_ / "rb").string(), {"different config"});
  expect_bad_input(surecover({"merge", (dir_ / "ra").string(), (dir_ / "nowhere").string(), "--out", merged}),
                   "surecover merge: error: " + (dir_ / "nowhere").string());
}

// ---------------------------------------------------------------------------------------
// SIGKILL at moments drawn (with a fixed seed) over the length of an uninterrupted run,
// the tables, figures and report at its end included, then --resume: the same tables, the
// same figure files and report, no temporaries.

TEST_F(BatchCommand, KilledAtRandomMomentsResumesToTheUninterruptedResult) {
  const fs::path config =
      dir_.write("sweep.yaml", config_text("moments", {{"square", kSquare}, {"l_shape", kLShape}}, "[2.0, 3.0, 4.0]") +
                                   kPapersPlanner);
  const fs::path whole = dir_ / "whole";
  const auto t0 = std::chrono::steady_clock::now();
  Outcome r = surecover({"batch", config.string(), "--out", whole.string(), "--jobs", "2"});
  const double length_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::mt19937 random(20261213);
  std::uniform_real_distribution<double> moment(0.02, 1.0);
  // Three random moments, and one late enough to fall in the figures or the report.
  std::vector<double> fractions = {moment(random), moment(random), moment(random), 0.93};
  for (std::size_t k = 0; k < fractions.size(); ++k) {
    const double at_s = fractions[k] * length_s;
    SCOPED_TRACE("killed at " + std::to_string(at_s) + " s of " + std::to_string(length_s) + " s");
    const fs::path out = dir_ / ("killed_" + std::to_string(k));
    testing::Child child({"batch", config.string(), "--out", out.string(), "--jobs", "2"}, dir_ / "child.out",
                         dir_ / "child.err");
    std::this_thread::sleep_for(std::chrono::duration<double>(at_s));
    child.kill(SIGKILL);
    child.wait();  // killed, or finished just before: both must resume to the same result
    expect_complete_runs(out, /*after_kill=*/true);
    // Temporaries as a kill while writing the report, a figure or a step viewer leaves them.
    fs::create_directories(out / "figures");
    if (const std::vector<fs::path> runs = testing::run_folders(out); !runs.empty())
      dir_.write(fs::relative(runs.front() / ".viewer.html.tmp.1.0", dir_.path()).string(), "<html");
    dir_.write(fs::relative(out / ".index.html.tmp.1.0", dir_.path()).string(), "<html");
    dir_.write(fs::relative(out / "figures/.heatmap_square.png.tmp.1.0", dir_.path()).string(), "PNG");
    r = surecover({"batch", config.string(), "--out", out.string(), "--jobs", "2", "--resume"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(slurp(out / "summary.csv") == slurp(whole / "summary.csv"));
    EXPECT_EQ(dir_.entries(out / "figures"), dir_.entries(whole / "figures"));
    EXPECT_TRUE(fs::is_regular_file(out / "index.html"));
    EXPECT_TRUE(fs::is_regular_file(out / "ompl.log"));
    expect_no_temporaries(out);
    expect_complete_runs(out);
  }
}

// ---------------------------------------------------------------------------------------
// SIGKILL half-way, then --resume: the same result as an uninterrupted run.

TEST_F(BatchCommand, KilledBatchResumesToTheUninterruptedResult) {
  const std::string rooms = repo_path("maps/small/room_with_hole.yaml");
  const std::string doors = repo_path("maps/small/two_rooms_door.yaml");
  const fs::path config = dir_.write(
      "sweep.yaml", kPapersPlanner + "name: crash\ntheta_max_deg: [1.5, 2.0, 2.5, 3.0]\nenvironments:\n"
                    "  - { name: room, map: \"" + rooms + "\" }\n"
                    "  - { name: doors, map: \"" + doors + "\", theta_max_deg: [1.0, 1.5, 2.0, 2.5] }\n");
  const fs::path whole = dir_ / "whole";
  Outcome r = surecover({"batch", config.string(), "--out", whole.string(), "--jobs", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::size_t jobs = testing::run_folders(whole).size();
  ASSERT_EQ(jobs, 8u);

  for (const std::size_t kill_after : {std::size_t{1}, jobs / 2}) {
    SCOPED_TRACE("killed after " + std::to_string(kill_after) + " run folders");
    const fs::path out = dir_ / ("killed_" + std::to_string(kill_after));
    testing::Child child({"batch", config.string(), "--out", out.string(), "--jobs", "2"}, dir_ / "child.out",
                         dir_ / "child.err");
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (testing::run_folders(out).size() < kill_after && child.running() &&
           std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    child.kill(SIGKILL);
    const Outcome killed = child.wait();
    ASSERT_EQ(killed.exit_code, -1) << "the batch ended before it was killed: " << killed.out << killed.err;
    const std::size_t done = testing::run_folders(out).size();
    ASSERT_GE(done, kill_after);
    ASSERT_LT(done, jobs) << "nothing left to resume";
    EXPECT_FALSE(fs::exists(out / "summary.csv"));
    // What the killed batch left is whole run folders (plus temporaries of unfinished ones).
    expect_complete_runs(out, /*after_kill=*/true);
    // Temporaries as a kill leaves them at any moment, also of the top-level files.
    fs::create_directories(out / "runs/room/.theta_9.5.tmp-1-0");
    dir_.write(fs::relative(out / "runs/room/.theta_9.5.tmp-1-0/plan.json", dir_.path()).string(), "{");
    dir_.write(fs::relative(out / ".summary.csv.tmp.1.0", dir_.path()).string(), "environment,");

    r = surecover({"batch", config.string(), "--out", out.string(), "--jobs", "2", "--resume"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    expect_counts(r, 8, static_cast<int>(jobs - done), static_cast<int>(done), 0);
    EXPECT_TRUE(slurp(out / "summary.csv") == slurp(whole / "summary.csv"))
        << slurp(out / "summary.csv") << "\nvs\n" << slurp(whole / "summary.csv");
    expect_no_temporaries(out);
    expect_complete_runs(out);
    EXPECT_EQ(testing::run_folders(out).size(), jobs);
    EXPECT_EQ(testing::entries_below(out).size(), testing::entries_below(whole).size());
    for (const fs::path& run : testing::run_folders(whole)) {
      const fs::path rel = fs::relative(run, whole);
      SCOPED_TRACE(rel.string());
      for (const std::string f : {"ccr.wkt", "ccr.geojson", "envelope.wkt"})
        EXPECT_TRUE(slurp(run / f) == slurp(out / rel / f)) << f;
      EXPECT_TRUE(testing::without_timings(slurp(run / "plan.json")) == testing::without_timings(slurp(out / rel / "plan.json")));
      EXPECT_TRUE(testing::without_timings(slurp(run / "job.json")) == testing::without_timings(slurp(out / rel / "job.json")));
    }
  }
}

}  // namespace
}  // namespace surecover
