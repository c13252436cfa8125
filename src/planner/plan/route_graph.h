// Purpose: the graph the tour router walks on: the segment graph's edges plus free
// relaxations between nested segments, its strongly connected components (LEMON), the
// nodes and arcs of each, and the lengths the router ranks edges by.
#pragma once

#include "planner/graph/segment_graph.h"

#include <cstddef>
#include <vector>

namespace surecover {

// What the router ranks edges by.
struct EdgeMeasures {
  std::vector<double> length;  // per edge: metres from the source's middle to the landing's middle
};

EdgeMeasures measure_edges(const SegmentGraph& g);

// The graph the tour walks on: every edge of the segment graph (arc e = edge e), then a
// relaxation from each node to every node holding it (the same face, its segment inside
// theirs, within `tolerance` metres): a robot known to be in a segment is in every segment
// holding it, so a step from any of those may follow without moving. Relaxations make no
// step of the plan.
struct RouteGraph {
  struct Arc {
    int tail = 0;
    int head = 0;
    long edge = -1;  // the segment graph's edge, or -1 for a relaxation
  };
  std::vector<Arc> arcs;
  std::vector<int> component;  // per node, numbered in topological order
  int components = 0;

  RouteGraph(const SegmentGraph& g, double tolerance);
  // Given arcs between nodes 0 .. nodes-1 (their `edge` indexes the lengths the walker is
  // given): for routing over graphs that no map made.
  RouteGraph(int nodes, std::vector<Arc> arcs);
};

// Per component of the route graph: its nodes and the arcs inside it.
struct ComponentLists {
  std::vector<std::vector<int>> nodes;
  std::vector<std::vector<std::size_t>> arcs;
  ComponentLists(const RouteGraph& r, std::size_t node_count);
};

}  // namespace surecover
