// Purpose: DIR/index.html of the smoke batch: parsed with libxml2's HTML parser, its run
// table equals summary.csv, its pivot tables and figures are there, it is deterministic,
// it works without figures, and bad input gives one error line.
#include "io/atomic_file.h"
#include "reports/csv_table.h"
#include "reports/html.h"
#include "reports/reports_test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>

namespace surecover::testing {
namespace {

namespace fs = std::filesystem;

TEST(IndexHtml, RunTableEqualsSummaryCsv) {
  const fs::path dir = smoke_results();
  const std::string html = slurp(dir / "index.html");  // written by the batch
  const auto csv = reports::parse_csv(slurp(dir / "summary.csv"), "summary.csv");
  const auto table = html_table(html, "runs");
  ASSERT_EQ(table.size() + 1, csv.size());
  for (std::size_t i = 0; i < table.size(); ++i) {
    ASSERT_EQ(table[i].size(), csv[i + 1].fields.size() + 1) << "row " << i;  // + the files column
    for (std::size_t j = 0; j < csv[i + 1].fields.size(); ++j) EXPECT_EQ(table[i][j], csv[i + 1].fields[j]) << i << "," << j;
    EXPECT_NE(table[i].back().find("plan.json"), std::string::npos);
  }
  // Links to every run's files, relative to the directory, each existing.
  EXPECT_EQ(html_count(html, "//table[@id='runs']//a[contains(@href, 'ccr.wkt')]"), static_cast<int>(table.size()));
  EXPECT_EQ(html_count(html, "//a[starts-with(@href, 'http')]"), 0);
}

TEST(IndexHtml, CoverageTableIsEnvironmentByTheta) {
  const fs::path dir = smoke_results();
  const std::string html = slurp(dir / "index.html");
  const auto csv = reports::parse_csv(slurp(dir / "summary.csv"), "summary.csv");
  const auto table = html_table(html, "coverage-ratio");
  ASSERT_EQ(table.size(), 4u);  // square, l_shape, two_rooms, tiny_faces
  // The smoke config's thetas: 1, 3 and l_shape's 2, 4: four columns.
  EXPECT_EQ(html_count(html, "//table[@id='coverage-ratio']/thead/tr/th"), 5);
  const std::vector<std::string> thetas = {"1", "2", "3", "4"};
  for (std::size_t r = 1; r < csv.size(); ++r) {
    const auto& f = csv[r].fields;  // environment, theta, radius, status, coverage_ratio, ...
    const auto row = std::find_if(table.begin(), table.end(), [&](const auto& t) { return t[0] == f[0]; });
    ASSERT_NE(row, table.end()) << f[0];
    const auto col = std::find(thetas.begin(), thetas.end(), f[1]) - thetas.begin() + 1;
    ASSERT_LT(static_cast<std::size_t>(col), row->size());
    EXPECT_EQ((*row)[col], f[3] == "ok" ? reports::fixed(std::stod(f[4]), 4) : "failed") << f[0] << " " << f[1];
  }
  EXPECT_EQ(html_table(html, "envelope-ratio").size(), 4u);
  EXPECT_EQ(html_table(html, "plan-length").size(), 4u);
}

TEST(IndexHtml, MetadataAndInlinedFigures) {
  const fs::path dir = smoke_results();
  const std::string html = slurp(dir / "index.html");
  const std::string manifest = slurp(dir / "manifest.json");
  for (const char* needle : {"tool version", "config SHA-256", "host", "threads", "wall time", "started (UTC)"})
    EXPECT_NE(html.find(needle), std::string::npos) << needle;
  // The map hashes of the manifest are on the page.
  const std::size_t at = manifest.find("\"map_sha256\": \"");
  ASSERT_NE(at, std::string::npos);
  EXPECT_NE(html.find(manifest.substr(at + 15, 64)), std::string::npos);
  // Fig. 10 and the four heat maps, inlined; nothing loaded from elsewhere.
  EXPECT_EQ(html_count(html, "//img[starts-with(@src, 'data:image/png;base64,')]"), 5);
  EXPECT_EQ(html_count(html, "//img[not(starts-with(@src, 'data:'))]"), 0);
  EXPECT_EQ(html_count(html, "//script[@src] | //link[@href]"), 0);
  // The chart's bytes are the figure's.
  const std::string png = slurp(dir / "figures" / "coverage_ratio.png");
  EXPECT_NE(html.find(reports::base64(png)), std::string::npos);
}

TEST(IndexHtml, ReportCommandIsDeterministicAndWorksWithoutFigures) {
  const TempDir scratch;
  const fs::path dir = scratch / "result";
  copy_tree(smoke_results(), dir);
  Outcome o = run_surecover({"report", dir.string()}, scratch.path());
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.out.find("5 figures inlined"), std::string::npos) << o.out;
  const std::string first = slurp(dir / "index.html");
  const std::string first_log = slurp(dir / "ompl.log");
  ASSERT_EQ(run_surecover({"report", dir.string(), "--quiet"}, scratch.path()).exit_code, 0);
  EXPECT_EQ(slurp(dir / "index.html"), first);
  EXPECT_EQ(slurp(dir / "ompl.log"), first_log);

  fs::remove_all(dir / "figures");
  o = run_surecover({"report", dir.string()}, scratch.path());
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const std::string bare = slurp(dir / "index.html");
  EXPECT_EQ(html_count(bare, "//img"), 0);
  EXPECT_NE(bare.find("figures were not drawn"), std::string::npos);
  EXPECT_EQ(html_table(bare, "runs").size(), html_table(first, "runs").size());
}

TEST(IndexHtml, TheAllocatorSettingsTheTimingsWereTakenWithAreShown) {
  const TempDir scratch;
  const fs::path dir = scratch / "result";
  copy_tree(smoke_results(), dir);
  nlohmann::json manifest = nlohmann::json::parse(slurp(dir / "manifest.json"));
  ASSERT_TRUE(manifest.contains("glibc_tunables"));  // null unless the smoke batch had it set
  manifest["glibc_tunables"] = "glibc.malloc.hugetlb=1";
  io::write_file_atomically(dir / "manifest.json", manifest.dump(2));
  ASSERT_EQ(run_surecover({"report", dir.string(), "--quiet"}, scratch.path()).exit_code, 0);
  const std::string html = slurp(dir / "index.html");
  EXPECT_NE(html.find("glibc tunables"), std::string::npos);
  EXPECT_NE(html.find("glibc.malloc.hugetlb=1"), std::string::npos);
}

TEST(IndexHtml, FailedJobsAreListedWithTheirErrors) {
  const TempDir scratch;
  const fs::path dir = scratch / "result";
  copy_tree(smoke_results(), dir);
  // A failed job as the batch records it: blank results, the error in the last column.
  std::string csv = slurp(dir / "summary.csv");
  const std::size_t line = csv.find("\nsquare,3,");
  ASSERT_NE(line, std::string::npos);
  const std::size_t end = csv.find('\n', line + 1);
  csv.replace(line + 1, end - line - 1, "square,3,0.3,failed,,,,,,,,,,,,,,\"no safe action <from> start\"");
  io::write_file_atomically(dir / "summary.csv", csv);
  ASSERT_EQ(run_surecover({"report", dir.string(), "--quiet"}, scratch.path()).exit_code, 0);
  const std::string html = slurp(dir / "index.html");
  const auto failed = html_table(html, "failed-jobs");
  ASSERT_EQ(failed.size(), 1u);
  EXPECT_EQ(failed[0], (std::vector<std::string>{"square", "3", "no safe action <from> start"}));
  EXPECT_EQ(html_count(html, "//table[@id='runs']/tbody/tr[@class='failed']"), 1);
}

TEST(IndexHtml, BadInputIsOneErrorLine) {
  const TempDir scratch;
  Outcome o = run_surecover({"report", (scratch / "missing").string()}, scratch.path());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(line_count(o.err), 1u) << o.err;
  EXPECT_NE(o.err.find("missing"), std::string::npos);

  const fs::path dir = scratch / "result";
  copy_tree(smoke_results(), dir);
  std::string csv = slurp(dir / "summary.csv");
  csv.replace(csv.find(",ok,"), 4, ",okay,");
  io::write_file_atomically(dir / "summary.csv", csv);
  o = run_surecover({"report", dir.string()}, scratch.path());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(line_count(o.err), 1u) << o.err;
  EXPECT_NE(o.err.find((dir / "summary.csv").string() + ":2: status: expected ok or failed, got 'okay'"), std::string::npos)
      << o.err;
}

TEST(IndexHtml, ShardWritesNoReportAndNoReportFlagSkipsIt) {
  const TempDir scratch;
  Outcome o = run_surecover({"batch", repo_path("configs/smoke.yaml"), "--out", (scratch / "shard").string(), "--shard",
                             "3/4", "--quiet", "--no-figures"},
                            scratch.path());
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_FALSE(fs::exists(scratch / "shard" / "index.html"));
  EXPECT_FALSE(fs::exists(scratch / "shard" / "ompl.log"));
  o = run_surecover({"merge", (scratch / "shard").string(), "--out", (scratch / "merged").string(), "--no-figures"},
                    scratch.path());
  EXPECT_EQ(o.exit_code, 1);  // jobs of the other shards are missing
  EXPECT_TRUE(fs::exists(scratch / "merged" / "index.html")) << o.out << o.err;
  EXPECT_TRUE(fs::exists(scratch / "merged" / "ompl.log"));
  o = run_surecover({"merge", (scratch / "shard").string(), "--out", (scratch / "merged2").string(), "--no-figures",
                     "--no-report"},
                    scratch.path());
  EXPECT_FALSE(fs::exists(scratch / "merged2" / "index.html"));
}

}  // namespace
}  // namespace surecover::testing
