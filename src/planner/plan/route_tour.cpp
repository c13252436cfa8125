// Purpose: the tour router: the route graph, the chain of components, the choice of edges
// and their order (route_tour.h explains the method).
#include "planner/plan/route_tour.h"

#include "planner/coverage/coverage_counts.h"
#include "planner/plan/coverage_curve.h"
#include "planner/plan/lemon_graphs.h"
#include "planner/plan/reverse_delete.h"
#include "planner/plan/scan_ahead.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <numeric>
#include <queue>
#include <stdexcept>
#include <tuple>

namespace surecover {
namespace {

// Metres added to an edge's own length when ranking edges by new area per metre: about the
// deadheading that reaching a chosen edge costs (maze at 1 degree: 6 m gave 13.7 km, 3 m 16.5 km).
constexpr double kSetupMetres = 6.0;
// Metres between the sample points of the chain's estimates: each component's area and
// each one-way edge's worth (with every one-way edge worked out, 0.05 took 6 s more
// planning summed over paper.yaml than 0.1, for within 0.0002 of W the same but cave and
// maze at 3 degrees: +0.0022 against +0.0007, +0.0074 against +0.0078).
constexpr double kChainSpacing = 0.1;
// One-way edges of a component whose worth the chain works out: the most promising. Each
// is a count over its region, and open at 1.5 degrees has 981,000 one-way edges: working
// them all out took 9 s more planning summed over paper.yaml than 32 each, for up to
// +0.0015 of W more on a run (open at 2.5 degrees), under +0.0005 on 24 of the 36.
constexpr std::size_t kChainArcs = 32;
// Edges from one source to one face whose headings differ by at most this share of
// theta_max sweep the same band but for slivers: one stands for all when choosing.
constexpr double kSameSweep = 0.125;
// ... of at most this theta_max (radians): at larger errors the slivers grow (10 m from the
// source, 0.125 x 3.5 degrees apart is 7.6 cm), and simple at 3.5 degrees covered 0.0028
// of W less than Algorithm 1 (0.0007 with this cap).
constexpr double kSameSweepCap = std::numbers::pi / 180.0;
// Edges from each node the deadheading may use (the cheapest; every relaxation too): shortest
// paths hardly need more, and the flows get much smaller.
constexpr std::size_t kTravelArcs = 12;
// Share of the coverage tolerance the reverse delete may spend: the rest absorbs the
// difference between the grid's estimate and the exact union.
constexpr double kToleranceSpent = 0.5;
// Samples a drop is charged on top of those only it covers: the grid misses the slivers
// narrower than its spacing that only the dropped edge covered. Without it, the many drops
// of edges with no sample of their own lost simple at 1 degree and open at 1.5 degrees
// 0.0010 and 0.0012 of W against Algorithm 1 over the same graph.
constexpr double kSliverSamplesPerDrop = 1.0;

Vec2 middle(const Vec2& a, const Vec2& b) { return 0.5 * (a + b); }
double length_of(const Node& n) { return n.length; }

// What the router ranks edges by.
struct EdgeMeasures {
  std::vector<double> length;  // metres from the source's middle to the landing's middle
};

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

// Headings within this (radians) of an edge's sweep the same band but for slivers at most
// `sliver` metres wide where it lands (kSameSweep); `length`: the edge's, metres.
double sweep_width(double width, double sliver, double length) {
  return length > 0.0 ? std::min(width, sliver / length) : width;
}

// The graph the tour walks on: every edge of the segment graph (arc e = edge e), then a
// relaxation from each node to every node holding it (the same face, its segment inside
// theirs): a robot known to be in a segment is in every segment holding it, so a step from
// any of those may follow without moving. Relaxations make no step of the plan.
struct RouteGraph {
  struct Arc {
    int tail = 0;
    int head = 0;
    long edge = -1;  // the segment graph's edge, or -1 for a relaxation
  };
  std::vector<Arc> arcs;
  std::vector<int> component;  // per node, numbered in topological order
  int components = 0;

  RouteGraph(const SegmentGraph& g, double tolerance) {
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
      for (const int v : nodes) longest = std::max(longest, length_of(g.nodes()[static_cast<std::size_t>(v)]));
      for (std::size_t i = 0; i < nodes.size(); ++i) {
        const Node& t = g.nodes()[static_cast<std::size_t>(nodes[i])];
        const double t_end = t.start + length_of(t);
        // Only nodes starting within the longest node's length before t can hold it.
        const auto from = std::lower_bound(nodes.begin(), nodes.end(), t_end - longest - tolerance, [&](int v, double x) {
          return g.nodes()[static_cast<std::size_t>(v)].start < x;
        });
        for (auto j = static_cast<std::size_t>(from - nodes.begin()); j < nodes.size(); ++j) {
          const Node& h = g.nodes()[static_cast<std::size_t>(nodes[j])];
          if (h.start > t.start + tolerance) break;
          if (j == i || h.start + length_of(h) < t_end - tolerance) continue;
          // Two nodes holding each other (equal segments): one relaxation, the lower index.
          if (std::abs(h.start - t.start) <= tolerance && std::abs(length_of(h) - length_of(t)) <= 2 * tolerance &&
              nodes[j] < nodes[i])
            continue;
          arcs.push_back({nodes[i], nodes[j], -1});
        }
      }
    }
    std::vector<lemon_graphs::Arc> plain;
    plain.reserve(arcs.size());
    for (const Arc& a : arcs) plain.push_back({a.tail, a.head, 0});
    component = lemon_graphs::strong_components(static_cast<int>(g.nodes().size()), plain, &components);
  }
};

// Per component of the route graph: its nodes and the arcs inside it.
struct ComponentLists {
  std::vector<std::vector<int>> nodes;
  std::vector<std::vector<std::size_t>> arcs;
  ComponentLists(const RouteGraph& r, std::size_t node_count)
      : nodes(static_cast<std::size_t>(r.components)), arcs(static_cast<std::size_t>(r.components)) {
    for (std::size_t v = 0; v < node_count; ++v) nodes[static_cast<std::size_t>(r.component[v])].push_back(static_cast<int>(v));
    for (std::size_t a = 0; a < r.arcs.size(); ++a) {
      const int c = r.component[static_cast<std::size_t>(r.arcs[a].tail)];
      if (c == r.component[static_cast<std::size_t>(r.arcs[a].head)]) arcs[static_cast<std::size_t>(c)].push_back(a);
    }
  }
};

// The edges worth choosing from for coverage. Two kinds cover nothing another one misses
// but slivers at most `sliver` metres wide:
//  - edges from one source to one face whose headings lie within sweep_width(width,
//    sliver, length) radians of each other sweep the same band: the one landing in the
//    shortest node stands for all;
//  - an edge whose source holds a shorter node's segment that has an edge to the same face
//    with a heading that close: fewer possible starts only enlarge what is certainly
//    covered (Theorem 1), so the shorter source's edge covers at least as much.
// Only edges with allowed[e] are kept or stand for others, and only for edges of the same
// component (component[source]).
// The others stay in the graph for travelling.
std::vector<char> coverage_candidates(const SegmentGraph& g, const EdgeMeasures& measures, double width,
                                      double sliver, const std::vector<char>& allowed,
                                      const std::vector<int>& component) {
  std::vector<char> keep(g.edges().size(), 0);
  const auto face_of = [&](std::size_t e) { return g.nodes()[static_cast<std::size_t>(g.edges()[e].target)].face; };
  std::vector<double> node_length(g.nodes().size());
  for (std::size_t v = 0; v < g.nodes().size(); ++v) node_length[v] = length_of(g.nodes()[v]);
  // Each source's out-edges by target face, then heading, then index (kept contiguous: the
  // sort is over every edge of the graph).
  struct Out {
    int face;
    double u;
    std::size_t edge;
    double target_length;
  };
  std::vector<Out> order;
  for (std::size_t v = 0; v < g.nodes().size(); ++v) {
    const auto span = g.out_edges(static_cast<int>(v));
    const std::size_t first = g.first_out_edge(static_cast<int>(v));
    order.clear();
    for (std::size_t k = 0; k < span.size(); ++k)
      order.push_back({g.nodes()[static_cast<std::size_t>(span[k].target)].face, span[k].u, first + k,
                       node_length[static_cast<std::size_t>(span[k].target)]});
    std::sort(order.begin(), order.end(), [](const Out& a, const Out& b) {
      return std::tie(a.face, a.u, a.edge) < std::tie(b.face, b.u, b.edge);
    });
    for (std::size_t i = 0; i < order.size();) {
      std::size_t best = i;
      std::size_t j = i + 1;
      const double w = sweep_width(width, sliver, measures.length[order[i].edge]);
      for (; j < order.size() && order[j].face == order[i].face && order[j].u - order[i].u <= w; ++j)
        if (order[j].target_length < order[best].target_length) best = j;
      keep[order[best].edge] = allowed[order[best].edge];
      i = j;
    }
  }
  // Dominance across nested sources: group the kept edges by (source face, target face,
  // heading in steps of `width`), and drop an edge when an edge of the same or a
  // neighbouring step comes from a strictly shorter source inside its source.
  // Each kept edge with what the test needs of it and its source, side by side.
  struct Key {
    int from_face, to_face;
    long step;
    std::size_t edge;
    double u;
    int source_component;
    double source_start, source_length;
  };
  std::vector<Key> keys;
  for (std::size_t e = 0; e < g.edges().size(); ++e)
    if (keep[e]) {
      const auto v = static_cast<std::size_t>(g.edges()[e].source);
      keys.push_back({g.nodes()[v].face, face_of(e), static_cast<long>(std::floor(g.edges()[e].u / width)), e,
                      g.edges()[e].u, component[v], g.nodes()[v].start, node_length[v]});
    }
  // Within a step, by where the source starts: a source inside a's starts within a's span.
  std::sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) {
    return std::tie(a.from_face, a.to_face, a.step, a.source_start, a.edge) <
           std::tie(b.from_face, b.to_face, b.step, b.source_start, b.edge);
  });
  const double tol = 1e-9;
  const auto inside = [&](const Key& small, const Key& big) {  // source of `small` strictly inside that of `big`
    return small.source_start >= big.source_start - tol &&
           small.source_start + small.source_length <= big.source_start + big.source_length + tol &&
           small.source_length < big.source_length - tol;
  };
  std::vector<char> dominated(g.edges().size(), 0);
  for (std::size_t i = 0; i < keys.size();) {
    std::size_t j = i;  // [i, j): one (source face, target face)
    while (j < keys.size() && keys[j].from_face == keys[i].from_face && keys[j].to_face == keys[i].to_face) ++j;
    const auto group_begin = keys.begin() + static_cast<std::ptrdiff_t>(i);
    const auto group_end = keys.begin() + static_cast<std::ptrdiff_t>(j);
    for (auto a = group_begin; a != group_end; ++a) {
      const double w = sweep_width(width, sliver, measures.length[a->edge]);
      const double a_end = a->source_start + a->source_length + tol;
      bool found = false;
      for (long step = a->step - 1; step <= a->step + 1 && !found; ++step) {
        auto b = std::lower_bound(group_begin, group_end, std::pair{step, a->source_start - tol},
                                  [](const Key& k, const std::pair<long, double>& at) {
                                    return k.step != at.first ? k.step < at.first : k.source_start < at.second;
                                  });
        for (; b != group_end && b->step == step && b->source_start <= a_end; ++b)
          if (inside(*b, *a) && b->source_component == a->source_component && std::abs(wrap_angle(b->u - a->u)) <= w) {
            found = true;
            break;
          }
      }
      if (found) dominated[a->edge] = 1;
    }
    i = j;
  }
  for (std::size_t e = 0; e < g.edges().size(); ++e)
    if (dominated[e]) keep[e] = 0;
  return keep;
}

// The components the walk goes through and the one-way arcs between them.
struct Chain {
  std::vector<int> components;
  std::vector<std::size_t> transitions;  // route-graph arcs: from components[k] to components[k + 1]
};

// Longest path in the DAG of components from the best of `starts` (or from the best
// component when `starts` is empty), weighted by each component's coverable area (the
// union of its edges' regions on a coarse grid; overlaps between components are not
// subtracted) and by what its one-way edges cover that no component does. When no
// component a given start reaches has any, by the one-way edges' own regions: crossing
// them covers too, and at a cramped start at a large error (every component reached a
// single node) they are all a plan has.
Chain choose_chain(const RouteInputs& in, const RouteGraph& route, const ComponentLists& lists,
                   const std::vector<char>& representative, const std::vector<int>& starts) {
  const SegmentGraph& g = in.graph;
  const auto n = static_cast<std::size_t>(route.components);
  std::vector<double> area(n, 0.0);
  const auto is_marked = [&](std::size_t a) {
    return route.arcs[a].edge >= 0 && representative[static_cast<std::size_t>(route.arcs[a].edge)];
  };
  // Each component's area: its marked edges' regions on a coarse grid, each marked only
  // where it adds something (a covered region is rejected by the grid's full chunks,
  // without working out its rows). `all` is the union over the components.
  CoverageGrid grid(in.map.environment(), kChainSpacing);
  CoverageGrid all(in.map.environment(), kChainSpacing);
  for (std::size_t c = 0; c < n; ++c) {
    bool cleared = false;
    for (const std::size_t a : lists.arcs[c]) {
      if (!is_marked(a)) continue;
      if (!cleared) grid.clear(), cleared = true;
      const StepRegion r = in.regions(static_cast<std::size_t>(route.arcs[a].edge));
      if (grid.count_uncovered(r, 1) > 0) grid.mark(r);
    }
    if (!cleared) continue;
    area[c] = static_cast<double>(grid.covered());
    all.mark(grid);
  }
  const auto component_of = [&](int node) { return static_cast<std::size_t>(route.component[static_cast<std::size_t>(node)]); };
  std::vector<std::vector<std::size_t>> out(n);
  for (std::size_t a = 0; a < g.edges().size(); ++a)  // edges only: relaxations stay inside
    if (component_of(route.arcs[a].tail) != component_of(route.arcs[a].head)) out[component_of(route.arcs[a].tail)].push_back(a);
  // Longest paths in the DAG (successors are numbered higher: topological order), worth
  // own(c) per component and arc_worth(a) per one-way edge; a path goes on only into what
  // is worth something. Of a component's one-way edges only the `cap` most promising are
  // worked out: by promise(a) (about the most arc_worth(a) can be) plus the best of what
  // they lead to, ties by their order. Then the best beginning: among `starts`, or anywhere.
  std::vector<double> best(n, 0.0);
  std::vector<int> next(n, -1);
  std::vector<std::size_t> via(n, 0);
  std::vector<std::pair<double, std::size_t>> ranked;  // (promise, position in out[c])
  const auto longest = [&](const auto& own, const auto& arc_worth, const auto& promise, std::size_t cap) {
    for (std::size_t c = n; c-- > 0;) {
      best[c] = own(c);
      next[c] = -1;
      ranked.clear();
      for (std::size_t k = 0; k < out[c].size(); ++k) {
        const std::size_t a = out[c][k];
        ranked.push_back({out[c].size() > cap ? promise(a) + best[component_of(route.arcs[a].head)] : 0.0, k});
      }
      if (ranked.size() > cap) {
        // The arc into the best onward component (the first such) is always worked out, so
        // the chain is worth at least what it is without the one-way edges' worth.
        std::size_t first_best = 0;
        for (std::size_t k = 1; k < out[c].size(); ++k)
          if (best[component_of(route.arcs[out[c][k]].head)] > best[component_of(route.arcs[out[c][first_best]].head)]) first_best = k;
        ranked[first_best].first = std::numeric_limits<double>::infinity();
        const auto more_promising = [](const auto& x, const auto& y) { return x.first != y.first ? x.first > y.first : x.second < y.second; };
        std::partial_sort(ranked.begin(), ranked.begin() + static_cast<std::ptrdiff_t>(cap), ranked.end(), more_promising);
        ranked.resize(cap);
        std::sort(ranked.begin(), ranked.end(), [](const auto& x, const auto& y) { return x.second < y.second; });
      }
      for (const auto& [promised, k] : ranked) {
        const std::size_t a = out[c][k];
        const std::size_t d = component_of(route.arcs[a].head);
        const double onward = arc_worth(a) + best[d];
        if (onward <= 0.0) continue;
        if (own(c) + onward > best[c]) {
          best[c] = own(c) + onward;
          next[c] = static_cast<int>(d);
          via[c] = a;
        }
      }
    }
    int first = -1;
    const auto consider = [&](std::size_t k) {
      if (first < 0 || best[k] > best[static_cast<std::size_t>(first)]) first = static_cast<int>(k);
    };
    if (starts.empty())
      for (std::size_t k = 0; k < n; ++k) consider(k);
    for (const int k : starts) consider(static_cast<std::size_t>(k));
    return first;
  };
  // A one-way edge is worth the samples of its region that no component's area holds:
  // crossing it covers them on the way (maze at 3 degrees without a start: one-way bounces
  // through single nodes into the largest component, +0.0077 of W). Its promise: the
  // samples of the stadium that holds its region.
  const auto worth = [&](std::size_t a) {
    return static_cast<double>(all.count_uncovered(in.regions(a), std::numeric_limits<std::size_t>::max()));
  };
  const auto stadium = [&](std::size_t a) {  // Stad(p, q2) or Stad(q, p2), the shorter (no StepRegion built)
    const Edge& edge = g.edges()[a];
    const Node& from = g.nodes()[static_cast<std::size_t>(edge.source)];
    const double r = in.regions.radius(a);
    const double length = std::min((edge.q - from.p).norm(), (edge.p - from.q).norm());
    return (2.0 * r * length + std::numbers::pi * r * r) / (kChainSpacing * kChainSpacing);
  };
  // The components a given start reaches, and whether any of them has area.
  std::vector<char> reached(n, 0);
  bool areas = starts.empty();
  for (const int k : starts) reached[static_cast<std::size_t>(k)] = 1;
  for (std::size_t k = 0; k < n && !starts.empty(); ++k)  // topological order: every predecessor first
    if (reached[k]) {
      areas = areas || area[k] > 0.0;
      for (const std::size_t a : out[k]) reached[component_of(route.arcs[a].head)] = 1;
    }
  int c = -1;
  if (areas) {
    c = longest([&](std::size_t k) { return area[k]; }, worth, stadium, kChainArcs);
  } else {
    // No component the start reaches has area: the longest chain by its one-way edges' own
    // regions (samples on the same grid) instead, counted only where the start reaches.
    c = longest([](std::size_t) { return 0.0; }, [&](std::size_t a) {
      if (!reached[component_of(route.arcs[a].tail)]) return 0.0;
      const CoverageGrid::SampleRows rows = grid.rows_of(in.regions(a));
      double samples = 0.0;
      for (std::size_t r = 0; r < rows.c0.size(); ++r) samples += std::max(0, rows.c1[r] - rows.c0[r] + 1);
      return samples;
    }, [](std::size_t) { return 0.0; }, std::numeric_limits<std::size_t>::max());
  }
  Chain chain;
  if (c < 0) return chain;
  chain.components.push_back(c);
  while (next[static_cast<std::size_t>(c)] >= 0) {
    chain.transitions.push_back(via[static_cast<std::size_t>(c)]);
    c = next[static_cast<std::size_t>(c)];
    chain.components.push_back(c);
  }
  return chain;
}

// A chosen arc the walk must cross: any of `alternatives` will do (edges from the same
// source with nearly the same heading, landing in different nodes that hold the same
// image); the flow picks the one whose landing node needs the least deadheading.
struct Required {
  std::size_t arc;                        // route-graph arc
  std::vector<std::size_t> alternatives;  // route-graph arcs, `arc` among them, all inside the component
};

// A walk inside one component of the route graph: a directed rural postman path.
class ComponentWalker {
 public:
  ComponentWalker(const RouteGraph& route, const std::vector<int>& nodes, const std::vector<std::size_t>& arcs,
                  std::size_t node_count, const EdgeMeasures& measures)
      : route_(&route), nodes_(nodes) {
    local_.assign(node_count, -1);
    for (std::size_t i = 0; i < nodes.size(); ++i) local_[static_cast<std::size_t>(nodes[i])] = static_cast<int>(i);
    const auto cost = [&](std::size_t a) {
      const long e = route.arcs[a].edge;
      return e < 0 ? 0LL : std::llround(1000.0 * measures.length[static_cast<std::size_t>(e)]) + 1;
    };
    // Deadheading travels a sparse network: from each node every relaxation and its
    // kTravelArcs cheapest edges, when that keeps the component strongly connected;
    // otherwise every arc. Each node's arcs, cheapest first: (cost, arc).
    std::vector<std::vector<std::pair<long long, std::size_t>>> out(nodes.size());
    for (const std::size_t a : arcs) out[static_cast<std::size_t>(local(route.arcs[a].tail))].push_back({cost(a), a});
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

  struct Walk {
    int start = -1;                  // node the walk starts from
    std::vector<std::size_t> edges;  // the segment graph's edges crossed, in order
  };

  // From `entry` (-1: wherever is best) crossing one alternative of every `required` arc to
  // `exit` (-1: wherever it ends).
  Walk walk(int entry, int exit, std::vector<Required> required) const {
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
      if (round == 3)
        for (std::size_t k = 0; k < required.size(); ++k) required[k].alternatives = {b.chosen[k]};
      b = balance(entry, exit, required);
    }
    if (join_pieces(b, required)) b = balance(entry, exit, required);
    result.start = nodes_[static_cast<std::size_t>(b.start)];
    result.edges = euler_walk(b);
    return result;
  }

 private:
  // Required arcs with their chosen alternatives plus deadheading: an Euler path.
  struct Balanced {
    std::vector<lemon_graphs::Arc> arcs;  // cost: -1 - k for required k, else the local arc
    std::vector<std::size_t> chosen;      // chosen[k]: the route-graph arc crossed for required k
    int start = -1, end = -1;             // local nodes
  };

  int local(int node) const { return local_[static_cast<std::size_t>(node)]; }

  std::vector<std::size_t> edges_of(const std::vector<int>& local_arcs) const {
    std::vector<std::size_t> edges;
    for (const int k : local_arcs) {
      const long e = route_->arcs[arcs_of_[static_cast<std::size_t>(k)]].edge;
      if (e >= 0) edges.push_back(static_cast<std::size_t>(e));
    }
    return edges;
  }

  const lemon_graphs::ShortestPaths& paths() const {
    if (!paths_) paths_ = std::make_unique<lemon_graphs::ShortestPaths>(static_cast<int>(nodes_.size()), lemon_arcs_);
    return *paths_;
  }

  // Min-cost flow: the deadheading that balances every node's degree, a virtual source and
  // sink standing for a free start and end, and one node per required arc with
  // alternatives (it receives the required arc and forwards it, at no cost, to the head of
  // one alternative).
  Balanced balance(int entry, int exit, const std::vector<Required>& required) const {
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
        network.push_back({task, local(route_->arcs[a].head), 0});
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

  // Adds required shortest paths joining every piece of the balanced arcs to the start's
  // piece, nearest first. False when they were all joined already.
  bool join_pieces(const Balanced& b, std::vector<Required>& required) const {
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

  // The Euler path of the balanced arcs from start to end, as edges (relaxations dropped).
  std::vector<std::size_t> euler_walk(const Balanced& b) const {
    std::vector<lemon_graphs::Arc> arcs = b.arcs;
    if (b.end != b.start) arcs.push_back({b.end, b.start, 0});  // closes the path into a circuit
    std::vector<int> circuit = lemon_graphs::euler_circuit(static_cast<int>(nodes_.size()), arcs, b.start);
    if (circuit.empty()) return {};  // unbalanced: cannot happen, the flow balanced it
    if (b.end != b.start) {
      const auto closing = std::find(circuit.begin(), circuit.end(), static_cast<int>(b.arcs.size()));
      std::rotate(circuit.begin(), closing + 1, circuit.end());
      circuit.pop_back();
    }
    std::vector<std::size_t> walk;
    for (const int k : circuit) {
      const long long tag = b.arcs[static_cast<std::size_t>(k)].cost;
      const std::size_t a = tag < 0 ? b.chosen[static_cast<std::size_t>(-1 - tag)] : arcs_of_[static_cast<std::size_t>(tag)];
      if (route_->arcs[a].edge >= 0) walk.push_back(static_cast<std::size_t>(route_->arcs[a].edge));
    }
    return walk;
  }

  const RouteGraph* route_;
  std::vector<int> nodes_;
  std::vector<std::size_t> arcs_of_;  // travel arc -> route-graph arc
  std::vector<int> local_;            // node -> local node, -1 outside
  std::vector<lemon_graphs::Arc> lemon_arcs_;  // travel arcs, by local nodes
  mutable std::unique_ptr<lemon_graphs::ShortestPaths> paths_;
};

}  // namespace

Route route_tour(const RouteInputs& in, const RouteSettings& settings) {
  Route route;
  const SegmentGraph& g = in.graph;
  const StartChoice& start = in.start;
  if (g.nodes().empty() || (start.state && start.nodes.empty())) return route;  // stuck at a given start
  const double rho = in.regions.robot_radius();
  const EdgeMeasures measures = measure_edges(g);
  const RouteGraph graph(g, in.map.cspace().tolerance());
  const ComponentLists lists(graph, g.nodes().size());
  const double width = kSameSweep * std::min(in.theta_max, kSameSweepCap);
  // Edges within `width` stand for each other only if their landings are at most one
  // spacing of the coverage grid apart (metres, sweep_width): far from the source the
  // slivers between nearly equal headings are wider (20 m rays 0.125 x 1 degree apart:
  // 4.4 cm) and add up on large open floors (arena at 2 degrees covered 0.0021 of W less
  // than Algorithm 1, open at 1.5 degrees 0.0115; with this 0.0007, 0.0008).
  const double sliver = in.coverage_grid;
  // Edges inside a component are the only ones a walk crosses more than once: the
  // candidates for coverage are among them.
  std::vector<char> internal(g.edges().size(), 0);
  for (std::size_t e = 0; e < g.edges().size(); ++e)
    internal[e] = graph.component[static_cast<std::size_t>(g.edges()[e].source)] ==
                  graph.component[static_cast<std::size_t>(g.edges()[e].target)];
  const std::vector<char> representative = coverage_candidates(g, measures, width, sliver, internal, graph.component);

  // The start: the first step's landing node, or a node holding the given start (the
  // robot is in each of them: the one whose component begins the best chain, the shortest
  // of those in it), or free.
  std::vector<int> starts;  // components the chain may begin in (empty: any)
  if (start.first_step) starts.push_back(graph.component[static_cast<std::size_t>(start.first_step->target)]);
  else if (start.state)
    for (const int v : start.containing) starts.push_back(graph.component[static_cast<std::size_t>(v)]);
  const Chain chain = choose_chain(in, graph, lists, representative, starts);
  if (chain.components.empty()) return route;
  int entry = -1;
  if (start.first_step) {
    entry = start.first_step->target;
  } else if (start.state) {
    for (const int v : start.containing)
      if (graph.component[static_cast<std::size_t>(v)] == chain.components.front() &&
          (entry < 0 || length_of(g.nodes()[static_cast<std::size_t>(v)]) < length_of(g.nodes()[static_cast<std::size_t>(entry)])))
        entry = v;
  }
  route.components = chain.components;

  // The choice counts every sample an edge adds, however few (Algorithm 1's crossings, its
  // paths included, reach the smallest slivers too); the reverse delete then drops what
  // costs most for least within the tolerance.
  const auto fine_tracker = [&] { return make_coverage_tracker(in.map.environment(), 0.0, in.coverage_grid); };
  // Regions crossed whatever is chosen: the first step and the transitions.
  std::vector<StepRegion> fixed;
  if (start.first_step) fixed.push_back({start.state->p, start.state->q, start.first_step->p, start.first_step->q, rho});
  for (const std::size_t a : chain.transitions) fixed.push_back(in.regions(static_cast<std::size_t>(graph.arcs[a].edge)));

  // Choice among the edges inside the chain's components.
  std::vector<std::size_t> candidates;  // edges
  for (const int c : chain.components)
    for (const std::size_t a : lists.arcs[static_cast<std::size_t>(c)])
      if (graph.arcs[a].edge >= 0 && representative[static_cast<std::size_t>(graph.arcs[a].edge)])
        candidates.push_back(static_cast<std::size_t>(graph.arcs[a].edge));
  std::sort(candidates.begin(), candidates.end());
  const double sample_area = in.coverage_grid * in.coverage_grid;
  const double free_area = in.map.environment().area();
  const auto cost = [&](std::size_t e) { return measures.length[e] + kSetupMetres; };
  const std::size_t target_samples =
      settings.coverage_target ? static_cast<std::size_t>(std::ceil(*settings.coverage_target * free_area / sample_area)) : 0;
  CoverageTracker tracker = fine_tracker();
  for (const StepRegion& r : fixed) tracker.add(r);
  std::vector<CoverageGrid::SampleRows> rows;  // of each pool candidate, in pool order
  // 1. A pool: each candidate, longest first, kept when it adds coverage (as Algorithm 1
  //    asks: one count each, which stops as soon as it has enough). The pool's union is every
  //    candidate's, in about a tenth of them.
  {
    CoverageTracker scan = in.new_tracker();
    for (const StepRegion& r : fixed) scan.add(r);
    const bool shared_samples = scan.grid().same_samples(tracker.grid());
    std::stable_sort(candidates.begin(), candidates.end(),
                     [&](std::size_t a, std::size_t b) { return measures.length[a] > measures.length[b]; });
    std::vector<std::size_t> pool;
    const auto visit = [&](std::size_t i) {
      const StepRegion r = in.regions(candidates[i]);
      if (!scan.adds_coverage(r)) return;
      // Its sample rows on the greedy's grid, kept: the greedy counts them many times
      // (and marks the scan's grid with them when it has the same samples).
      CoverageGrid::SampleRows sample_rows = tracker.rows_of(r);
      if (shared_samples) scan.add(sample_rows);
      else scan.add(r);
      pool.push_back(candidates[i]);
      rows.push_back(std::move(sample_rows));
    };
    scan_ahead(
        candidates.size(), [&](std::size_t i) { return !scan.adds_coverage(in.regions(candidates[i])); }, visit,
        in.threads);
    candidates = std::move(pool);
  }
  // 2. Lazy greedy over the pool: most new samples per metre (the edge's length plus the setup) first.
  // Scores only fall as coverage grows, so a candidate whose fresh score still tops the
  // queue is the best; its count stops once it has enough to beat the next score.
  struct Item {
    double score;
    std::size_t edge;
    bool operator<(const Item& o) const { return score != o.score ? score < o.score : edge > o.edge; }
  };
  std::priority_queue<Item> queue;  // Item::edge: the candidate's index
  for (std::size_t i = 0; i < candidates.size(); ++i) {  // an upper bound: the area of one stadium
    const std::size_t e = candidates[i];
    queue.push({(2.0 * rho * measures.length[e] + std::numbers::pi * rho * rho) / sample_area / cost(e), i});
  }
  std::vector<std::size_t> chosen;
  std::size_t wanted_samples = target_samples;  // raised below when the walk falls short
  const auto choose = [&] {
    while (!queue.empty()) {
      if (settings.coverage_target && tracker.covered_samples() >= wanted_samples) break;
      const Item top = queue.top();
      queue.pop();
      const std::size_t e = candidates[top.edge];
      const double next = queue.empty() ? 0.0 : queue.top().score;
      const auto needed = std::max(tracker.enough(), static_cast<std::size_t>(std::ceil(next * cost(e))));
      const std::size_t gain = tracker.new_samples(rows[top.edge], needed);
      if (gain < tracker.enough()) continue;
      const double score = static_cast<double>(gain) / cost(e);
      if (gain < needed && score < next) {
        queue.push({score, top.edge});
        continue;
      }
      tracker.add(rows[top.edge]);
      chosen.push_back(e);
    }
  };
  choose();
  route.covered_samples = tracker.covered_samples();

  // Reverse delete (plan/reverse_delete.h): drop chosen edges, fewest samples only they
  // cover (plus the sliver charge) per metre as the counts stand after the drops before,
  // while the samples given up stay within the tolerance (or above the target).
  double budget = settings.coverage_target
                      ? std::max(0.0, static_cast<double>(tracker.covered_samples()) - static_cast<double>(target_samples))
                      : kToleranceSpent * settings.coverage_tolerance * free_area / sample_area;
  // Chosen edges are pool candidates: their sample rows are worked out already.
  std::vector<std::int32_t> rows_index(g.edges().size(), -1);
  for (std::size_t i = 0; i < candidates.size(); ++i) rows_index[candidates[i]] = static_cast<std::int32_t>(i);
  const auto rows_of_chosen = [&](std::size_t e) -> const CoverageGrid::SampleRows& {
    return rows[static_cast<std::size_t>(rows_index[e])];
  };
  const auto drop_chosen = [&](std::vector<std::size_t>& tasks, const std::vector<std::size_t>& also_crossed) {
    CoverageCounts counts(in.map.environment(), in.coverage_grid);
    if (!counts.same_samples(tracker.grid()))  // both are made here, over W, with one spacing
      throw std::logic_error("route_tour: the reverse delete's counts and the tracker sample different points");
    for (const StepRegion& r : fixed) counts.add(r);
    std::vector<char> added(g.edges().size(), 0);
    for (const std::size_t e : tasks) counts.add(rows_of_chosen(e)), added[e] = 1;
    for (const std::size_t e : also_crossed)
      if (!added[e]) counts.add(in.regions(e)), added[e] = 1;
    DropCandidates drops;
    drops.count = tasks.size();
    drops.unique = [&](std::size_t i) { return counts.unique(rows_of_chosen(tasks[i])); };
    drops.remove = [&](std::size_t i) { counts.remove(rows_of_chosen(tasks[i])); };
    drops.metres = [&](std::size_t i) { return cost(tasks[i]); };
    const std::vector<char> dropped = reverse_delete(drops, budget, kSliverSamplesPerDrop);
    std::vector<std::size_t> kept;
    for (std::size_t i = 0; i < tasks.size(); ++i)
      if (!dropped[i]) kept.push_back(tasks[i]);
    tasks = std::move(kept);
  };

  // Order: a rural postman walk per component, joined by the transitions.
  std::vector<std::unique_ptr<ComponentWalker>> walkers;
  for (const int c : chain.components)
    walkers.push_back(std::make_unique<ComponentWalker>(graph, lists.nodes[static_cast<std::size_t>(c)],
                                                        lists.arcs[static_cast<std::size_t>(c)], g.nodes().size(), measures));
  const auto interchangeable = [&](std::size_t e) {
    // Edges from e's source to e's target face, inside the same component, with a heading
    // as close as sweep_width allows: they cover what e covers, landing in other nodes.
    const Edge& edge = g.edges()[e];
    const int face = g.nodes()[static_cast<std::size_t>(edge.target)].face;
    const int component = graph.component[static_cast<std::size_t>(edge.target)];
    std::vector<std::size_t> out;
    const std::size_t first = g.first_out_edge(edge.source);
    const auto span = g.out_edges(edge.source);
    const double w = sweep_width(width, sliver, measures.length[e]);
    for (std::size_t k = 0; k < span.size(); ++k)
      if (g.nodes()[static_cast<std::size_t>(span[k].target)].face == face &&
          graph.component[static_cast<std::size_t>(span[k].target)] == component &&
          std::abs(wrap_angle(span[k].u - edge.u)) <= w)
        out.push_back(first + k);
    return out;
  };
  const auto walk_chain = [&](const std::vector<std::size_t>& tasks) {
    std::vector<std::vector<Required>> per(chain.components.size());
    for (const std::size_t e : tasks) {
      const int c = graph.component[static_cast<std::size_t>(g.edges()[e].source)];
      for (std::size_t k = 0; k < chain.components.size(); ++k)
        if (chain.components[k] == c) per[k].push_back({e, interchangeable(e)});
    }
    Route r;
    int at = entry;
    for (std::size_t k = 0; k < chain.components.size(); ++k) {
      const int exit = k + 1 < chain.components.size() ? graph.arcs[chain.transitions[k]].tail : -1;
      const ComponentWalker::Walk w = walkers[k]->walk(at, exit, per[k]);
      if (k == 0) r.start_node = w.start;
      r.steps.insert(r.steps.end(), w.edges.begin(), w.edges.end());
      if (k + 1 < chain.components.size()) {
        r.steps.push_back(static_cast<std::size_t>(graph.arcs[chain.transitions[k]].edge));
        at = graph.arcs[chain.transitions[k]].head;
      }
    }
    return r;
  };

  drop_chosen(chosen, {});
  Route walked = walk_chain(chosen);
  // Without a target, that walk is the plan: it crosses every chosen edge (or one
  // interchangeable with it), so it gives up no more than the tolerance. Dropping then the
  // chosen edges its deadheads cover, as with a target below, lost more than the
  // tolerance (the new walk has other deadheads: maze at 1 degree 0.0022 below Algorithm 1
  // over the same graph); keeping only the drops whose new walk still held the tolerance
  // shortened maze and cave at 1 degree by 1-2% for 54-80% more routing time.
  if (settings.coverage_target) {
    // Deadheads cover too: drop chosen edges they made redundant, then walk again. The
    // target is checked on the walk itself (it may cross an interchangeable edge instead
    // of a chosen one, which covers a little differently): while it falls short, more
    // edges are chosen, by the same greedy, for the samples missing.
    const std::size_t before = chosen.size();
    drop_chosen(chosen, walked.steps);
    if (chosen.size() < before) walked = walk_chain(chosen);
    const auto walked_samples = [&](const Route& r) {
      CoverageTracker t = fine_tracker();
      for (const StepRegion& f : fixed) t.add(f);
      std::vector<char> seen(g.edges().size(), 0);
      for (const std::size_t e : r.steps)
        if (!seen[e]) seen[e] = 1, t.add(in.regions(e));
      return t.covered_samples();
    };
    for (int round = 0; round < 8 && !queue.empty(); ++round) {
      const std::size_t have = walked_samples(walked);
      if (have >= target_samples) break;
      wanted_samples = tracker.covered_samples() + (target_samples - have);
      const std::size_t chosen_before = chosen.size();
      choose();
      if (chosen.size() == chosen_before) break;
      walked = walk_chain(chosen);
    }
  }

  // A length budget: the longest prefix of the chosen edges (in the order they were chosen:
  // most useful first) whose walk fits, then the walk cut where the nominal length reaches
  // the budget.
  const auto nominal_lengths = [&](const Route& r) {
    std::vector<double> headings;
    if (start.first_step) headings.push_back(start.first_step->u);
    for (const std::size_t e : r.steps) headings.push_back(g.edges()[e].u);
    const Node& s = g.nodes()[static_cast<std::size_t>(std::max(r.start_node, 0))];
    return nominal_step_lengths(in.map.rays(), start.state ? start.state->p : middle(s.p, s.q), headings);
  };
  const auto total = [](const std::vector<double>& l) { return std::accumulate(l.begin(), l.end(), 0.0); };
  if (settings.max_length && total(nominal_lengths(walked)) > *settings.max_length) {
    std::size_t lo = 0, hi = chosen.size();  // the walk of the first lo edges fits
    while (lo < hi) {
      const std::size_t mid = (lo + hi + 1) / 2;
      const Route trial = walk_chain({chosen.begin(), chosen.begin() + static_cast<std::ptrdiff_t>(mid)});
      if (total(nominal_lengths(trial)) <= *settings.max_length) lo = mid;
      else hi = mid - 1;
    }
    chosen.resize(lo);
    walked = walk_chain(chosen);
    const std::vector<double> lengths = nominal_lengths(walked);
    const std::size_t offset = start.first_step ? 1 : 0;  // the first step is always taken
    double driven = 0.0;
    std::size_t keep = 0;
    for (std::size_t i = 0; i < lengths.size(); ++i) {
      if (driven + lengths[i] > *settings.max_length) break;
      driven += lengths[i];
      if (i >= offset) keep = i + 1 - offset;
    }
    walked.steps.resize(keep);
  }

  route.start_node = walked.start_node;
  if (!start.state)
    route.start_rule = "where the tour begins: a node of the first of " + std::to_string(chain.components.size()) +
                       " strongly connected components chained by one-way edges for the most coverage";
  route.steps = std::move(walked.steps);
  route.forays = static_cast<int>(chosen.size());
  std::vector<char> seen(g.edges().size(), 0);
  for (const std::size_t e : route.steps)
    if (!seen[e]) seen[e] = 1, route.crossed.push_back(e);
  return route;
}

}  // namespace surecover
