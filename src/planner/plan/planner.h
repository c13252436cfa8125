// Purpose: the planner's entry point: from W and the robot's parameters to a plan that
// guarantees coverage of a region, with the statistics of the search. No I/O.
#pragma once

#include "planner/geometry/environment.h"
#include "planner/graph/layers.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace surecover {

struct PlannerOptions {
  double robot_radius = 0.3;               // rho, metres (> 0)
  double theta_max = 0.017453292519943295;  // error bound, radians, in (0, pi/2)
  std::vector<Layer> layers = table_one_layers();
  double min_gain = 1e-4;                  // m^2: an edge "adds coverage" above this
  double coverage_grid = 0.01;             // metres between the sample points that estimate it
  int points_per_circle = 64;              // inscribed-polygon resolution of stadia
  int envelope_points_per_circle = 256;    // resolution of the Theorem-2 erosion
  std::optional<Vec2> start;               // known start on dC; default: chosen (below)
  bool reference = false;                  // the paper's literal Floyd-Warshall variant
  int threads = 1;                         // worker threads; results do not depend on it
  int start_candidates = 3;                // largest SCCs tried when choosing the start
};

// Throws std::invalid_argument naming the offending option.
void validate_options(const PlannerOptions& options);

struct PlanStep {
  double u = 0.0;   // commanded heading, radians CCW from +x
  Vec2 from_p, from_q;  // possible states before the step (the source node's segment, a
                        // superset of the exact set; [x, x] for a known start)
  Vec2 to_p, to_q;      // possible states after the step
};

// The certainly covered region is the union of Theorem-1 polygons built with radius
// rho - kRegionMarginPerSize x (the map's bounding-box size): a conservative margin against
// the rounding of the polygon clip and union (planner.cpp). 1e-6: 30 um on a 30 m map.
inline constexpr double kRegionMarginPerSize = 1e-6;

struct PlanResult {
  Vec2 start;                  // known start state, on dC
  int start_node = -1;         // graph node the forays start from (-1: none)
  std::string start_rule;      // how the start was chosen, in words
  std::vector<PlanStep> steps;
  MultiPolygon ccr;            // certainly covered region
  MultiPolygon envelope;       // Theorem-2 envelope
  double ccr_area = 0.0;       // m^2
  double free_area = 0.0;      // area of W, m^2
  double envelope_area = 0.0;  // m^2
  double coverage_ratio = 0.0; // ccr_area / free_area
  double plan_length = 0.0;    // metres driven by the nominal (error-free) execution
  int forays = 0;
  std::size_t nodes = 0;
  std::size_t edges = 0;
  std::size_t start_component_nodes = 0;  // size of the start node's SCC
  std::size_t regions_built = 0;
  double cspace_area = 0.0;
  std::size_t cspace_faces = 0;
  std::size_t cspace_arcs = 0;
  int cspace_components = 0;
  std::map<std::string, double> timings_s;  // wall seconds per phase, and "total"
  std::map<std::string, double> peak_rss_mib;  // process peak resident MiB at the end of each phase
};

// Plans coverage of `environment`. Throws GeometryError (empty C, start off dC) and
// std::invalid_argument (bad options).
PlanResult plan_coverage(const Environment& environment, const PlannerOptions& options);

}  // namespace surecover
