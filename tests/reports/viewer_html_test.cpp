// Purpose: the step viewer pages (reports/viewer_html.h): one per successful run of the
// smoke batch, linked from index.html, self-contained (no network, no files beside it),
// their data inlined and safe inside the page, the same bytes when written twice, and
// `surecover report` on the folder of one plan.
#include "batch/job.h"
#include "reports/reports_test_support.h"
#include "reports/viewer_html.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

namespace surecover::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The text of <script type="application/json" id="plan-data">.
std::string inlined_data(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"plan-data\">";
  const std::size_t begin = html.find(open);
  if (begin == std::string::npos) return "";
  const std::size_t end = html.find("</script>", begin);
  return html.substr(begin + open.size(), end - begin - open.size());
}

TEST(ViewerHtml, EverySuccessfulRunHasOneLinkedFromTheIndex) {
  const fs::path dir = smoke_results();
  const std::string index = slurp(dir / "index.html");
  const auto runs = html_table(index, "runs");
  ASSERT_EQ(runs.size(), 8u);
  for (const auto& row : runs) {
    const std::string folder = "runs/" + row[0] + "/" + batch::theta_folder(std::stod(row[1]));
    SCOPED_TRACE(folder);
    ASSERT_TRUE(fs::exists(dir / folder / "viewer.html"));
    EXPECT_EQ(html_count(index, "//table[@id='runs']//a[@href='" + folder + "/viewer.html']"), 1);
    EXPECT_EQ(html_count(index, "//table[@id='viewers']//a[@href='" + folder + "/viewer.html']"), 1);
  }
}

TEST(ViewerHtml, PageIsSelfContainedWithItsDataInlined) {
  const fs::path run = smoke_results() / "runs/l_shape/theta_2.0";
  const std::string html = slurp(run / "viewer.html");
  EXPECT_EQ(html_count(html, "//script[@src] | //link | //img | //iframe"), 0) << "nothing loaded from elsewhere";
  EXPECT_EQ(html_count(html, "//*[starts-with(@href, 'http') or starts-with(@src, 'http')]"), 0);
  EXPECT_EQ(html_count(html, "//canvas[@id='map']"), 1);
  EXPECT_EQ(html_count(html, "//input[@id='step-slider']"), 1);
  EXPECT_EQ(html_count(html, "//button[@id='play']"), 1);
  EXPECT_EQ(html_count(html, "//*[@id='chart-marker']"), 1);
  EXPECT_EQ(html_count(html, "//a[@href='../../../index.html']"), 1) << "back to the report";
  const json data = json::parse(inlined_data(html));
  const json plan = json::parse(slurp(run / "plan.json"));
  EXPECT_EQ(data["steps"].get<std::size_t>(), plan["steps"].size());
  EXPECT_EQ(data["ccr_area"].get<double>(), plan["ccr_area"].get<double>());
  EXPECT_NEAR(data["blocks"].back()["area"].get<double>(), plan["ccr_area"].get<double>(), 1e-9 * plan["ccr_area"].get<double>());
  // The data, not the page: the page adds its script and style, the same for every plan
  // (a short plan of a small map is smaller than them).
  EXPECT_LT(inlined_data(html).size(), plan.dump().size()) << "its data smaller than the plan it shows";
}

TEST(ViewerHtml, MapNamesCannotEndTheDataScript) {
  const TempDir dir;
  copy_tree(smoke_results() / "runs/square/theta_1.0", dir / "run");
  json plan = json::parse(slurp(dir / "run/plan.json"));
  plan["map_name"] = "room</script><script>alert(1)</script>";
  std::ofstream(dir / "run/plan.json") << plan.dump();
  const std::string html = slurp(reports::write_run_viewer(dir / "run", ""));
  const json data = json::parse(inlined_data(html));
  EXPECT_EQ(data["map_name"], "room</script><script>alert(1)</script>");
  EXPECT_EQ(html.find("<script>alert"), std::string::npos);
  EXPECT_EQ(html.find("room</"), std::string::npos);
}

TEST(ViewerHtml, SamePlanSameBytes) {
  const TempDir dir;
  copy_tree(smoke_results() / "runs/tiny_faces/theta_3.0", dir / "run");
  const std::string first = slurp(reports::write_run_viewer(dir / "run", "x.html"));
  const std::string second = slurp(reports::write_run_viewer(dir / "run", "x.html"));
  EXPECT_EQ(first, second);
  EXPECT_EQ(slurp(smoke_results() / "runs/tiny_faces/theta_3.0/viewer.html"),
            slurp(reports::write_run_viewer(dir / "run", "../../../index.html")))
      << "as the batch wrote it";
}

TEST(ViewerHtml, NoViewersFlagLeavesThemOut) {
  const TempDir scratch;
  copy_tree(smoke_results(), scratch / "results");
  for (const auto& e : fs::recursive_directory_iterator(scratch / "results"))
    if (e.path().filename() == "viewer.html") fs::remove(e.path());
  const auto o = run_surecover({"report", (scratch / "results").string(), "--no-viewers"}, scratch.path());
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.out.find("0 step viewers"), std::string::npos) << o.out;
  EXPECT_FALSE(fs::exists(scratch / "results/runs/square/theta_1.0/viewer.html"));
  const std::string index = slurp(scratch / "results/index.html");
  EXPECT_EQ(html_count(index, "//table[@id='viewers']"), 0);
  EXPECT_EQ(html_count(index, "//a[contains(@href, 'viewer.html')]"), 0);
}

TEST(ViewerHtml, ReportCommandOnThePlanFolderWritesItsViewer) {
  const TempDir scratch;
  copy_tree(smoke_results() / "runs/square/theta_3.0", scratch / "plan");
  fs::remove(scratch / "plan/viewer.html");
  auto o = run_surecover({"report", (scratch / "plan").string()}, scratch.path());
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.out.find("step viewer"), std::string::npos) << o.out;
  EXPECT_TRUE(fs::exists(scratch / "plan/viewer.html"));
  EXPECT_FALSE(fs::exists(scratch / "plan/index.html"));

  std::ofstream(scratch / "plan/plan.json") << "{\"format\": \"surecover-plan/1\", \"steps\": [{]}";
  fs::remove(scratch / "plan/viewer.html");
  o = run_surecover({"report", (scratch / "plan").string()}, scratch.path());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
  EXPECT_NE(o.err.find("plan.json"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(scratch / "plan/viewer.html")) << "nothing half-written";
}

}  // namespace
}  // namespace surecover::testing
