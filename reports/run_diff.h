// Purpose: what changed between two results of the same config (for example two planner
// versions): runs matched by (environment, theta_max), their coverage, steps, plan length,
// runtime and certainly covered area; runs only on one side; maps and parameters that
// differ, so a changed map is not taken for a planner change.
#pragma once

#include "reports/area_change.h"
#include "reports/result_input.h"

#include <optional>
#include <string>
#include <vector>

namespace surecover::reports {

struct DiffOptions {
  double tolerance = 0.005;  // a run regresses when its coverage ratio drops by more
  // ... or, when set, when its plan grows by more than this share of the old plan length
  // (0.1: more than 10 % longer; both runs ok, the old plan longer than 0 m).
  std::optional<double> length_tolerance;
  bool areas = true;         // compute gained/lost regions from the two ccr.wkt
};

struct RunDiff {
  SummaryRow old_row, new_row;
  // new - old; a failed run counts as ratio 0. Empty when neither side has a ratio.
  std::optional<double> ratio_change;
  std::optional<long long> steps_change;
  std::optional<double> length_change;   // metres
  std::optional<double> runtime_ratio;   // new wall time / old wall time (timings.csv)
  std::optional<AreaChange> area;        // both sides' ccr.wkt
  std::string area_note;                 // why there is no area (bare summary, failed run, ...)
  Polygon environment;                   // W (new side's plan.json, else old) when the regions differ
  MultiPolygon new_region;               // the new side's region when the regions differ
  bool coverage_regression = false;      // ratio dropped by more than the tolerance, or ok -> failed
  bool length_regression = false;        // plan longer than the length tolerance allows
  bool regression = false;               // either of the two
  bool changed = false;                  // any field of the two rows differs, or the region does
};

struct EnvironmentDiff {
  std::string name;
  std::string old_map_sha256, new_map_sha256;
  std::string old_parameters, new_parameters;  // JSON of the parameters
  bool map_changed() const { return old_map_sha256 != new_map_sha256; }
  bool parameters_changed() const { return old_parameters != new_parameters; }
};

struct Side {
  std::string label;          // the path as given
  std::string tool_version;   // from the manifest ("" when unknown)
  bool bare_summary = false;
};

struct DiffResult {
  Side old_side, new_side;
  double tolerance = 0.0;
  std::optional<double> length_tolerance;
  std::vector<RunDiff> runs;             // matched, in the new side's order
  std::vector<SummaryRow> only_old, only_new;
  std::vector<EnvironmentDiff> environments;  // present on both sides with a different map or parameters
  std::vector<std::string> notes;        // what could not be compared, and why

  std::size_t regressions() const;
  std::size_t changed() const;
  // Nothing differs: no changed run, no run on one side only, no environment change.
  bool identical() const;
};

// Compares two results. When options.areas and both are directories, compares each
// matched successful run's two ccr.wkt: byte-identical files mean no change; others are
// read and intersected, and W is read from plan.json for the picture. Throws
// io::InputError naming a malformed result file.
DiffResult diff_results(const ResultInput& old_result, const ResultInput& new_result, const DiffOptions& options);

// "maze, θmax 1.0°": how reports name a run.
std::string run_name(const SummaryRow& row);

}  // namespace surecover::reports
