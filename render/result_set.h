// Purpose: the results a figure is drawn from, read back from a result directory (never
// planned again): a batch's DIR/manifest.json and DIR/runs/<env>/theta_<v>/, or the folder
// of one `surecover plan`.
#pragma once

#include "planner/geometry/polygon.h"

#include <filesystem>
#include <string>
#include <vector>

namespace surecover::render {

struct RunResult {
  std::string folder;           // run folder name, "theta_1.0"
  double theta_max_deg = 0.0;   // degrees
  double robot_radius = 0.0;    // metres
  double coverage_ratio = 0.0;  // ccr_area / free_area
  double ccr_area = 0.0;        // m^2
  Vec2 start{0.0, 0.0};         // the known start, metres
  MultiPolygon ccr;             // certainly covered region (ccr.wkt)
  MultiPolygon envelope;        // Theorem-2 envelope (envelope.wkt)
  // The nominal (error-free) execution: the start, then the midpoint of each step's
  // landing segment (`to` in plan.json). Empty unless read with nominal paths.
  std::vector<Vec2> nominal_path;
};

struct EnvironmentResult {
  std::string name;
  Polygon environment;                // W as planned (plan.json environment_wkt), metres
  std::vector<RunResult> runs;        // the successful runs, ascending theta_max
  std::vector<double> failed_thetas;  // runs recorded as failed (job.json), ascending
};

struct ResultSet {
  std::filesystem::path dir;
  bool single_plan = false;                   // DIR is one `surecover plan` output
  std::vector<EnvironmentResult> environments;  // config order (manifest.json), then by name

  // Every theta_max of a successful run, ascending, each once.
  std::vector<double> thetas() const;
};

// Reads DIR: a batch result (DIR/runs/, environment order from DIR/manifest.json when
// present) or a plan folder (DIR/plan.json). Runs whose job.json says failed are listed in
// failed_thetas. Throws io::InputError naming the file when DIR is neither, or a file of a
// successful run is missing or malformed. nominal_paths: also read each run's steps (plan.json
// can be tens of MB; without them the steps are skipped while parsing).
ResultSet read_result_dir(const std::filesystem::path& dir, bool nominal_paths);

// "1.0", "0.5", "2.25": theta_max as run folders and figure names spell it.
std::string theta_text(double theta_max_deg);

}  // namespace surecover::render
