// Purpose: progress of a batch on stderr: a bar with counts and ETA on a terminal, one
// plain line per finished job otherwise (CI logs), or nothing; a failed job's one-line
// error always.
#pragma once

#include "batch/job_record.h"

#include <chrono>
#include <mutex>

namespace surecover::batch {

// kQuiet hides progress, not failures: every mode prints a failed job's error line.
enum class ProgressMode { kAuto, kBar, kLines, kQuiet };

class Progress {
 public:
  // kAuto picks kBar when stderr is a terminal, else kLines.
  Progress(ProgressMode mode, std::size_t total);
  // Thread-safe.
  void finished(const JobRecord& record, bool skipped);
  void done();

 private:
  ProgressMode mode_;
  std::size_t total_;
  std::size_t finished_ = 0;
  std::size_t failed_ = 0;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
};

}  // namespace surecover::batch
