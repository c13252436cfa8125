// Purpose: `surecover render` end to end, run as a subprocess with no DISPLAY: every figure
// of a smoke batch in each format and backend, a plan folder, physical sizes, the same files
// on 1, 2 and 3 threads (PDFs dated by SOURCE_DATE_EPOCH), and bad input exiting 2 with one
// line on stderr.
#include "render/render_test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include <stdlib.h>  // setenv

namespace surecover {
namespace {

namespace fs = std::filesystem;
using testing::run_surecover;
using testing::TempDir;

// A private copy of the smoke results (render writes into DIR/figures/).
fs::path copy_smoke(const TempDir& scratch) {
  const fs::path dir = scratch / "results";
  fs::copy(testing::smoke_results(), dir, fs::copy_options::recursive);
  fs::remove_all(dir / "figures");
  return dir;
}

// SOURCE_DATE_EPOCH for the child processes for as long as it lives.
class SourceDateEpoch {
 public:
  explicit SourceDateEpoch(const char* value) { ::setenv("SOURCE_DATE_EPOCH", value, 1); }
  ~SourceDateEpoch() { ::unsetenv("SOURCE_DATE_EPOCH"); }
  SourceDateEpoch(const SourceDateEpoch&) = delete;
  SourceDateEpoch& operator=(const SourceDateEpoch&) = delete;
};

std::set<std::string> expected_figures(const std::vector<std::string>& extensions) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> runs = {
      {"square", {"1.0", "3.0"}},
      {"l_shape", {"2.0", "4.0"}},
      {"two_rooms", {"1.0", "3.0"}},
      {"tiny_faces", {"1.0", "3.0"}}};
  std::set<std::string> names;
  for (const std::string& ext : extensions) {
    names.insert("coverage_ratio." + ext);
    for (const auto& [env, thetas] : runs) {
      names.insert("heatmap_" + env + "." + ext);
      for (const std::string& t : thetas) names.insert("run_" + env + "_theta_" + t + "." + ext);
    }
  }
  return names;
}

TEST(RenderCommand, RendersEveryFigureOfABatchInEveryFormatWithOsmesa) {
  TempDir scratch;
  const fs::path dir = copy_smoke(scratch);
  const auto o = run_surecover({"render", dir.string(), "--format", "png,svg,pdf", "--backend", "osmesa", "--width", "800"},
                               scratch);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.out.find("39 files"), std::string::npos) << o.out;
  EXPECT_EQ(scratch.entries(dir / "figures"), expected_figures({"png", "svg", "pdf"}));
  const testing::Image heat = testing::decode_png(testing::slurp(dir / "figures/heatmap_square.png"));
  EXPECT_EQ(heat.width, 800);
  const testing::Image chart = testing::decode_png(testing::slurp(dir / "figures/coverage_ratio.png"));
  EXPECT_EQ(chart.width, 800);
  EXPECT_EQ(chart.height, 480);
}

TEST(RenderCommand, DefaultsArePngAndSvgFromCairo) {
  TempDir scratch;
  const fs::path dir = copy_smoke(scratch);
  const auto o = run_surecover({"render", dir.string(), "--quiet", "--no-runs"}, scratch);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_TRUE(o.out.empty()) << o.out;
  std::set<std::string> expected;
  for (const std::string& name : expected_figures({"png", "svg"}))
    if (!name.starts_with("run_")) expected.insert(name);
  EXPECT_EQ(scratch.entries(dir / "figures"), expected);
  EXPECT_EQ(testing::decode_png(testing::slurp(dir / "figures/heatmap_l_shape.png")).width, 1600);
}

TEST(RenderCommand, RendersThePlanFolderOfOneRun) {
  TempDir scratch;
  const fs::path dir = scratch / "plan";
  fs::copy(testing::smoke_results() / "runs/two_rooms/theta_1.0", dir, fs::copy_options::recursive);
  const auto o = run_surecover({"render", dir.string(), "--envelope", "--path"}, scratch);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(scratch.entries(dir / "figures"),
            (std::set<std::string>{"run_two_rooms_door_theta_1.0.png", "run_two_rooms_door_theta_1.0.svg"}));  // the map's name
}

TEST(RenderCommand, SizesByDpiAndPhysicalWidth) {
  TempDir scratch;
  const fs::path dir = copy_smoke(scratch);
  const auto o = run_surecover({"render", dir.string(), "--format", "png,pdf", "--width-in", "3.5", "--dpi", "300"}, scratch);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(testing::decode_png(testing::slurp(dir / "figures/heatmap_square.png")).width, 1050);
  const std::string command = "pdfinfo '" + (dir / "figures/coverage_ratio.pdf").string() + "' > '" +
                              (scratch / "info.txt").string() + "'";
  ASSERT_EQ(std::system(command.c_str()), 0);
  EXPECT_NE(testing::slurp(scratch / "info.txt").find("Page size:       252 x 151.2 pts"), std::string::npos)
      << testing::slurp(scratch / "info.txt");
}

TEST(RenderCommand, TheFilesDoNotDependOnTheThreadCount) {
  // PNGs are drawn on the threads; SVGs and PDFs after them in a fixed order, as Cairo
  // names an SVG's surface by a count over the whole process (drawn alongside, they
  // differed). SOURCE_DATE_EPOCH fixes the PDFs' creation date (else the clock's second).
  const SourceDateEpoch date("1766577600");  // 2025-12-24 12:00:00 UTC
  TempDir scratch;
  std::map<int, std::map<std::string, std::string>> files;  // per thread count: name -> bytes
  for (const int threads : {1, 2, 3}) {
    const fs::path dir = scratch / ("results_" + std::to_string(threads));
    fs::copy(testing::smoke_results(), dir, fs::copy_options::recursive);
    fs::remove_all(dir / "figures");
    const auto o = run_surecover({"render", dir.string(), "--format", "png,svg,pdf", "--width", "600", "--threads",
                                  std::to_string(threads), "--quiet"},
                                 scratch);
    ASSERT_EQ(o.exit_code, 0) << o.err;
    for (const auto& entry : fs::directory_iterator(dir / "figures"))
      files[threads][entry.path().filename().string()] = testing::slurp(entry.path());
  }
  EXPECT_EQ(files[1].size(), 39u);
  for (const int threads : {2, 3}) {
    ASSERT_EQ(files[threads].size(), files[1].size()) << threads;
    for (const auto& [name, bytes] : files[1]) EXPECT_TRUE(files[threads][name] == bytes) << name << " with " << threads << " threads";
  }
  // The date is the one given (Cairo 1.16 writes it without PDF's optional "D:").
  EXPECT_NE(files[1]["coverage_ratio.pdf"].find("20251224120000Z)"), std::string::npos);
}

TEST(RenderCommand, AMalformedSourceDateEpochIsRefusedForPdfs) {
  TempDir scratch;
  const fs::path dir = copy_smoke(scratch);
  const SourceDateEpoch date("yesterday");
  const auto pdf = run_surecover({"render", dir.string(), "--format", "pdf", "--no-runs"}, scratch);
  const auto png = run_surecover({"render", dir.string(), "--format", "png", "--no-runs", "--quiet"}, scratch);
  EXPECT_EQ(pdf.exit_code, 2);
  EXPECT_NE(pdf.err.find("SOURCE_DATE_EPOCH: expected whole seconds since 1970-01-01 UTC, got 'yesterday'"),
            std::string::npos)
      << pdf.err;
  EXPECT_EQ(std::count(pdf.err.begin(), pdf.err.end(), '\n'), 1) << pdf.err;
  EXPECT_EQ(png.exit_code, 0) << png.err;  // only a PDF records a date
}

TEST(RenderCommand, BadInputExits2WithOneLine) {
  TempDir scratch;
  const fs::path dir = copy_smoke(scratch);
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"render", (scratch / "missing").string()}, "not a directory"},
      {{"render", scratch.path().string()}, "not a result directory"},
      {{"render", dir.string(), "--format", "png,gif"}, "--format: unknown figure format 'gif'"},
      {{"render", dir.string(), "--backend", "vulkan"}, "--backend: unknown render backend 'vulkan'"},
      {{"render", dir.string(), "--width", "10"}, "--width: must be 200 .. 16384 pixels"},
      {{"render", dir.string(), "--width", "800", "--width-in", "3"}, "give one of them"},
      {{"render", dir.string(), "--threads", "-1"}, "--threads: must be 0 (one per core) or more"},
  };
  for (const auto& [args, message] : cases) {
    const auto o = run_surecover(args, scratch);
    EXPECT_EQ(o.exit_code, 2) << args.back();
    EXPECT_NE(o.err.find(message), std::string::npos) << o.err;
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
  }
}

}  // namespace
}  // namespace surecover
