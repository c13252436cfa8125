// Purpose: `surecover diff` on copies of the smoke batch: identical results, one ratio
// lowered by 0.05, a plan made longer (with and without a length tolerance), a missing run, a changed map hash, a changed region (gained/lost area
// and its picture), a bare summary.csv side, and bad input.
#include "io/atomic_file.h"
#include "reports/reports_test_support.h"
#include "reports/run_diff.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace surecover::testing {
namespace {

namespace fs = std::filesystem;

// The summary.csv line of a run ("square,1,...").
std::string& line_of(std::string& csv, const std::string& prefix, std::size_t& begin, std::size_t& end) {
  begin = csv.find("\n" + prefix) + 1;
  EXPECT_NE(begin, 0u) << prefix;
  end = csv.find('\n', begin);
  return csv;
}

class Diff : public ::testing::Test {
 protected:
  void SetUp() override {
    old_dir = scratch / "old";
    new_dir = scratch / "new";
    copy_tree(smoke_results(), old_dir);
    copy_tree(smoke_results(), new_dir);
  }
  Outcome diff(std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"diff", old_dir.string(), new_dir.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_surecover(args, scratch.path());
  }
  // Sets field `column` (0-based) of a run's summary.csv line.
  void set_field(const fs::path& dir, const std::string& prefix, std::size_t column, const std::string& value) {
    std::string csv = slurp(dir / "summary.csv");
    std::size_t begin = 0, end = 0;
    line_of(csv, prefix, begin, end);
    std::string line = csv.substr(begin, end - begin);
    std::size_t at = 0;
    for (std::size_t c = 0; c < column; ++c) at = line.find(',', at) + 1;
    line.replace(at, line.find(',', at) - at, value);
    csv.replace(begin, end - begin, line);
    io::write_file_atomically(dir / "summary.csv", csv);
  }
  std::string field(const fs::path& dir, const std::string& prefix, std::size_t column) {
    std::string csv = slurp(dir / "summary.csv");
    std::size_t begin = 0, end = 0;
    line_of(csv, prefix, begin, end);
    const std::string line = csv.substr(begin, end - begin);
    std::size_t at = 0;
    for (std::size_t c = 0; c < column; ++c) at = line.find(',', at) + 1;
    return line.substr(at, line.find(',', at) - at);
  }

  TempDir scratch;
  fs::path old_dir, new_dir;
};

TEST_F(Diff, IdenticalResultsHaveNoChanges) {
  const Outcome o = diff({"--markdown", (scratch / "d.md").string(), "--html", (scratch / "d.html").string()});
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(o.err, "");
  EXPECT_NE(o.out.find("ok: no changes (8 runs matched)"), std::string::npos) << o.out;
  EXPECT_EQ(o.out.find("changed:"), std::string::npos) << o.out;
  EXPECT_NE(slurp(scratch / "d.md").find("**OK: no changes"), std::string::npos);
  const std::string html = slurp(scratch / "d.html");
  EXPECT_EQ(html_table(html, "diff-runs").size(), 8u);
  EXPECT_EQ(html_count(html, "//img"), 0);  // no region changed
}

TEST_F(Diff, LoweredRatioIsARegressionNamingTheRun) {
  const double ratio = std::stod(field(new_dir, "square,1,", 4));
  set_field(new_dir, "square,1,", 4, std::to_string(ratio - 0.05));
  const Outcome o = diff({"--markdown", (scratch / "d.md").string()});
  EXPECT_EQ(o.exit_code, 1) << o.out << o.err;
  EXPECT_NE(o.out.find("regression: square, \u03B8max 1\u00B0: coverage"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("(-0.0500)"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("REGRESSION: 1 of 8 runs lost more than 0.0050 of coverage ratio: square, \u03B8max 1\u00B0"),
            std::string::npos) << o.out;
  const std::string md = slurp(scratch / "d.md");
  EXPECT_NE(md.find("**Regression: 1 of 8 runs"), std::string::npos) << md;
  EXPECT_NE(md.find("| square | 1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("**regression**"), std::string::npos);
  // Within a wider tolerance it is a change, not a regression.
  const Outcome wide = diff({"--tolerance", "0.06"});
  EXPECT_EQ(wide.exit_code, 0) << wide.out;
  EXPECT_NE(wide.out.find("changed: square, \u03B8max 1\u00B0"), std::string::npos) << wide.out;
  // A run that now fails is a regression too.
  set_field(new_dir, "square,3,", 3, "failed");
  set_field(new_dir, "square,3,", 4, "");
  EXPECT_EQ(diff({"--tolerance", "0.06"}).exit_code, 1);
}

TEST_F(Diff, LongerPlanIsARegressionOnlyWithALengthTolerance) {
  const std::string csv = slurp(new_dir / "summary.csv");
  ASSERT_EQ(csv.rfind("environment,theta_max_deg,radius,status,coverage_ratio,ccr_area,free_area,envelope_ratio,nodes,"
                      "edges,steps,plan_length,", 0), 0u);  // column 11
  const double length = std::stod(field(new_dir, "square,1,", 11));
  ASSERT_GT(length, 0.0);
  set_field(new_dir, "square,1,", 11, std::to_string(1.25 * length));   // 25 % longer
  set_field(new_dir, "square,3,", 11, std::to_string(0.5 * length));    // shorter: never a regression
  // Without a length tolerance a longer plan is a change.
  const Outcome plain = diff();
  EXPECT_EQ(plain.exit_code, 0) << plain.out << plain.err;
  EXPECT_NE(plain.out.find("changed: square, \u03B8max 1\u00B0"), std::string::npos) << plain.out;
  // Beyond it, a regression naming the run and how much longer its plan is.
  const Outcome strict = diff({"--length-tolerance", "0.1", "--markdown", (scratch / "d.md").string(), "--html",
                               (scratch / "d.html").string()});
  EXPECT_EQ(strict.exit_code, 1) << strict.out << strict.err;
  EXPECT_NE(strict.out.find("longer plan: square, \u03B8max 1\u00B0"), std::string::npos) << strict.out;
  EXPECT_NE(strict.out.find("REGRESSION: 1 of 8 runs have plans more than 10 % longer: square, \u03B8max 1\u00B0 (+25.0 %)"),
            std::string::npos) << strict.out;
  EXPECT_EQ(strict.out.find("lost more than"), std::string::npos) << strict.out;
  EXPECT_NE(slurp(scratch / "d.md").find("**longer plan**"), std::string::npos);
  const std::string html = slurp(scratch / "d.html");
  EXPECT_NE(html.find("plans up to 10 % longer"), std::string::npos);
  EXPECT_EQ(html_count(html, "//table[@id='diff-runs']//tr[@class='regression']"), 1);
  // Within it, no regression, and the verdict says what was checked.
  const Outcome wide = diff({"--length-tolerance", "0.3"});
  EXPECT_EQ(wide.exit_code, 0) << wide.out;
  EXPECT_NE(wide.out.find("ok: no run lost more than 0.0050 of coverage ratio and no plan grew by more than 30 %"),
            std::string::npos) << wide.out;
  // Both kinds at once are named apart.
  const double ratio = std::stod(field(new_dir, "l_shape,4,", 4));
  set_field(new_dir, "l_shape,4,", 4, std::to_string(ratio - 0.05));
  const Outcome both = diff({"--length-tolerance", "0.2"});
  EXPECT_EQ(both.exit_code, 1) << both.out;
  EXPECT_NE(both.out.find("REGRESSION: 1 of 8 runs lost more than 0.0050 of coverage ratio: l_shape, \u03B8max 4\u00B0; and "
                          "1 of 8 runs have plans more than 20 % longer: square, \u03B8max 1\u00B0 (+25.0 %)"),
            std::string::npos) << both.out;
}

TEST_F(Diff, MissingRunAndChangedMapHashAreReported) {
  std::string csv = slurp(new_dir / "summary.csv");
  std::size_t begin = 0, end = 0;
  line_of(csv, "two_rooms,3,", begin, end);
  csv.erase(begin, end - begin + 1);
  io::write_file_atomically(new_dir / "summary.csv", csv);
  nlohmann::json manifest = nlohmann::json::parse(slurp(new_dir / "manifest.json"));
  const std::string old_sha = manifest["environments"][0]["map_sha256"];
  manifest["environments"][0]["map_sha256"] = std::string(64, 'a');
  manifest["environments"][1]["radius"] = 0.25;
  io::write_file_atomically(new_dir / "manifest.json", manifest.dump(1));
  const Outcome o = diff({"--markdown", (scratch / "d.md").string()});
  EXPECT_EQ(o.exit_code, 0) << o.out << o.err;  // nothing lost coverage
  EXPECT_NE(o.out.find("only in OLD: two_rooms, \u03B8max 3\u00B0: coverage"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("map changed: square (" + old_sha + " -> " + std::string(64, 'a') + ")"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("parameters changed: l_shape"), std::string::npos) << o.out;
  const std::string md = slurp(scratch / "d.md");
  EXPECT_NE(md.find("- only in OLD: two_rooms"), std::string::npos) << md;
  EXPECT_NE(md.find("square: map changed"), std::string::npos) << md;
}

TEST_F(Diff, ChangedRegionGivesGainedAndLostAreaAndAPicture) {
  // The new square run at theta 1 covers nothing: it lost its whole region.
  const std::string ccr_area = field(new_dir, "square,1,", 5);
  io::write_file_atomically(new_dir / "runs/square/theta_1.0/ccr.wkt", "MULTIPOLYGON EMPTY\n");
  const reports::DiffResult d =
      reports::diff_results(reports::read_result_input(old_dir), reports::read_result_input(new_dir), {});
  const auto run = std::find_if(d.runs.begin(), d.runs.end(), [](const reports::RunDiff& r) {
    return r.new_row.environment == "square" && r.new_row.theta_text == "1";
  });
  ASSERT_NE(run, d.runs.end());
  ASSERT_TRUE(run->area.has_value()) << run->area_note;
  EXPECT_NEAR(run->area->lost_area, std::stod(ccr_area), 1e-6 * std::stod(ccr_area));
  EXPECT_EQ(run->area->gained_area, 0.0);
  EXPECT_TRUE(run->changed);
  EXPECT_EQ(d.changed(), 1u);
  const Outcome o = diff({"--html", (scratch / "d.html").string()});
  EXPECT_EQ(o.exit_code, 0) << o.err;  // the table's ratios did not change
  const std::string html = slurp(scratch / "d.html");
  EXPECT_EQ(html_count(html, "//h2[@id='areas']/following-sibling::p/img[starts-with(@src, 'data:image/png;base64,')]"), 1);
}

TEST_F(Diff, BareSummaryCsvOnEitherSide) {
  const double ratio = std::stod(field(new_dir, "l_shape,4,", 4));
  set_field(new_dir, "l_shape,4,", 4, std::to_string(ratio - 0.05));
  const Outcome o = run_surecover({"diff", (old_dir / "summary.csv").string(), new_dir.string()}, scratch.path());
  EXPECT_EQ(o.exit_code, 1) << o.out << o.err;
  EXPECT_NE(o.out.find("note: OLD is a bare summary.csv: no certainly covered regions"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("regression: l_shape, \u03B8max 4\u00B0"), std::string::npos) << o.out;
  const Outcome same = run_surecover({"diff", new_dir.string(), (new_dir / "summary.csv").string()}, scratch.path());
  EXPECT_EQ(same.exit_code, 0) << same.out << same.err;
  EXPECT_NE(same.out.find("note: NEW is a bare summary.csv"), std::string::npos) << same.out;
}

TEST_F(Diff, BadInputExitsTwoWithOneLine) {
  const auto expect_bad = [&](const std::vector<std::string>& args, const std::string& needle) {
    const Outcome o = run_surecover(args, scratch.path());
    EXPECT_EQ(o.exit_code, 2) << o.out << o.err;
    EXPECT_EQ(line_count(o.err), 1u) << o.err;
    EXPECT_NE(o.err.find(needle), std::string::npos) << o.err;
  };
  expect_bad({"diff", (scratch / "nowhere").string(), new_dir.string()}, "nowhere: no such file or directory");
  expect_bad({"diff", old_dir.string(), new_dir.string(), "--tolerance", "-1"}, "--tolerance");
  expect_bad({"diff", old_dir.string(), new_dir.string(), "--length-tolerance", "-0.1"}, "--length-tolerance");
  expect_bad({"diff", old_dir.string(), new_dir.string(), "--length-tolerance", "inf"}, "--length-tolerance");
  expect_bad({"diff", old_dir.string()}, "new is required");
  fs::create_directories(scratch / "empty");
  expect_bad({"diff", old_dir.string(), (scratch / "empty").string()}, "not a batch result directory");
  io::write_file_atomically(new_dir / "summary.csv", "environment,theta_max_deg\nsquare,1\n");
  expect_bad({"diff", old_dir.string(), new_dir.string()}, (new_dir / "summary.csv").string() + ":1: radius: column missing");
  io::write_file_atomically(old_dir / "manifest.json", "{ not json");
  expect_bad({"diff", old_dir.string(), (old_dir / "summary.csv").string()}, (old_dir / "manifest.json").string() + ": not JSON");
}

}  // namespace
}  // namespace surecover::testing
