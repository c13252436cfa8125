// Purpose: the rural postman walk inside one component (component_walker.h).
#include "planner/plan/component_walker.h"

#include "planner/plan/euler_path.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <queue>
#include <utility>

namespace surecover {
namespace {

// Edges from each node the deadheading may use (the cheapest; every relaxation too): shortest
// paths hardly need more, and the flows get much smaller.
constexpr std::size_t kTravelArcs = 12;

}  // namespace

ComponentWalker::ComponentWalker(const RouteGraph& route, const std::vector<int>& nodes, const std::vector<std::size_t>& arcs,
                                 std::size_t node_count, const EdgeMeasures& measures)
    : route_(&route), measures_(&measures), nodes_(nodes) {
  local_.assign(node_count, -1);
  for (std::size_t i = 0; i < nodes.size(); ++i) local_[static_cast<std::size_t>(nodes[i])] = static_cast<int>(i);
  // Deadheading travels a sparse network: from each node every relaxation and its
  // kTravelArcs cheapest edges, when that keeps the component strongly connected;
  // otherwise every arc. Each node's arcs, cheapest first: (cost, arc).
  std::vector<std::vector<std::pair<long long, std::size_t>>> out(nodes.size());
  for (const std::size_t a : arcs) out[static_cast<std::size_t>(local(route.arcs[a].tail))].push_back({arc_cost(a), a});
  for (auto& from : out)
    std::stable_sort(from.begin(), from.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  for (const bool sparse : {true, false}) {
    arcs_of_.clear();
    lemon_arcs_.clear();
    for (const auto& from : out) {
      std::size_t edges = 0;
      for (const auto& [c, a] : from)
        if (!sparse || route.arcs[a].edge < 0 || edges++ < kTravelArcs) {
          arcs_of_.push_back(a);
          lemon_arcs_.push_back({local(route.arcs[a].tail), local(route.arcs[a].head), c});
        }
    }
    int count = 0;
    lemon_graphs::strong_components(static_cast<int>(nodes.size()), lemon_arcs_, &count);
    if (count <= 1) break;
  }
}

long long ComponentWalker::arc_cost(std::size_t a) const {
  const long e = route_->arcs[a].edge;
  return e < 0 ? 0LL : std::llround(1000.0 * measures_->length[static_cast<std::size_t>(e)]) + 1;
}

ComponentWalker::Walk ComponentWalker::walk(int entry, int exit, std::vector<Required> required) const {
  const int n = static_cast<int>(nodes_.size());
  Walk result;
  if (required.empty()) {
    result.start = entry >= 0 ? entry : (exit >= 0 ? exit : nodes_.front());
    if (entry >= 0 && exit >= 0 && entry != exit) {
      std::vector<char> stop(static_cast<std::size_t>(n), 0);
      stop[static_cast<std::size_t>(local(exit))] = 1;
      result.edges = edges_of(paths().to_nearest({local(entry)}, stop).arcs);
    }
    return result;
  }
  Balanced b = balance(entry, exit, required);
  // Pieces the balancing left apart: shortest paths from the start's piece to the nearest
  // other piece become required too, then the whole is balanced again. Balancing again
  // may pick other alternatives and so split the arcs anew: after a few rounds every
  // required arc keeps the alternative it has, and the last joins need no new balance.
  for (int round = 0; round < 4 && join_pieces(b, required); ++round) {
    result.joined = true;
    if (round == 3)
      for (std::size_t k = 0; k < required.size(); ++k) required[k].alternatives = {b.chosen[k]};
    b = balance(entry, exit, required);
  }
  if (join_pieces(b, required)) {
    result.joined = true;
    b = balance(entry, exit, required);
  }
  result.start = nodes_[static_cast<std::size_t>(b.start)];
  result.edges = euler_walk(b);
  return result;
}

std::vector<std::size_t> ComponentWalker::edges_of(const std::vector<int>& local_arcs) const {
  std::vector<std::size_t> edges;
  for (const int k : local_arcs) {
    const long e = route_->arcs[arcs_of_[static_cast<std::size_t>(k)]].edge;
    if (e >= 0) edges.push_back(static_cast<std::size_t>(e));
  }
  return edges;
}

const lemon_graphs::ShortestPaths& ComponentWalker::paths() const {
  if (!paths_) paths_ = std::make_unique<lemon_graphs::ShortestPaths>(static_cast<int>(nodes_.size()), lemon_arcs_);
  return *paths_;
}

ComponentWalker::Balanced ComponentWalker::balance(int entry, int exit, const std::vector<Required>& required) const {
  const int n = static_cast<int>(nodes_.size());
  const int source = n, sink = n + 1, task_base = n + 2;
  std::vector<long long> supply(static_cast<std::size_t>(task_base) + required.size(), 0);
  std::vector<lemon_graphs::Arc> network = lemon_arcs_;
  std::vector<std::pair<std::size_t, std::size_t>> alternative_of;  // network arc - base: (k, arc)
  for (std::size_t k = 0; k < required.size(); ++k) {
    const Required& r = required[k];
    --supply[static_cast<std::size_t>(local(route_->arcs[r.arc].tail))];
    if (r.alternatives.size() <= 1) {
      ++supply[static_cast<std::size_t>(local(route_->arcs[r.arc].head))];
      continue;
    }
    const int task = task_base + static_cast<int>(k);
    ++supply[static_cast<std::size_t>(task)];
    for (const std::size_t a : r.alternatives) {
      alternative_of.push_back({k, a});
      network.push_back({task, local(route_->arcs[a].head), arc_cost(a)});
    }
  }
  const std::size_t virtual_begin = network.size();
  if (entry >= 0) {
    ++supply[static_cast<std::size_t>(local(entry))];
  } else {
    supply[static_cast<std::size_t>(source)] = 1;
    for (int v = 0; v < n; ++v) network.push_back({source, v, 0});
  }
  if (exit >= 0) {
    --supply[static_cast<std::size_t>(local(exit))];
  } else {
    supply[static_cast<std::size_t>(sink)] = -1;
    for (int v = 0; v < n; ++v) network.push_back({v, sink, 0});
  }
  const auto flow = lemon_graphs::min_cost_flow(static_cast<int>(supply.size()), network, supply);
  Balanced b;
  b.chosen.resize(required.size());
  for (std::size_t k = 0; k < required.size(); ++k) b.chosen[k] = required[k].arc;
  b.start = entry >= 0 ? local(entry) : -1;
  b.end = exit >= 0 ? local(exit) : -1;
  if (flow) {
    for (std::size_t a = 0; a < network.size(); ++a) {
      const long long f = (*flow)[a];
      if (f <= 0) continue;
      if (a < lemon_arcs_.size()) {
        for (long long i = 0; i < f; ++i) b.arcs.push_back({lemon_arcs_[a].tail, lemon_arcs_[a].head, static_cast<long long>(a)});
      } else if (a < virtual_begin) {
        const auto& [k, arc] = alternative_of[a - lemon_arcs_.size()];
        b.chosen[k] = arc;
      } else if (network[a].tail == source) {
        b.start = network[a].head;
      } else {
        b.end = network[a].tail;
      }
    }
  }
  for (std::size_t k = 0; k < required.size(); ++k) {
    const RouteGraph::Arc& a = route_->arcs[b.chosen[k]];
    b.arcs.push_back({local(a.tail), local(a.head), -1 - static_cast<long long>(k)});
  }
  if (b.start < 0) b.start = b.arcs.back().tail;
  if (b.end < 0) b.end = b.start;
  return b;
}

bool ComponentWalker::join_pieces(const Balanced& b, std::vector<Required>& required) const {
  const int n = static_cast<int>(nodes_.size());
  std::vector<int> root(static_cast<std::size_t>(n));
  std::iota(root.begin(), root.end(), 0);
  const auto find = [&](int x) {
    while (root[static_cast<std::size_t>(x)] != x)
      x = root[static_cast<std::size_t>(x)] = root[static_cast<std::size_t>(root[static_cast<std::size_t>(x)])];
    return x;
  };
  std::vector<char> touched(static_cast<std::size_t>(n), 0);
  for (const auto& a : b.arcs) {
    root[static_cast<std::size_t>(find(a.tail))] = find(a.head);
    touched[static_cast<std::size_t>(a.tail)] = touched[static_cast<std::size_t>(a.head)] = 1;
  }
  std::vector<std::vector<int>> members(static_cast<std::size_t>(n));
  for (int v = 0; v < n; ++v)
    if (touched[static_cast<std::size_t>(v)]) members[static_cast<std::size_t>(find(v))].push_back(v);
  std::vector<char> in_main(static_cast<std::size_t>(n), 0);
  const auto join = [&](int v) {
    if (in_main[static_cast<std::size_t>(v)]) return;
    in_main[static_cast<std::size_t>(v)] = 1;
    if (touched[static_cast<std::size_t>(v)])
      for (const int w : members[static_cast<std::size_t>(find(v))]) in_main[static_cast<std::size_t>(w)] = 1;
  };
  join(b.start);
  bool added = false;
  while (true) {
    std::vector<int> sources;
    std::vector<char> stop(static_cast<std::size_t>(n), 0);
    bool any = false;
    for (int v = 0; v < n; ++v) {
      if (in_main[static_cast<std::size_t>(v)]) sources.push_back(v);
      else if (touched[static_cast<std::size_t>(v)]) stop[static_cast<std::size_t>(v)] = any = 1;
    }
    if (!any) return added;
    const lemon_graphs::Path p = paths().to_nearest(sources, stop);
    if (p.target < 0) return added;  // cannot happen inside a strongly connected component
    for (const int k : p.arcs) {
      const std::size_t a = arcs_of_[static_cast<std::size_t>(k)];
      required.push_back({a, {a}});
      join(lemon_arcs_[static_cast<std::size_t>(k)].tail);
      join(lemon_arcs_[static_cast<std::size_t>(k)].head);
    }
    added = true;
  }
}

std::vector<std::size_t> ComponentWalker::euler_walk(const Balanced& b) const {
  // Ranks: the required arcs in the order they were asked for (the router's: most useful
  // first), then the deadheading, each arc by the best required arc it leads to without
  // crossing one (a search backwards from the required arcs' tails, lowest rank first).
  const std::size_t n = nodes_.size();
  constexpr long long kDeadhead = 1LL << 40;  // above every required arc's rank
  std::vector<long long> best(n, kDeadhead);  // per node
  std::vector<std::vector<int>> into(n);      // per node: the deadhead arcs into it
  for (std::size_t i = 0; i < b.arcs.size(); ++i) {
    const lemon_graphs::Arc& a = b.arcs[i];
    if (a.cost < 0) best[static_cast<std::size_t>(a.tail)] = std::min(best[static_cast<std::size_t>(a.tail)], -1 - a.cost);
    else into[static_cast<std::size_t>(a.head)].push_back(static_cast<int>(i));
  }
  using Item = std::pair<long long, int>;  // (rank, node)
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  for (std::size_t v = 0; v < n; ++v)
    if (best[v] < kDeadhead) queue.push({best[v], static_cast<int>(v)});
  while (!queue.empty()) {
    const auto [rank, v] = queue.top();
    queue.pop();
    if (rank > best[static_cast<std::size_t>(v)]) continue;
    for (const int i : into[static_cast<std::size_t>(v)]) {
      const auto u = static_cast<std::size_t>(b.arcs[static_cast<std::size_t>(i)].tail);
      if (rank < best[u]) best[u] = rank, queue.push({rank, static_cast<int>(u)});
    }
  }
  std::vector<RankedArc> ranked;
  ranked.reserve(b.arcs.size());
  for (const lemon_graphs::Arc& a : b.arcs)
    ranked.push_back({a.tail, a.head, a.cost < 0 ? -1 - a.cost : kDeadhead + best[static_cast<std::size_t>(a.head)]});
  const std::vector<int> order = ranked_euler_path(static_cast<int>(n), ranked, b.start, b.end);
  std::vector<std::size_t> walk;  // empty when unbalanced: cannot happen, the flow balanced it
  for (const int k : order) {
    const long long tag = b.arcs[static_cast<std::size_t>(k)].cost;
    const std::size_t a = tag < 0 ? b.chosen[static_cast<std::size_t>(-1 - tag)] : arcs_of_[static_cast<std::size_t>(tag)];
    if (route_->arcs[a].edge >= 0) walk.push_back(static_cast<std::size_t>(route_->arcs[a].edge));
  }
  return walk;
}

}  // namespace surecover
