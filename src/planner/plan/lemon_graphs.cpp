// Purpose: strongly connected components, min-cost flow and Dijkstra from LEMON. Built as C++17 (see the
// header); it includes no C++20 header of ours.
#include "planner/plan/lemon_graphs.h"

#include <algorithm>

#include <lemon/connectivity.h>
#include <lemon/dijkstra.h>
#include <lemon/network_simplex.h>
#include <lemon/smart_graph.h>
#include <lemon/static_graph.h>

#include <utility>

namespace surecover::lemon_graphs {
namespace {

using Digraph = lemon::SmartDigraph;

struct Built {
  Digraph g;
  std::vector<Digraph::Node> nodes;
  std::vector<Digraph::Arc> arcs;
  Built(int n, const std::vector<Arc>& a) {
    g.reserveNode(n);
    g.reserveArc(static_cast<int>(a.size()));
    for (int i = 0; i < n; ++i) nodes.push_back(g.addNode());
    for (const Arc& x : a) arcs.push_back(g.addArc(nodes[static_cast<std::size_t>(x.tail)], nodes[static_cast<std::size_t>(x.head)]));
  }
};

// LEMON's components of digraph `g` as a vector over our node indices (node_of(i): i's
// LEMON node).
template <typename G, typename NodeOf>
std::vector<int> components_of(const G& g, int nodes, NodeOf node_of, int* count) {
  typename G::template NodeMap<int> component(g);
  const int n = lemon::stronglyConnectedComponents(g, component);
  if (count) *count = n;
  std::vector<int> out(static_cast<std::size_t>(nodes));
  for (int i = 0; i < nodes; ++i) out[static_cast<std::size_t>(i)] = component[node_of(i)];
  return out;
}

}  // namespace

std::vector<int> strong_components(int nodes, const std::vector<Arc>& arcs, int* count) {
  // LEMON numbers components by the order its first depth-first search leaves the nodes,
  // which follows the order it visits each node's arcs. Its SmartDigraph visits them newest
  // first; a static digraph of the arcs by tail, each tail's in reverse order, visits them
  // alike, so the numbering is the same (the tour's plans depend on it) for less time
  // (open at 2 degrees, 4.6 million arcs: routing 8.5 -> 8.3 s).
  std::vector<std::size_t> end(static_cast<std::size_t>(nodes) + 1, 0);  // per tail, one past its last slot
  for (const Arc& a : arcs) ++end[static_cast<std::size_t>(a.tail) + 1];
  for (std::size_t v = 1; v < end.size(); ++v) end[v] += end[v - 1];
  end.erase(end.begin());
  std::vector<std::pair<int, int>> pairs(arcs.size());
  for (const Arc& a : arcs) pairs[--end[static_cast<std::size_t>(a.tail)]] = {a.tail, a.head};
  lemon::StaticDigraph g;
  g.build(nodes, pairs.begin(), pairs.end());
  return components_of(g, nodes, [](int i) { return lemon::StaticDigraph::node(i); }, count);
}

std::optional<std::vector<long long>> min_cost_flow(int nodes, const std::vector<Arc>& arcs,
                                                    const std::vector<long long>& supply) {
  const Built b(nodes, arcs);
  Digraph::ArcMap<long long> cost(b.g);
  for (std::size_t i = 0; i < arcs.size(); ++i) cost[b.arcs[i]] = arcs[i].cost;
  Digraph::NodeMap<long long> sup(b.g);
  for (int i = 0; i < nodes; ++i) sup[b.nodes[static_cast<std::size_t>(i)]] = supply[static_cast<std::size_t>(i)];
  lemon::NetworkSimplex<Digraph, long long, long long> simplex(b.g);
  simplex.costMap(cost).supplyMap(sup);
  if (simplex.run() != lemon::NetworkSimplex<Digraph, long long, long long>::OPTIMAL) return std::nullopt;
  std::vector<long long> flow(arcs.size());
  for (std::size_t i = 0; i < arcs.size(); ++i) flow[i] = simplex.flow(b.arcs[i]);
  return flow;
}

struct ShortestPaths::Impl {
  Built built;
  Digraph::ArcMap<long long> cost;
  Impl(int n, const std::vector<Arc>& a) : built(n, a), cost(built.g) {
    for (std::size_t i = 0; i < a.size(); ++i) cost[built.arcs[i]] = a[i].cost;
  }
};

ShortestPaths::ShortestPaths(int nodes, const std::vector<Arc>& arcs) : impl_(std::make_unique<Impl>(nodes, arcs)) {}

ShortestPaths::~ShortestPaths() = default;

Path ShortestPaths::to_nearest(const std::vector<int>& sources, const std::vector<char>& stop) const {
  const Digraph& g = impl_->built.g;
  lemon::Dijkstra<Digraph, Digraph::ArcMap<long long>> dijkstra(g, impl_->cost);
  dijkstra.init();
  std::vector<char> is_source(impl_->built.nodes.size(), 0);
  for (const int s : sources) {
    const Digraph::Node n = impl_->built.nodes[static_cast<std::size_t>(s)];
    if (!is_source[static_cast<std::size_t>(s)]) dijkstra.addSource(n);
    is_source[static_cast<std::size_t>(s)] = 1;
  }
  Path path;
  while (!dijkstra.emptyQueue()) {
    const Digraph::Node n = dijkstra.processNextNode();
    const int id = g.id(n);
    if (stop[static_cast<std::size_t>(id)] && !is_source[static_cast<std::size_t>(id)]) {
      path.target = id;
      break;
    }
  }
  if (path.target < 0) return path;
  for (Digraph::Node v = impl_->built.nodes[static_cast<std::size_t>(path.target)]; dijkstra.predArc(v) != lemon::INVALID;
       v = dijkstra.predNode(v))
    path.arcs.push_back(g.id(dijkstra.predArc(v)));
  std::reverse(path.arcs.begin(), path.arcs.end());
  return path;
}

}  // namespace surecover::lemon_graphs
