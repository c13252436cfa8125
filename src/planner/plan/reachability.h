// Purpose: what Algorithm 1 needs of the graph: is a node reachable from the start node,
// can it reach the start node, and the paths there and back. Two implementations with
// identical answers: breadth-first search from and to the start (default) and the paper's
// all-pairs Floyd-Warshall matrix (reference). Paths are canonical so both agree: walking
// back from v, take the lowest-index edge whose tail is one hop closer to the start.
#pragma once

#include "planner/graph/segment_graph.h"

#include <vector>

namespace surecover {

class Reachability {
 public:
  static constexpr int kUnreachable = -1;

  // Hop distances by breadth-first search from and to `start`.
  static Reachability by_search(const SegmentGraph& graph, int start);
  // Hop distances read from the all-pairs matrix of floyd_warshall().
  static Reachability from_matrix(const SegmentGraph& graph, const std::vector<int>& hops,
                                  int start);

  bool from_start(int node) const { return dist_from_[static_cast<std::size_t>(node)] >= 0; }
  bool to_start(int node) const { return dist_to_[static_cast<std::size_t>(node)] >= 0; }
  // Edge indices of a shortest path start -> node and node -> start (empty at the start).
  std::vector<std::size_t> path_from_start(int node) const;
  std::vector<std::size_t> path_to_start(int node) const;

 private:
  void link_paths(const SegmentGraph& graph);
  int start_ = -1;
  std::vector<int> dist_from_;   // hops start -> v, or kUnreachable
  std::vector<int> dist_to_;     // hops v -> start, or kUnreachable
  std::vector<long> pred_edge_;  // canonical last edge of a shortest start -> v path
  std::vector<long> succ_edge_;  // canonical first edge of a shortest v -> start path
  const std::vector<Edge>* graph_edges_ = nullptr;
};

// All-pairs hop counts, row-major n x n, by Floyd-Warshall (O(n^3) time, O(n^2) memory);
// unreachable pairs hold a value > n.
std::vector<int> floyd_warshall(const SegmentGraph& graph);

}  // namespace surecover
