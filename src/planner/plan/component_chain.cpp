// Purpose: the chain of components (component_chain.h).
#include "planner/plan/component_chain.h"

#include <algorithm>
#include <limits>
#include <numbers>

namespace surecover {
namespace {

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

}  // namespace

Chain choose_chain(const RouteInputs& in, const RouteGraph& route, const ComponentLists& lists,
                   const std::vector<char>& representative, const std::vector<int>& starts) {
  const SegmentGraph& g = in.graph;
  const auto n = static_cast<std::size_t>(route.components);
  std::vector<double> area(n, 0.0);
  const auto is_marked = [&](std::size_t a) {
    return route.arcs[a].edge >= 0 && representative[static_cast<std::size_t>(route.arcs[a].edge)];
  };
  // Each component's area: its marked edges' regions on a coarse grid, each marked only
  // where it adds something (a covered region is rejected by the grid's full columns,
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

}  // namespace surecover
