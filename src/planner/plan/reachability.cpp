// Purpose: BFS and Floyd-Warshall on the segment graph's CSR edges.
#include "planner/plan/reachability.h"

#include <algorithm>
#include <deque>
#include <limits>

namespace surecover {
namespace {

// Reverse adjacency: for each node, the indices of edges entering it, in edge order.
std::vector<std::vector<std::size_t>> in_edges(const SegmentGraph& graph) {
  std::vector<std::vector<std::size_t>> in(graph.nodes().size());
  const auto& edges = graph.edges();
  for (std::size_t e = 0; e < edges.size(); ++e) in[static_cast<std::size_t>(edges[e].target)].push_back(e);
  return in;
}

}  // namespace

Reachability Reachability::by_search(const SegmentGraph& graph, int start) {
  Reachability r;
  r.start_ = start;
  const std::size_t n = graph.nodes().size();
  const auto& edges = graph.edges();
  r.dist_from_.assign(n, kUnreachable);
  r.dist_to_.assign(n, kUnreachable);
  std::deque<int> queue{start};
  r.dist_from_[static_cast<std::size_t>(start)] = 0;
  while (!queue.empty()) {
    const int v = queue.front();
    queue.pop_front();
    for (const Edge& e : graph.out_edges(v)) {
      int& d = r.dist_from_[static_cast<std::size_t>(e.target)];
      if (d < 0) { d = r.dist_from_[static_cast<std::size_t>(v)] + 1; queue.push_back(e.target); }
    }
  }
  const auto in = in_edges(graph);
  queue = {start};
  r.dist_to_[static_cast<std::size_t>(start)] = 0;
  while (!queue.empty()) {
    const int v = queue.front();
    queue.pop_front();
    for (const std::size_t k : in[static_cast<std::size_t>(v)]) {
      const int u = edges[k].source;
      int& d = r.dist_to_[static_cast<std::size_t>(u)];
      if (d < 0) { d = r.dist_to_[static_cast<std::size_t>(v)] + 1; queue.push_back(u); }
    }
  }
  r.link_paths(graph);
  return r;
}

std::vector<int> floyd_warshall(const SegmentGraph& graph) {
  const std::size_t n = graph.nodes().size();
  constexpr int kInf = std::numeric_limits<int>::max() / 2;
  std::vector<int> d(n * n, kInf);
  for (std::size_t i = 0; i < n; ++i) d[i * n + i] = 0;
  for (const Edge& e : graph.edges())
    d[static_cast<std::size_t>(e.source) * n + static_cast<std::size_t>(e.target)] = 1;
  for (std::size_t k = 0; k < n; ++k) {
    const int* row_k = &d[k * n];
    for (std::size_t i = 0; i < n; ++i) {
      const int dik = d[i * n + k];
      if (dik >= kInf) continue;
      int* row_i = &d[i * n];
      for (std::size_t j = 0; j < n; ++j) row_i[j] = std::min(row_i[j], dik + row_k[j]);
    }
  }
  return d;
}

Reachability Reachability::from_matrix(const SegmentGraph& graph, const std::vector<int>& hops,
                                       int start) {
  const std::size_t n = graph.nodes().size();
  const int limit = static_cast<int>(n);
  Reachability r;
  r.start_ = start;
  r.dist_from_.assign(n, kUnreachable);
  r.dist_to_.assign(n, kUnreachable);
  const auto s = static_cast<std::size_t>(start);
  for (std::size_t v = 0; v < n; ++v) {
    if (hops[s * n + v] <= limit) r.dist_from_[v] = hops[s * n + v];
    if (hops[v * n + s] <= limit) r.dist_to_[v] = hops[v * n + s];
  }
  r.link_paths(graph);
  return r;
}

void Reachability::link_paths(const SegmentGraph& graph) {
  const std::size_t n = graph.nodes().size();
  const auto& edges = graph.edges();
  pred_edge_.assign(n, -1);
  succ_edge_.assign(n, -1);
  for (std::size_t e = 0; e < edges.size(); ++e) {  // lowest index wins: first seen
    const auto u = static_cast<std::size_t>(edges[e].source);
    const auto v = static_cast<std::size_t>(edges[e].target);
    if (dist_from_[u] >= 0 && dist_from_[v] == dist_from_[u] + 1 && pred_edge_[v] < 0)
      pred_edge_[v] = static_cast<long>(e);
    if (dist_to_[v] >= 0 && dist_to_[u] == dist_to_[v] + 1 && succ_edge_[u] < 0)
      succ_edge_[u] = static_cast<long>(e);
  }
  graph_edges_ = &edges;
}

std::vector<std::size_t> Reachability::path_from_start(int node) const {
  std::vector<std::size_t> path;
  for (int v = node; v != start_;) {
    const long e = pred_edge_[static_cast<std::size_t>(v)];
    path.push_back(static_cast<std::size_t>(e));
    v = (*graph_edges_)[static_cast<std::size_t>(e)].source;
  }
  std::reverse(path.begin(), path.end());
  return path;
}

std::vector<std::size_t> Reachability::path_to_start(int node) const {
  std::vector<std::size_t> path;
  for (int v = node; v != start_;) {
    const long e = succ_edge_[static_cast<std::size_t>(v)];
    path.push_back(static_cast<std::size_t>(e));
    v = (*graph_edges_)[static_cast<std::size_t>(e)].target;
  }
  return path;
}

}  // namespace surecover
