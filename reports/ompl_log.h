// Purpose: a batch as an OMPL benchmark log (DIR/ompl.log), the text format OMPL's
// Benchmark class writes and ompl_benchmark_statistics.py loads into a benchmark database
// (then Planner Arena). Mapping: the batch config is the experiment; each (environment,
// theta_max) job is one planner configuration with one run, whose properties are the
// job's results and times.
#pragma once

#include "reports/result_input.h"

#include <filesystem>
#include <string>

namespace surecover::reports {

// Run properties of every planner, in the order they are written (sorted by name, as
// OMPL writes them): "NAME TYPE" with TYPE one of BOOLEAN, INTEGER, REAL.
const std::vector<std::string>& ompl_run_properties();

// The log text. Needs the result directory's manifest (host, start, tool version) and reads
// each run's job.json for its phase times (a missing job.json leaves them empty). The
// planner-specific times are inherently different run to run; everything else is
// deterministic.
std::string ompl_log(const ResultInput& result);

// Reads DIR and writes DIR/ompl.log atomically; throws io::InputError naming the file.
std::filesystem::path write_ompl_log(const std::filesystem::path& dir);

}  // namespace surecover::reports
