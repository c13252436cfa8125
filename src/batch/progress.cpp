// Purpose: terminal progress bar and plain progress lines.
#include "batch/progress.h"

#include "io/number_format.h"

#include <cstdio>
#include <string>
#include <unistd.h>

namespace surecover::batch {
namespace {

std::string clock_text(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%ld:%02ld", s / 60, s % 60);
  return buffer;
}

}  // namespace

Progress::Progress(ProgressMode mode, std::size_t total)
    : mode_(mode), total_(total), start_(std::chrono::steady_clock::now()) {
  if (mode_ == ProgressMode::kAuto) mode_ = ::isatty(STDERR_FILENO) ? ProgressMode::kBar : ProgressMode::kLines;
}

void Progress::finished(const JobRecord& r, bool skipped) {
  const std::lock_guard lock(mutex_);
  ++finished_;
  const bool failed = r.status != "ok";
  if (failed) ++failed_;
  const std::string job = r.environment + " theta " + io::format_double(r.theta_max_deg) + ": ";
  const std::string failure = failed ? "FAILED: " + r.error : "";
  if (mode_ == ProgressMode::kQuiet) {
    if (failed) std::fprintf(stderr, "surecover batch: %s%s\n", job.c_str(), failure.c_str());
    return;
  }
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (mode_ == ProgressMode::kLines) {
    std::string line = "surecover batch: [" + std::to_string(finished_) + "/" + std::to_string(total_) + "] " + job;
    if (skipped) line += "up to date";
    else if (!failed) {
      char buffer[64];
      std::snprintf(buffer, sizeof buffer, "coverage %.4f, %.1f s", r.coverage_ratio, r.timings_s.count("wall") ? r.timings_s.at("wall") : 0.0);
      line += buffer;
    } else line += failure;
    std::fprintf(stderr, "%s\n", line.c_str());
    return;
  }
  // The bar is redrawn in place; a failure is printed on its own line above it (erasing the
  // bar first: "\r" then ANSI erase-line, this being a terminal).
  if (failed) std::fprintf(stderr, "\r\033[Ksurecover batch: %s%s\n", job.c_str(), failure.c_str());
  const int width = 30;
  const int filled = total_ ? static_cast<int>(width * finished_ / total_) : width;
  const double eta = finished_ ? elapsed / static_cast<double>(finished_) * static_cast<double>(total_ - finished_) : 0.0;
  std::fprintf(stderr, "\r[%s%s] %zu/%zu jobs, %zu failed, elapsed %s, ETA %s ",
               std::string(static_cast<std::size_t>(filled), '#').c_str(),
               std::string(static_cast<std::size_t>(width - filled), ' ').c_str(), finished_, total_,
               failed_, clock_text(elapsed).c_str(), clock_text(eta).c_str());
  std::fflush(stderr);
}

void Progress::done() {
  if (mode_ == ProgressMode::kBar) std::fprintf(stderr, "\n");
}

}  // namespace surecover::batch
