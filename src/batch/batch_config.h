// Purpose: the batch configuration (configs/README.md documents the schema): which maps,
// which error bounds, which robot and graph parameters, where results go.
#pragma once

#include "io/grid_map_settings.h"
#include "planner/graph/graph_settings.h"
#include "planner/plan/route_settings.h"
#include "planner/geometry/vec2.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace surecover::batch {

// One environment of the sweep with its resolved parameters (overrides applied).
struct EnvironmentSpec {
  std::string name;                  // unique in the config; names the result folder
  std::filesystem::path map;         // absolute or relative to the working directory
  std::optional<Vec2> start;         // known start state, metres
  double radius = 0.3;               // robot radius rho, metres
  std::vector<Layer> layers;         // segment layers
  GraphKind graph = GraphKind::kAdaptive;                      // graph builder
  double node_budget = AdaptiveGraphSettings{}.node_budget;   // adaptive: nodes per layer node
  std::size_t max_edges = AdaptiveGraphSettings{}.max_edges;   // adaptive: the node budget's edge limit
  RouteSettings route;               // router, tolerance, budgets
  std::vector<double> theta_max_deg; // error bounds, degrees, ascending, unique
  io::GridMapSettings grid;          // how a ROS or Moving AI map becomes W (checked)
};

// The figures the batch draws after planning (output.figures; render/README.md). Names are
// checked here; the command turns them into render options.
struct FigureSettings {
  bool enabled = true;
  std::vector<std::string> formats{"png", "svg"};  // of png, svg, pdf; no duplicates
  std::string backend = "cairo";                    // of the PNGs: cairo or osmesa
  int width_px = 1600;                              // 200 .. 16384
  double dpi = 200.0;                               // sets the page size of SVG and PDF
  bool run_figures = true;                          // one picture per run, not only per environment
  bool envelope = false;                            // outline of the overlay run's Theorem-2 envelope
  bool path = false;                                // the overlay run's nominal path
};

// The clips the batch writes after its figures (output.animations; off by default): one
// per successful run, runs/<env>/theta_<v>/animation.<format>, as `surecover animate`
// writes them (render/README.md). Checked here with the same ranges as the command's
// options; the command turns them into animation options.
struct AnimationSettings {
  bool enabled = false;
  std::string format = "mp4";  // mp4 or gif
  int fps = 0;                 // 1 .. 60 (GIF: 1 .. 50); 0: 25 for MP4, 10 for GIF
  double duration_s = 0.0;     // (0, 3600] seconds; 0: 0.25 s a step, 10 .. 60 s
  int width_px = 0;            // even, 200 .. 3840; 0: 1280 for MP4, 720 for GIF
};

struct BatchConfig {
  std::string name;
  std::filesystem::path file;        // the config file as given
  std::string sha256;                // of the text read (the manifest's config hash)
  std::vector<EnvironmentSpec> environments;
  std::optional<std::filesystem::path> output_dir;  // resolved against the config's folder
  FigureSettings figures;
  AnimationSettings animations;
  bool viewers = true;  // output.viewers: the report's step viewer of every run
};

// Reads and checks a config. Paths inside are relative to the config file's folder.
// Throws io::InputError "FILE:LINE:COL: KEY: problem" for malformed YAML, unknown keys,
// wrong types, missing required keys and out-of-range values.
BatchConfig read_batch_config(const std::filesystem::path& file);

// The same from text; `file` names the source and anchors relative paths.
BatchConfig parse_batch_config(const std::string& text, const std::filesystem::path& file);

}  // namespace surecover::batch
