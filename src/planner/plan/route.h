// Purpose: stage 4 of the planner pipeline: the router turns the graph and its edges'
// regions into the sequence of edges the robot crosses. Two routers: the paper's
// Algorithm 1 (forays that return to the start) and the tour router (route_tour.h).
#pragma once

#include "planner/plan/edge_regions.h"
#include "planner/plan/route_settings.h"
#include "planner/plan/start_choice.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace surecover {

// Everything a router reads.
struct RouteInputs {
  const ConditionedMap& map;
  const SegmentGraph& graph;
  const GraphComponents& components;
  const EdgeRegions& regions;
  const StartChoice& start;
  std::function<CoverageTracker()> new_tracker;  // empty tracker over W (fresh for every trial)
  double theta_max = 0.0;                        // radians
  double coverage_grid = 0.01;                   // metres between the tracker's sample points
  int threads = 1;
};

struct Route {
  int start_node = -1;                // node the walk starts from (-1: none)
  std::vector<std::size_t> steps;     // edge indices in execution order (after start.first_step)
  std::vector<std::size_t> crossed;   // distinct edges, in order of first crossing
  // The route's tracker's covered samples after each of `crossed`, when the router kept
  // them (the paper's: its foray loop marks every crossed edge anyway); else empty.
  std::vector<std::size_t> covered;
  int forays = 0;                     // paper: forays; tour: chosen edges
  std::size_t covered_samples = 0;    // the tracker's covered samples after the route
  std::vector<int> components;        // tour: strongly connected components visited, in order
  double all_pairs_s = 0.0;           // paper reference: seconds of Floyd-Warshall
  std::string start_rule;             // how the router chose the start, in words ("": the start stage's rule)
};

}  // namespace surecover
