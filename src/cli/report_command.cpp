// Purpose: the report and diff subcommands.
#include "cli/report_command.h"

#include "batch/batch_runner.h"
#include "cli/exit_codes.h"
#include "io/atomic_file.h"
#include "io/input_error.h"
#include "reports/diff_html.h"
#include "reports/diff_markdown.h"
#include "reports/index_html.h"
#include "reports/ompl_log.h"
#include "reports/run_diff.h"
#include "reports/viewer_html.h"

#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

namespace surecover::cli {
namespace {

namespace fs = std::filesystem;

struct DiffArgs {
  std::string old_path;
  std::string new_path;
  double tolerance = 0.005;
  std::optional<double> length_tolerance;
  std::string html;
  std::string markdown;
  bool no_area = false;
  bool quiet = false;
};

int run_diff_command(const DiffArgs& args) {
  try {
    if (!std::isfinite(args.tolerance) || args.tolerance < 0.0 || args.tolerance >= 1.0)
      throw io::InputError("--tolerance: expected a coverage ratio in [0, 1), got " + std::to_string(args.tolerance));
    if (args.length_tolerance && (!std::isfinite(*args.length_tolerance) || *args.length_tolerance < 0.0))
      throw io::InputError("--length-tolerance: expected a share of the old plan length >= 0 (0.1: 10 % longer), got " +
                           std::to_string(*args.length_tolerance));
    const reports::ResultInput old_result = reports::read_result_input(args.old_path);
    const reports::ResultInput new_result = reports::read_result_input(args.new_path);
    reports::DiffOptions options;
    options.tolerance = args.tolerance;
    options.length_tolerance = args.length_tolerance;
    options.areas = !args.no_area;
    const reports::DiffResult diff = reports::diff_results(old_result, new_result, options);
    if (!args.markdown.empty()) io::write_file_atomically(args.markdown, reports::diff_markdown(diff));
    if (!args.html.empty()) io::write_file_atomically(args.html, reports::diff_html(diff));
    if (!args.quiet) std::cout << reports::diff_text(diff);
    return diff.regressions() > 0 ? kExitFailure : kExitOk;
  } catch (const io::InputError& e) {
    std::cerr << "surecover diff: error: " << io::one_line(e.what()) << "\n";
    return kExitBadInput;
  }
}

}  // namespace

bool write_reports(const char* what, const fs::path& dir, bool quiet, int threads, bool viewers) {
  try {
    const auto t0 = std::chrono::steady_clock::now();
    reports::write_ompl_log(dir);
    // The viewers first: the index links those that exist.
    const reports::ViewerSummary v =
        viewers ? reports::write_run_viewers(reports::read_result_input(dir),
                                             threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency())))
                : reports::ViewerSummary{};
    const reports::ReportSummary s = reports::write_index_html(dir);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!quiet)
      std::cout << what << ": report (" << s.figures << " figures inlined, " << (s.bytes + 1023) / 1024 << " KB), "
                << v.files.size() << " step viewers (" << (v.bytes + 1023) / 1024 << " KB) and OMPL log in " << seconds
                << " s -> " << s.file.string() << "\n";
    return true;
  } catch (const std::exception& e) {  // io::InputError, or a figure that cannot be drawn
    std::cerr << what << ": error: report: " << io::one_line(e.what()) << "\n";
    return false;
  }
}

void add_report_command(CLI::App& app, int& exit_code) {
  auto dir = std::make_shared<std::string>();
  auto quiet = std::make_shared<bool>(false);
  auto no_viewers = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("report", "Write RESULT_DIR/index.html (one self-contained page), a step viewer per run "
                                               "(runs/<env>/theta_<v>/viewer.html) and RESULT_DIR/ompl.log");
  cmd->add_option("dir", *dir, "Result directory of surecover batch or merge (or the folder of one surecover plan: its "
                              "step viewer only)")->required();
  cmd->add_flag("--quiet", *quiet, "No output but errors");
  cmd->add_flag("--no-viewers", *no_viewers, "Do not write the runs' step viewers (also off when the config's output.viewers is false)");
  cmd->callback([dir, quiet, no_viewers, &exit_code] {
    std::error_code ec;
    if (!fs::is_directory(*dir, ec)) {
      std::cerr << "surecover report: error: " << *dir << ": not a directory\n";
      exit_code = kExitBadInput;
      return;
    }
    // The folder of one `surecover plan`: only its step viewer.
    if (fs::exists(fs::path(*dir) / "plan.json", ec) && !fs::exists(fs::path(*dir) / "summary.csv", ec)) {
      if (*no_viewers) {
        std::cerr << "surecover report: error: --no-viewers: " << *dir << " is one plan's folder: its report is its viewer\n";
        exit_code = kExitBadInput;
        return;
      }
      try {
        const auto t0 = std::chrono::steady_clock::now();
        const fs::path page = reports::write_run_viewer(*dir, "");
        if (!*quiet)
          std::cout << "surecover report: step viewer (" << (fs::file_size(page, ec) + 1023) / 1024 << " KB) in "
                    << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s -> "
                    << page.string() << "\n";
        exit_code = kExitOk;
      } catch (const io::InputError& e) {
        std::cerr << "surecover report: error: " << io::one_line(e.what()) << "\n";
        exit_code = kExitBadInput;
      }
      return;
    }
    // An unreadable result directory is bad input; the page is written only when it reads.
    bool viewers = !*no_viewers;
    try {
      reports::read_result_input(*dir);
      viewers = viewers && batch::viewers_setting_of(*dir);
    } catch (const io::InputError& e) {
      std::cerr << "surecover report: error: " << io::one_line(e.what()) << "\n";
      exit_code = kExitBadInput;
      return;
    }
    exit_code = write_reports("surecover report", *dir, *quiet, 0, viewers) ? kExitOk : kExitBadInput;
  });
}

void add_diff_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<DiffArgs>();
  CLI::App* cmd = app.add_subcommand("diff", "Compare two results (directories or summary.csv); exit 1 when a run lost coverage (or, with --length-tolerance, its plan grew)");
  cmd->add_option("old", args->old_path, "Old result directory or summary.csv")->required();
  cmd->add_option("new", args->new_path, "New result directory or summary.csv")->required();
  cmd->add_option("--tolerance", args->tolerance, "Largest drop of a run's coverage ratio that is not a regression")
      ->capture_default_str();
  cmd->add_option("--length-tolerance", args->length_tolerance,
                  "Also a regression: a run's plan longer than the old one by more than this share of it (0.1: 10 %)");
  cmd->add_option("--html", args->html, "Also write the diff as a self-contained HTML page with pictures");
  cmd->add_option("--markdown", args->markdown, "Also write the diff as markdown (CI job summary, pull-request comment)");
  cmd->add_flag("--no-area", args->no_area, "Do not compare the certainly covered regions (ccr.wkt)");
  cmd->add_flag("--quiet", args->quiet, "Nothing on stdout; the exit status tells");
  cmd->callback([args, &exit_code] { exit_code = run_diff_command(*args); });
}

}  // namespace surecover::cli
