// Purpose: the order of the tour inside one strongly connected component of the route
// graph: a directed rural postman path from where the walk enters to where it must leave,
// crossing every chosen edge (or one of its alternatives): a min-cost flow balances the
// chosen edges with the cheapest deadheading (LEMON's network simplex), shortest paths
// join what it leaves apart (LEMON's Dijkstra), and an Euler path of the result that takes
// the required arcs in the order asked where it is free to (plan/euler_path.h) is the
// walk. LEMON stays behind plan/lemon_graphs.h.
#pragma once

#include "planner/plan/lemon_graphs.h"
#include "planner/plan/route_graph.h"

#include <cstddef>
#include <memory>
#include <vector>

namespace surecover {

// A chosen arc the walk must cross: any of `alternatives` will do (edges from the same
// source with nearly the same heading, landing in different nodes that hold the same
// image); the flow picks the one whose landing node needs the least deadheading.
struct Required {
  std::size_t arc;                        // route-graph arc
  std::vector<std::size_t> alternatives;  // route-graph arcs, `arc` among them, all inside the component
};

// A walk inside one component of the route graph: a directed rural postman path. Arc
// costs are whole millimetres of EdgeMeasures::length plus one for an edge, 0 for a
// relaxation; the deadheading uses, from each node, every relaxation and the cheapest
// edges (all of them when fewer would leave the component apart).
class ComponentWalker {
 public:
  // `nodes`, `arcs`: the component's (ComponentLists); `node_count`: the route graph's;
  // `measures`: the lengths of the edges the arcs index. Keeps pointers to `route` and `measures`.
  ComponentWalker(const RouteGraph& route, const std::vector<int>& nodes, const std::vector<std::size_t>& arcs,
                  std::size_t node_count, const EdgeMeasures& measures);

  struct Walk {
    int start = -1;                  // node the walk starts from
    std::vector<std::size_t> edges;  // the segment graph's edges crossed, in order
    // Whether the cheapest balancing left pieces apart that shortest paths then joined. If
    // not, no walk over the travel arcs crossing the required arcs (one alternative each) is
    // cheaper; if so, one may be (the directed rural postman problem is NP-hard then).
    bool joined = false;
  };

  // From `entry` (-1: wherever is best) crossing one alternative of every `required` arc to
  // `exit` (-1: wherever it ends); `required` in the order wanted (earlier: sooner).
  Walk walk(int entry, int exit, std::vector<Required> required) const;

 private:
  // Required arcs with their chosen alternatives plus deadheading: an Euler path.
  struct Balanced {
    std::vector<lemon_graphs::Arc> arcs;  // cost: -1 - k for required k, else the local arc
    std::vector<std::size_t> chosen;      // chosen[k]: the route-graph arc crossed for required k
    int start = -1, end = -1;             // local nodes
  };

  int local(int node) const { return local_[static_cast<std::size_t>(node)]; }
  // Whole millimetres of the arc's edge plus one (no edge of zero cost); 0 for a relaxation.
  long long arc_cost(std::size_t arc) const;
  std::vector<std::size_t> edges_of(const std::vector<int>& local_arcs) const;
  const lemon_graphs::ShortestPaths& paths() const;
  // Min-cost flow: the deadheading that balances every node's degree, a virtual source and
  // sink standing for a free start and end, and one node per required arc with
  // alternatives (it receives the required arc at its tail and forwards it to the head of
  // one alternative, at that alternative's cost: alternatives differ in length a little).
  Balanced balance(int entry, int exit, const std::vector<Required>& required) const;
  // Adds required shortest paths joining every piece of the balanced arcs to the start's
  // piece, nearest first. False when they were all joined already.
  bool join_pieces(const Balanced& b, std::vector<Required>& required) const;
  // An Euler path of the balanced arcs from start to end, as edges (relaxations dropped): of
  // the many with the same length, one that crosses the required arcs asked for first
  // early (plan/euler_path.h).
  std::vector<std::size_t> euler_walk(const Balanced& b) const;

  const RouteGraph* route_;
  const EdgeMeasures* measures_;
  std::vector<int> nodes_;
  std::vector<std::size_t> arcs_of_;  // travel arc -> route-graph arc
  std::vector<int> local_;            // node -> local node, -1 outside
  std::vector<lemon_graphs::Arc> lemon_arcs_;  // travel arcs, by local nodes
  mutable std::unique_ptr<lemon_graphs::ShortestPaths> paths_;
};

}  // namespace surecover
