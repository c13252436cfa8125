// Purpose: stage 2 of the planner pipeline: which segments become graph nodes. "paper"
// places the layers of Table I on every face (Section VI-A); "adaptive" adds segments where
// the robot can really be: on faces shorter than every layer, at the corners where two
// faces meet, and where safe actions really land (adaptive_nodes.h). Both then build the
// edges the same way (SegmentGraph::build: the same safe-action test for every edge).
#pragma once

#include "planner/graph/graph_settings.h"
#include "planner/graph/segment_graph.h"

#include <cstddef>
#include <string>
#include <vector>

namespace surecover {

// How many nodes each mechanism placed.
struct GraphReport {
  std::size_t layer_nodes = 0;
  std::size_t face_nodes = 0;
  std::size_t corner_nodes = 0;
  std::size_t gap_nodes = 0;
  std::size_t landing_nodes = 0;
  std::size_t arc_nodes = 0;  // of the landing nodes, those on arcs of dC
  int landing_rounds = 0;  // rounds that added nodes
  std::size_t sources = 0;  // nodes whose out-edges were built (all, or those a given start reaches)
  // The nodes the given start does not reach were left out and more landing rounds placed
  // from those it reaches (AdaptiveGraphSettings::focus_below); the counts above then add
  // both placements' rounds.
  bool focused = false;
};

// The graph for a robot with heading error bound theta_max (radians) on `threads` threads.
// Deterministic: the same graph whatever the thread count. With `reach_from` (a known start
// state), only the nodes a robot starting there can reach get out-edges
// (GraphOptions::reach_from): the same plans from that start, for less work.
SegmentGraph build_graph(const RayShooter& rays, const GraphSettings& settings, double theta_max,
                         int threads, GraphReport* report = nullptr,
                         const std::optional<StateSegment>& reach_from = std::nullopt);

}  // namespace surecover
