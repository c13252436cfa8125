// Purpose: `surecover report RESULT_DIR` (DIR/index.html, the runs' step viewers and DIR/ompl.log) and
// `surecover diff OLD NEW` (what changed between two results; exit 1 on a regression), and
// the reports the batch and merge write after their figures.
#pragma once

#include <CLI/CLI.hpp>

#include <filesystem>

namespace surecover::cli {

void add_report_command(CLI::App& app, int& exit_code);
void add_diff_command(CLI::App& app, int& exit_code);

// Writes DIR/ompl.log, with `viewers` the step viewer of every run
// (runs/<env>/theta_<v>/viewer.html, on `threads` threads; 0: all cores) and DIR/index.html
// of a finished result directory. false, with one error line on stderr ("WHAT: error:
// report: ..."), when they cannot be written; the results stay as they are.
bool write_reports(const char* what, const std::filesystem::path& dir, bool quiet, int threads, bool viewers);

}  // namespace surecover::cli
