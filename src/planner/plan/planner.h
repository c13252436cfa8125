// Purpose: the planner's entry point: from W and the robot's parameters to a plan that
// guarantees coverage of a region, with the statistics of the search. No I/O. The plan is
// made by a pipeline of named stages (docs/ARCHITECTURE.md): conditioned map (C and its ray
// shooter) -> graph builder (paper | adaptive) -> edge regions -> router (paper | tour).
#pragma once

#include "planner/geometry/environment.h"
#include "planner/graph/graph_builder.h"
#include "planner/plan/plan_step.h"
#include "planner/plan/route.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace surecover {

struct PlannerOptions {
  double robot_radius = 0.3;               // rho, metres (> 0)
  double theta_max = 0.017453292519943295;  // error bound, radians, in (0, pi/2)
  GraphSettings graph;                     // which nodes: builder, layers, adaptive limits
  RouteSettings route;                     // which walk: router, tolerance, budgets
  double min_gain = 1e-4;                  // m^2: an edge "adds coverage" above this
  double coverage_grid = 0.01;             // metres between the sample points that estimate it
  int points_per_circle = 64;              // inscribed-polygon resolution of stadia
  int envelope_points_per_circle = 256;    // resolution of the Theorem-2 erosion
  std::optional<Vec2> start;               // known start on dC; default: chosen (below)
  // The paper's literal variant: the paper graph and Algorithm 1 whatever `graph` and
  // `route` say, with Floyd-Warshall reachability and the union grown edge by edge.
  bool reference = false;
  int threads = 1;                         // worker threads; results do not depend on it
  int start_candidates = 3;                // largest SCCs tried when choosing the start
};

// Throws std::invalid_argument naming the offending option.
void validate_options(const PlannerOptions& options);

// The builder and router a run really uses (`reference` forces the paper's).
GraphKind effective_graph(const PlannerOptions& options);
RouterKind effective_router(const PlannerOptions& options);

// The certainly covered region is the union of Theorem-1 polygons built with radius
// rho - kRegionMarginPerSize x (the map's bounding-box size): a conservative margin against
// the rounding of the polygon clip and union (planner.cpp). 1e-6: 30 um on a 30 m map.
inline constexpr double kRegionMarginPerSize = 1e-6;

struct PlanResult {
  Vec2 start;                  // known start state, on dC
  int start_node = -1;         // graph node the route starts from (-1: none)
  std::string start_rule;      // how the start was chosen, in words
  std::vector<PlanStep> steps;
  MultiPolygon ccr;            // certainly covered region
  MultiPolygon envelope;       // Theorem-2 envelope
  double ccr_area = 0.0;       // m^2
  double free_area = 0.0;      // area of W, m^2
  double envelope_area = 0.0;  // m^2
  double coverage_ratio = 0.0; // ccr_area / free_area
  double plan_length = 0.0;    // metres driven by the nominal (error-free) execution
  // plan_length / (ccr_area / 2 rho): how much longer than a lawnmower path over the CCR
  double lawnmower_ratio = 0.0;
  // Nominal metres after which 90 % / 99 % of the final CCR is certainly covered
  // (estimated on the coverage grid).
  double length_to_90 = 0.0;
  double length_to_99 = 0.0;
  std::vector<CoveragePoint> coverage_curve;  // at most ~200 points, the last one the plan's end
  GraphKind graph = GraphKind::kAdaptive;     // the builder used
  RouterKind router = RouterKind::kTour;      // the router used
  GraphReport graph_report;                   // nodes per mechanism
  int forays = 0;              // paper router: forays (0 for the tour)
  std::size_t chosen_edges = 0;  // tour: the edges chosen for coverage (0 for the paper router)
  std::size_t components_visited = 0;  // tour: strongly connected components walked through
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
