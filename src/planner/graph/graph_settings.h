// Purpose: which graph the planner builds (graph_builder.h) and its limits: plain settings,
// with no geometry, for the readers of configs and command lines.
#pragma once

#include "planner/graph/layers.h"

#include <cstddef>
#include <string>
#include <vector>

namespace surecover {

enum class GraphKind { kPaper, kAdaptive };

// "paper" / "adaptive"; parse_graph_kind throws std::invalid_argument naming the choices.
std::string graph_kind_name(GraphKind kind);
GraphKind parse_graph_kind(const std::string& name);

// The range of AdaptiveGraphSettings::max_edges.
inline constexpr std::size_t kMinMaxEdges = 10000;
inline constexpr std::size_t kMaxMaxEdges = 100000000;

struct AdaptiveGraphSettings {
  // At most this many nodes per layer node (the paper graph's size), and never fewer than
  // `min_extra_nodes` more than it: the limit that keeps time and memory bounded.
  double node_budget = 3.0;
  std::size_t min_extra_nodes = 2000;
  // And no more nodes than make about this many edges: a graph's edges grow with the square
  // of its nodes on the same faces, estimated from a sample of the first nodes' edges.
  // In [kMinMaxEdges, kMaxMaxEdges]. Not a bound on the final graph: the landing nodes it
  // admits may have more edges each than the sample's.
  std::size_t max_edges = 600000;
  int landing_rounds = 4;        // rounds of landing segments (0: none)
  double min_segment = 0.02;     // metres: the shortest segment placed
  bool face_segments = true;     // faces shorter than the smallest layer get segments
  bool corner_segments = true;   // short segments ending where two faces meet
  bool gap_segments = true;      // wall stretches whose cone passes an opening narrower than the largest layer
  bool arc_segments = true;      // landing segments on arcs of dC (the robot at a corner)
  // Arc nodes are placed beyond the node budget: each round at most this share of the
  // face nodes it may add.
  double arc_share = 1.0;
  // Each landing round after the first may add this share of the nodes the round before
  // added, beyond the budget (so that later rounds happen when the first fills it).
  double later_round_extra = 0.25;
  // With a given start: when it reaches less than this share of the nodes placed before
  // the landing rounds, the nodes it does not reach are left out and more landing rounds
  // from those it reaches spend their budget, where the robot can be (0: never). In [0, 1].
  double focus_below = 0.5;
};

struct GraphSettings {
  GraphKind kind = GraphKind::kAdaptive;
  std::vector<Layer> layers = table_one_layers();  // both builders place them
  AdaptiveGraphSettings adaptive;
};

// Throws std::invalid_argument naming the setting.
void validate_graph_settings(const GraphSettings& settings);

}  // namespace surecover
