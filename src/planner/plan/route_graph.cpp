// Purpose: the tour router's route graph, its components and the edges' lengths.
#include "planner/plan/route_graph.h"

#include "planner/plan/lemon_graphs.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace surecover {
namespace {

Vec2 middle(const Vec2& a, const Vec2& b) { return 0.5 * (a + b); }

// Strongly connected components of the route graph's arcs, in topological order (LEMON).
void number_components(RouteGraph& r, int nodes) {
  std::vector<lemon_graphs::Arc> plain;
  plain.reserve(r.arcs.size());
  for (const RouteGraph::Arc& a : r.arcs) plain.push_back({a.tail, a.head, 0});
  r.component = lemon_graphs::strong_components(nodes, plain, &r.components);
}

}  // namespace

EdgeMeasures measure_edges(const SegmentGraph& g) {
  EdgeMeasures m;
  m.length.resize(g.edges().size());
  for (std::size_t e = 0; e < g.edges().size(); ++e) {
    const Edge& edge = g.edges()[e];
    const Node& from = g.nodes()[static_cast<std::size_t>(edge.source)];
    m.length[e] = (middle(edge.p, edge.q) - middle(from.p, from.q)).norm();
  }
  return m;
}

RouteGraph::RouteGraph(const SegmentGraph& g, double tolerance) {
  for (std::size_t e = 0; e < g.edges().size(); ++e)
    arcs.push_back({g.edges()[e].source, g.edges()[e].target, static_cast<long>(e)});
  // Per face, nodes by start: those starting at or before a node and ending at or after it.
  std::vector<std::vector<int>> by_face;
  for (std::size_t v = 0; v < g.nodes().size(); ++v) {
    const auto f = static_cast<std::size_t>(g.nodes()[v].face);
    if (by_face.size() <= f) by_face.resize(f + 1);
    by_face[f].push_back(static_cast<int>(v));
  }
  for (auto& nodes : by_face) {
    std::sort(nodes.begin(), nodes.end(), [&](int a, int b) {
      const Node& x = g.nodes()[static_cast<std::size_t>(a)];
      const Node& y = g.nodes()[static_cast<std::size_t>(b)];
      return x.start != y.start ? x.start < y.start : a < b;
    });
    double longest = 0.0;
    for (const int v : nodes) longest = std::max(longest, g.nodes()[static_cast<std::size_t>(v)].length);
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      const Node& t = g.nodes()[static_cast<std::size_t>(nodes[i])];
      const double t_end = t.start + t.length;
      // Only nodes starting within the longest node's length before t can hold it.
      const auto from = std::lower_bound(nodes.begin(), nodes.end(), t_end - longest - tolerance, [&](int v, double x) {
        return g.nodes()[static_cast<std::size_t>(v)].start < x;
      });
      for (auto j = static_cast<std::size_t>(from - nodes.begin()); j < nodes.size(); ++j) {
        const Node& h = g.nodes()[static_cast<std::size_t>(nodes[j])];
        if (h.start > t.start + tolerance) break;
        if (j == i || h.start + h.length < t_end - tolerance) continue;
        // Two nodes holding each other (equal segments): one relaxation, the lower index.
        if (std::abs(h.start - t.start) <= tolerance && std::abs(h.length - t.length) <= 2 * tolerance &&
            nodes[j] < nodes[i])
          continue;
        arcs.push_back({nodes[i], nodes[j], -1});
      }
    }
  }
  number_components(*this, static_cast<int>(g.nodes().size()));
}

RouteGraph::RouteGraph(int nodes, std::vector<Arc> given) : arcs(std::move(given)) { number_components(*this, nodes); }

ComponentLists::ComponentLists(const RouteGraph& r, std::size_t node_count)
    : nodes(static_cast<std::size_t>(r.components)), arcs(static_cast<std::size_t>(r.components)) {
  for (std::size_t v = 0; v < node_count; ++v) nodes[static_cast<std::size_t>(r.component[v])].push_back(static_cast<int>(v));
  for (std::size_t a = 0; a < r.arcs.size(); ++a) {
    const int c = r.component[static_cast<std::size_t>(r.arcs[a].tail)];
    if (c == r.component[static_cast<std::size_t>(r.arcs[a].head)]) arcs[static_cast<std::size_t>(c)].push_back(a);
  }
}

}  // namespace surecover
