// Purpose: DIR/index.html, the one-file summary of a batch result directory: metadata,
// coverage tables (environment x theta_max), the Fig. 10 chart and heat maps inlined,
// failed jobs with their errors, every run with links to its files.
#pragma once

#include "reports/result_input.h"

#include <filesystem>
#include <string>

namespace surecover::reports {

// The page for a result directory. Figures are read from DIR/figures/ (PNG preferred,
// else SVG) and inlined as data URIs; without them the page says so and shows the tables.
// Deterministic: the same directory gives the same bytes (times come from the manifest).
std::string index_html(const ResultInput& result);

struct ReportSummary {
  std::filesystem::path file;   // DIR/index.html
  std::size_t figures = 0;      // figures inlined
  std::size_t bytes = 0;
};

// Reads DIR and writes DIR/index.html atomically. Throws io::InputError naming the file
// that is missing, malformed or cannot be written.
ReportSummary write_index_html(const std::filesystem::path& dir);

}  // namespace surecover::reports
