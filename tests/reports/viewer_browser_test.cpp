// Purpose: a run's step viewer (reports/viewer_html.h) in headless Chromium: it loads with
// no console message, moving the slider to step k shows step k and the coverage after it
// (the page's number equals the exact area of the coverage progression), a screenshot at
// step k shows that much coverage, and play toggles.
#include "render/coverage_progression.h"
#include "render/palette.h"
#include "render/playback_style.h"
#include "render/plan_frame.h"
#include "reports/reports_test_support.h"

#include <gtest/gtest.h>
#include <libxml/HTMLparser.h>
#include <libxml/xpath.h>

#include <algorithm>
#include <cmath>
#include <fstream>

namespace surecover::testing {
namespace {

namespace fs = std::filesystem;

const fs::path& run() {
  static const fs::path dir = smoke_results() / "runs/two_rooms/theta_1.0";
  return dir;
}

// Attribute `name` of the first element `xpath` selects in the page.
std::string attribute(const std::string& html, const std::string& xpath, const char* name) {
  htmlDocPtr doc = htmlReadMemory(html.data(), static_cast<int>(html.size()), "page.html", "UTF-8",
                                  HTML_PARSE_NOERROR | HTML_PARSE_NOWARNING | HTML_PARSE_NONET);
  xmlXPathContextPtr ctx = xmlXPathNewContext(doc);
  xmlXPathObjectPtr found = xmlXPathEvalExpression(BAD_CAST xpath.c_str(), ctx);
  std::string value;
  if (found && found->nodesetval && found->nodesetval->nodeNr > 0) {
    xmlNodePtr node = found->nodesetval->nodeTab[0];
    xmlChar* v = name[0] == '#' ? xmlNodeGetContent(node) : xmlGetProp(node, BAD_CAST name);
    if (v) value = reinterpret_cast<const char*>(v);
    xmlFree(v);
  }
  xmlXPathFreeObject(found);
  xmlXPathFreeContext(ctx);
  xmlFreeDoc(doc);
  return value;
}

// A copy of the viewer with `script` run after the page's own, and its DOM after that.
std::string dom_after(const TempDir& scratch, const std::string& script, const std::string& hash, std::string* log_text) {
  std::string html = slurp(run() / "viewer.html");
  html.replace(html.rfind("</body>"), 7, "<script>" + script + "</script>\n</body>");
  const fs::path page = scratch / "viewer.html", dom = scratch / "dom.html", log = scratch / "chromium.log";
  std::ofstream(page) << html;
  EXPECT_EQ(run_chromium(scratch, "--window-size=1400,1000 --dump-dom 'file://" + page.string() + hash + "' > '" +
                                      dom.string() + "'", log), 0) << slurp(log);
  *log_text = slurp(log);
  return slurp(dom);
}

// A step where a block of the viewer's coverage ends, about a third into the plan.
std::size_t block_end(std::size_t steps) { return render::block_boundaries(steps, 200).at(66); }

TEST(ViewerBrowser, LoadsWithoutConsoleMessagesAndDrawsTheMap) {
  ASSERT_EQ(std::system("command -v chromium > /dev/null"), 0) << "chromium is not installed: run ci/setup";
  const TempDir scratch;
  const fs::path shot = scratch / "shot.png", log = scratch / "chromium.log";
  ASSERT_EQ(run_chromium(scratch, "--hide-scrollbars --window-size=1400,1000 --screenshot='" + shot.string() + "' 'file://" +
                                      (run() / "viewer.html").string() + "#step=4000' > /dev/null", log), 0) << slurp(log);
  for (const std::string& m : console_messages(slurp(log))) ADD_FAILURE() << "console message: " << m;
  const Image img = read_png_rgba(shot);
  ASSERT_EQ(img.width, 1400);
  std::size_t grey = 0, blue = 0;
  for (std::size_t i = 0; i + 3 < img.rgba.size(); i += 4) {
    grey += img.rgba[i] == 0xDD && img.rgba[i + 1] == 0xDD && img.rgba[i + 2] == 0xDD;
    blue += img.rgba[i] == 0x00 && img.rgba[i + 1] == 0x72 && img.rgba[i + 2] == 0xB2;
  }
  EXPECT_GT(grey, 1000u) << "W not drawn";
  EXPECT_GT(blue, 10000u) << "coverage not drawn";
}

TEST(ViewerBrowser, SliderToStepKShowsTheCoverageOfStepK) {
  const render::SavedPlan plan = render::read_saved_plan(run());
  const std::size_t k = block_end(plan.steps.size());
  // The union grown block by block as the viewer's data was: the same area to the bit.
  render::CoverageProgression progression(plan);
  for (const std::size_t b : render::block_boundaries(plan.steps.size(), 200))
    if (b <= k) progression.advance_to(b);
  const double expected = progression.current().area;
  const TempDir scratch;
  std::string log;
  const std::string dom = dom_after(
      scratch, "var s = document.getElementById('step-slider'); s.value = '" + std::to_string(k) +
                   "'; s.dispatchEvent(new Event('input'));", "", &log);
  EXPECT_TRUE(console_messages(log).empty()) << log;
  EXPECT_EQ(attribute(dom, "//*[@id='step-text']", "#"), render::grouped(k) + " of " + render::grouped(plan.steps.size()));
  EXPECT_EQ(attribute(dom, "//output[@id='coverage']", "data-step"), std::to_string(k));
  EXPECT_EQ(std::stod(attribute(dom, "//output[@id='coverage']", "data-area")), expected) << "the exact area after step k";
  char percent[32];
  std::snprintf(percent, sizeof percent, "%.2f %% of W", 100 * expected / plan.free_area);
  EXPECT_EQ(attribute(dom, "//output[@id='coverage']", "#").rfind(percent, 0), 0u) << attribute(dom, "//output[@id='coverage']", "#");
  EXPECT_EQ(attribute(dom, "//*[@id='coverage-note']", "#"), "exact after this step");
  // One step on, the number is still that of step k (the last block's end) and says so.
  const std::string next = dom_after(
      scratch, "document.getElementById('forward').click();", "#step=" + std::to_string(k), &log);
  EXPECT_EQ(attribute(next, "//*[@id='step-text']", "#"), render::grouped(k + 1) + " of " + render::grouped(plan.steps.size()));
  EXPECT_EQ(attribute(next, "//output[@id='coverage']", "data-step"), std::to_string(k));
  EXPECT_NE(attribute(next, "//*[@id='coverage-note']", "#").find("exact after step " + render::grouped(k)), std::string::npos);
}

TEST(ViewerBrowser, ScreenshotAtStepKShowsThatCoverage) {
  const render::SavedPlan plan = render::read_saved_plan(run());
  const std::size_t k = block_end(plan.steps.size());
  render::CoverageProgression progression(plan);
  const double area = progression.advance_to(k).area;
  const TempDir scratch;
  const std::string hash = "#step=" + std::to_string(k) + "&nostep";  // without the step's own layer
  std::string log;
  const std::string dom = dom_after(scratch, "", hash, &log);
  const double pixels_per_metre = std::stod(attribute(dom, "//canvas[@id='map']", "data-pixels-per-metre"));
  const fs::path shot = scratch / "shot.png";
  ASSERT_EQ(run_chromium(scratch, "--hide-scrollbars --window-size=1400,1000 --screenshot='" + shot.string() + "' 'file://" +
                                      (run() / "viewer.html").string() + hash + "' > /dev/null", scratch / "shot.log"), 0);
  const Image img = read_png_rgba(shot);
  // Coverage blue over W's grey, edge pixels by their share (as in the render tests).
  const render::Colour base = render::kUncovered, paint = render::kCoveredSoFar;
  const double b[3] = {base.r * 255, base.g * 255, base.b * 255};
  const double d[3] = {paint.r * 255 - b[0], paint.g * 255 - b[1], paint.b * 255 - b[2]};
  const double dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  double painted = 0.0;
  for (std::size_t i = 0; i + 3 < img.rgba.size(); i += 4) {
    const double v[3] = {img.rgba[i] - b[0], img.rgba[i + 1] - b[1], img.rgba[i + 2] - b[2]};
    const double t = std::clamp((v[0] * d[0] + v[1] * d[1] + v[2] * d[2]) / dd, 0.0, 1.0);
    const double r[3] = {v[0] - t * d[0], v[1] - t * d[1], v[2] - t * d[2]};
    if (r[0] * r[0] + r[1] * r[1] + r[2] * r[2] <= 24.0 * 24.0) painted += std::clamp((t - 0.1) / 0.8, 0.0, 1.0);
  }
  const double expected = area * pixels_per_metre * pixels_per_metre;
  // 3 %: the display simplification, the key's swatch (the same blue) and anti-aliasing.
  EXPECT_NEAR(painted, expected, 0.03 * expected);
}

TEST(ViewerBrowser, PlayTogglesAndKeysStep) {
  const TempDir scratch;
  std::string log;
  const std::string dom = dom_after(
      scratch, "document.getElementById('play').click();"
               "document.dispatchEvent(new KeyboardEvent('keydown', {key: ' '}));"
               "document.dispatchEvent(new KeyboardEvent('keydown', {key: 'ArrowRight'}));"
               "document.dispatchEvent(new KeyboardEvent('keydown', {key: 'ArrowRight'}));",
      "#step=10", &log);
  EXPECT_TRUE(console_messages(log).empty()) << log;
  EXPECT_EQ(attribute(dom, "//button[@id='play']", "#"), "Play") << "played, then paused by the space bar";
  EXPECT_EQ(attribute(dom, "//*[@id='step-text']", "#").rfind("12 of ", 0), 0u) << "two steps on from step 10";
}

TEST(ViewerBrowser, StepsOnSubArcsAreDrawnWithoutConsoleMessages) {
  // Every step that starts or lands on a sub-arc (drawn as an arc about its centre), shown
  // in turn by the slider.
  const render::SavedPlan plan = render::read_saved_plan(run());
  std::string script = "var s = document.getElementById('step-slider');";
  std::size_t shown = 0;
  for (std::size_t k = 0; k < plan.steps.size() && shown < 40; ++k)
    if (plan.steps[k].from_arc_centre || plan.steps[k].to_arc_centre) {
      script += "s.value = '" + std::to_string(k + 1) + "'; s.dispatchEvent(new Event('input'));";
      ++shown;
    }
  ASSERT_GT(shown, 0u) << "this run has steps on sub-arcs";
  const TempDir scratch;
  std::string log;
  dom_after(scratch, script, "", &log);
  EXPECT_TRUE(console_messages(log).empty()) << log;
}

}  // namespace
}  // namespace surecover::testing
