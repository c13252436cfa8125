// Purpose: helpers of the reports tests: the shared smoke batch, running build/surecover,
// copying a result directory, and reading the HTML table cells with libxml2.
#pragma once

#include "batch/batch_test_support.h"

#include <filesystem>
#include <string>
#include <vector>

namespace surecover::testing {

// configs/smoke.yaml planned once into the build tree (under a lock, --resume), with its
// figures, index.html and ompl.log. Shared by the test processes; never modify it: copy it.
const std::filesystem::path& smoke_results();

// A copy of `from` at `to` (recursive).
void copy_tree(const std::filesystem::path& from, const std::filesystem::path& to);

// Cell texts of the rows of the <tbody> of the table with id `table_id` in an HTML page
// (parsed by libxml2's HTML parser); fails the test when there is no such table.
std::vector<std::vector<std::string>> html_table(const std::string& html, const std::string& table_id);

// Number of nodes an XPath expression selects in the page.
int html_count(const std::string& html, const std::string& xpath);

// A PNG (a browser's screenshot) as 8-bit RGBA; width 0 when it cannot be read.
struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgba;
};
Image read_png_rgba(const std::filesystem::path& file);

// `chromium --headless` with the flags every browser test passes (--no-sandbox
// --disable-gpu --disable-background-networking --no-first-run, a profile in `scratch`,
// console messages logged to stderr) and `args`; its stderr goes to `log`. The exit status.
int run_chromium(const TempDir& scratch, const std::string& args, const std::filesystem::path& log);

// The page's console messages (Chromium logs each as "...:CONSOLE(...)") in a log.
std::vector<std::string> console_messages(const std::string& log);

}  // namespace surecover::testing
