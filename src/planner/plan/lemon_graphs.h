// Purpose: the graph algorithms the tour router takes from LEMON (Debian liblemon-dev):
// strongly connected components, min-cost flow (network simplex) and shortest paths (Dijkstra), behind
// plain types. LEMON 1.3's maps do not compile as C++20 (std::allocator::construct is gone),
// so only lemon_graphs.cpp includes it and is built as C++17; this header stays C++17 too.
#pragma once

#include <memory>
#include <optional>
#include <vector>

namespace surecover::lemon_graphs {

// A directed arc between nodes 0 .. n-1 with an integer cost (millimetres for the router).
struct Arc {
  int tail = 0;
  int head = 0;
  long long cost = 0;
};

// Strongly connected components: the component of each node, numbered in topological
// order (no arc goes from a higher numbered component to a lower one); `count` receives
// how many there are. The numbering depends only on the arcs and their order (LEMON's on a
// SmartDigraph built from them in that order).
std::vector<int> strong_components(int nodes, const std::vector<Arc>& arcs, int* count);

// Min-cost flow over uncapacitated `arcs` meeting `supply` (the net outflow each node must
// send; they sum to zero): the flow on each arc, or nullopt when no flow meets them.
std::optional<std::vector<long long>> min_cost_flow(int nodes, const std::vector<Arc>& arcs,
                                                    const std::vector<long long>& supply);

struct Path {
  int target = -1;       // the node reached, -1 when none can be
  std::vector<int> arcs; // indices into the arcs, from a source to `target`
};

// Shortest paths over a fixed digraph, queried many times.
class ShortestPaths {
 public:
  ShortestPaths(int nodes, const std::vector<Arc>& arcs);
  ~ShortestPaths();
  ShortestPaths(const ShortestPaths&) = delete;
  ShortestPaths& operator=(const ShortestPaths&) = delete;

  // The cheapest path from any of `sources` to the nearest node with stop[node] != 0 that
  // is not itself a source (ties: LEMON's settling order, deterministic).
  Path to_nearest(const std::vector<int>& sources, const std::vector<char>& stop) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace surecover::lemon_graphs
