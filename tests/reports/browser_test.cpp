// Purpose: the smoke batch's index.html opened in headless Chromium (Debian package
// `chromium`, from ci/setup): it renders (the screenshot is not blank and shows the
// inlined figures' colours), the page logs nothing to the console (no script errors), and
// its tables sort when a heading is clicked.
#include "reports/reports_test_support.h"

#include <gtest/gtest.h>
#include <png.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>

namespace surecover::testing {
namespace {

namespace fs = std::filesystem;

TEST(Browser, HeadlessChromiumRendersThePageWithoutConsoleErrors) {
  ASSERT_EQ(std::system("command -v chromium > /dev/null"), 0) << "chromium is not installed: run ci/setup";
  const fs::path page = smoke_results() / "index.html";
  const TempDir scratch;
  const fs::path shot = scratch / "shot.png";
  const fs::path log = scratch / "chromium.log";
  ASSERT_EQ(run_chromium(scratch, "--hide-scrollbars --window-size=1280,3600 --screenshot='" + shot.string() + "' 'file://" +
                                  page.string() + "' > /dev/null", log), 0)
      << slurp(log);
  // Chromium logs every console message of the page (console.log, errors, uncaught
  // exceptions) as "...:CONSOLE(...)": the page must log none.
  const std::string messages = slurp(log);
  for (const std::string& m : console_messages(messages)) ADD_FAILURE() << "console message: " << m;
  EXPECT_EQ(messages.find("Uncaught"), std::string::npos);

  const Image img = read_png_rgba(shot);
  ASSERT_EQ(img.width, 1280);
  ASSERT_EQ(img.height, 3600);  // tall enough for the first heat maps below the tables
  // Not blank: a good share of non-white pixels (text, tables, figures), and colours of
  // the viridis heat maps (saturated pixels), which only the inlined figures bring.
  std::size_t ink = 0, coloured = 0;
  for (std::size_t i = 0; i + 3 < img.rgba.size(); i += 4) {
    const int r = img.rgba[i], g = img.rgba[i + 1], b = img.rgba[i + 2];
    if (r < 240 || g < 240 || b < 240) ++ink;
    if (std::max({r, g, b}) - std::min({r, g, b}) > 80) ++coloured;
  }
  const double pixels = static_cast<double>(img.width) * img.height;
  EXPECT_GT(ink / pixels, 0.03) << ink;
  EXPECT_GT(coloured / pixels, 0.005) << coloured;
}

TEST(Browser, ClickingAHeadingSortsTheRunTable) {
  ASSERT_EQ(std::system("command -v chromium > /dev/null"), 0) << "chromium is not installed: run ci/setup";
  const TempDir scratch;
  // The page with a click on the coverage_ratio heading of the run table once it loaded
  // (after the page's own script), then the DOM as it is.
  std::string html = slurp(smoke_results() / "index.html");
  const std::string click =
      "<script>document.querySelectorAll('#runs thead th')[4].click();</script>\n</body>";
  html.replace(html.rfind("</body>"), 7, click);
  const fs::path page = scratch / "index.html";
  std::ofstream(page) << html;
  const fs::path dom = scratch / "dom.html";
  const fs::path log = scratch / "chromium.log";
  ASSERT_EQ(run_chromium(scratch, "--dump-dom 'file://" + page.string() + "' > '" + dom.string() + "'", log), 0) << slurp(log);
  const auto before = html_table(html, "runs");
  const auto after = html_table(slurp(dom), "runs");
  ASSERT_EQ(after.size(), before.size());
  std::vector<double> ratios;
  for (const auto& row : after) ratios.push_back(std::stod(row.at(4)));
  EXPECT_TRUE(std::is_sorted(ratios.begin(), ratios.end())) << "run table not sorted by coverage ratio";
  // The summary.csv order is by environment, not by ratio: the click changed it.
  std::vector<double> original;
  for (const auto& row : before) original.push_back(std::stod(row.at(4)));
  EXPECT_FALSE(std::is_sorted(original.begin(), original.end()));
  EXPECT_EQ(slurp(log).find("CONSOLE"), std::string::npos) << slurp(log);
}

}  // namespace
}  // namespace surecover::testing
