// Purpose: the tour's walk inside one component (planner/plan/component_walker.h) on small
// graphs whose best walks are known: by hand, and by brute force over every order of the
// required arcs (shortest paths between them) on random strongly connected digraphs. The
// walk must be a path, cross every required arc (or one of its alternatives), begin and
// end where asked, and cost no more than the best walk; where the order is free, the
// required arcs asked for first come first.
#include "planner/plan/component_walker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <initializer_list>
#include <random>
#include <string>
#include <vector>

namespace surecover {
namespace {

constexpr long long kUnreachable = std::numeric_limits<long long>::max() / 4;

// A route graph of edges (each `metres` long) and relaxations (free arcs
// that make no step) over nodes 0 .. nodes-1, all of it one strongly connected component.
struct SmallGraph {
  struct Edge {
    int tail, head;
    double metres;
  };
  SmallGraph() = default;
  // Edges only (no relaxations): edge k is arc k.
  SmallGraph(int n, std::initializer_list<Edge> edges) : nodes(n) {
    for (const Edge& e : edges) edge(e.tail, e.head, e.metres);
  }

  int nodes = 0;
  std::vector<RouteGraph::Arc> arcs;
  EdgeMeasures measures;          // per edge
  std::vector<std::size_t> arc_of;  // per edge: its arc

  void edge(int tail, int head, double metres) {
    arcs.push_back({tail, head, static_cast<long>(measures.length.size())});
    measures.length.push_back(metres);
    arc_of.push_back(arcs.size() - 1);
  }
  void relaxation(int tail, int head) { arcs.push_back({tail, head, -1}); }

  // The walker's cost of an arc: whole millimetres plus one for an edge, nothing for a relaxation.
  long long cost(std::size_t a) const {
    return arcs[a].edge < 0 ? 0 : std::llround(1000.0 * measures.length[static_cast<std::size_t>(arcs[a].edge)]) + 1;
  }
  // Cheapest costs between every two nodes (Floyd-Warshall).
  std::vector<std::vector<long long>> distances() const {
    std::vector<std::vector<long long>> d(static_cast<std::size_t>(nodes), std::vector<long long>(static_cast<std::size_t>(nodes), kUnreachable));
    for (int v = 0; v < nodes; ++v) d[static_cast<std::size_t>(v)][static_cast<std::size_t>(v)] = 0;
    for (std::size_t a = 0; a < arcs.size(); ++a) {
      long long& x = d[static_cast<std::size_t>(arcs[a].tail)][static_cast<std::size_t>(arcs[a].head)];
      x = std::min(x, cost(a));
    }
    for (std::size_t k = 0; k < d.size(); ++k)
      for (std::size_t i = 0; i < d.size(); ++i)
        for (std::size_t j = 0; j < d.size(); ++j) d[i][j] = std::min(d[i][j], d[i][k] + d[k][j]);
    return d;
  }
};

struct Walked {
  ComponentWalker::Walk walk;
  long long cost = 0;
};

// The walker's walk over the whole graph (one component), and its cost.
Walked walk(const SmallGraph& s, int entry, int exit, const std::vector<Required>& required) {
  const RouteGraph route(s.nodes, s.arcs);
  EXPECT_EQ(route.components, 1) << "the test graph must be strongly connected";
  const ComponentLists lists(route, static_cast<std::size_t>(s.nodes));
  const ComponentWalker walker(route, lists.nodes[0], lists.arcs[0], static_cast<std::size_t>(s.nodes), s.measures);
  Walked w{walker.walk(entry, exit, required), 0};
  for (const std::size_t e : w.walk.edges) w.cost += s.cost(s.arc_of[e]);
  return w;
}

// Nodes reachable from v by relaxations alone (v included).
std::vector<char> relaxed_from(const SmallGraph& s, int v) {
  std::vector<char> seen(static_cast<std::size_t>(s.nodes), 0);
  std::vector<int> stack{v};
  seen[static_cast<std::size_t>(v)] = 1;
  while (!stack.empty()) {
    const int x = stack.back();
    stack.pop_back();
    for (const RouteGraph::Arc& a : s.arcs)
      if (a.edge < 0 && a.tail == x && !seen[static_cast<std::size_t>(a.head)]) {
        seen[static_cast<std::size_t>(a.head)] = 1;
        stack.push_back(a.head);
      }
  }
  return seen;
}

// Empty when the walk is a path from `entry` (if given) to `exit` (if given), each edge
// leaving where the last one landed or a node a relaxation reaches from there, and every
// required arc (or an alternative) is crossed; else what is wrong.
std::string check_walk(const SmallGraph& s, const ComponentWalker::Walk& w, int entry, int exit,
                       const std::vector<Required>& required) {
  if (entry >= 0 && w.start != entry) return "starts at " + std::to_string(w.start) + ", not at the entry";
  int at = w.start;
  for (const std::size_t e : w.edges) {
    const RouteGraph::Arc& a = s.arcs[s.arc_of[e]];
    if (!relaxed_from(s, at)[static_cast<std::size_t>(a.tail)])
      return "edge " + std::to_string(e) + " leaves from node " + std::to_string(a.tail) + " but the walk is at " + std::to_string(at);
    at = a.head;
  }
  if (exit >= 0 && !relaxed_from(s, at)[static_cast<std::size_t>(exit)]) return "ends at " + std::to_string(at) + ", not at the exit";
  for (const Required& r : required)
    if (std::none_of(r.alternatives.begin(), r.alternatives.end(), [&](std::size_t a) {
          return std::find(w.edges.begin(), w.edges.end(), static_cast<std::size_t>(s.arcs[a].edge)) != w.edges.end();
        }))
      return "required arc " + std::to_string(r.arc) + " is not crossed";
  return "";
}

// The cheapest walk's cost by brute force: every order of the required arcs and every
// choice of their alternatives, joined by shortest paths.
long long best_cost(const SmallGraph& s, int entry, int exit, const std::vector<Required>& required) {
  const auto d = s.distances();
  const auto at = [&](int a, int b) { return d[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)]; };
  std::vector<std::size_t> order(required.size());
  std::iota(order.begin(), order.end(), 0);
  long long best = kUnreachable;
  do {
    // Over the alternatives: cheapest cost of the first k required arcs ending at each node.
    std::vector<long long> end(static_cast<std::size_t>(s.nodes), kUnreachable);
    for (int v = 0; v < s.nodes; ++v) end[static_cast<std::size_t>(v)] = entry < 0 || v == entry ? 0 : kUnreachable;
    for (const std::size_t k : order) {
      std::vector<long long> next(static_cast<std::size_t>(s.nodes), kUnreachable);
      for (const std::size_t a : required[k].alternatives)
        for (int v = 0; v < s.nodes; ++v) {
          const long long via = end[static_cast<std::size_t>(v)] + at(v, s.arcs[a].tail) + s.cost(a);
          long long& x = next[static_cast<std::size_t>(s.arcs[a].head)];
          x = std::min(x, via);
        }
      end = std::move(next);
    }
    for (int v = 0; v < s.nodes; ++v) best = std::min(best, end[static_cast<std::size_t>(v)] + (exit < 0 ? 0 : at(v, exit)));
  } while (std::next_permutation(order.begin(), order.end()));
  return best;
}

std::vector<Required> required_arcs(std::initializer_list<std::size_t> arcs) {
  std::vector<Required> r;
  for (const std::size_t a : arcs) r.push_back({a, {a}});
  return r;
}

TEST(ComponentWalker, TakesTheShortCutBetweenTwoRequiredArcs) {
  // A triangle 0 -> 1 -> 2 -> 0 of 1 m sides with a 1 m spur 2 -> 3 -> 1, and a 5 m
  // edge 1 -> 3. Crossing 0 -> 1 and then 3 -> 1 from 0: 0 -> 1 -> 2 -> 3 -> 1 (4 m)
  // beats going straight to 3 (1 + 5 + 1 m).
  const SmallGraph s(4, {{0, 1, 1.0}, {1, 2, 1.0}, {2, 0, 1.0}, {1, 3, 5.0}, {3, 1, 1.0}, {2, 3, 1.0}});
  const auto required = required_arcs({0, 4});
  const Walked w = walk(s, 0, -1, required);
  EXPECT_EQ(w.walk.edges, (std::vector<std::size_t>{0, 1, 5, 4}));
  EXPECT_EQ(check_walk(s, w.walk, 0, -1, required), "");
  EXPECT_EQ(w.cost, best_cost(s, 0, -1, required));
}

TEST(ComponentWalker, WithoutRequiredArcsGoesTheShortestWayOrStays) {
  const SmallGraph s(3, {{0, 1, 2.0}, {1, 2, 2.0}, {0, 2, 5.0}, {2, 0, 1.0}});
  const Walked there = walk(s, 0, 2, {});
  EXPECT_EQ(there.walk.start, 0);
  EXPECT_EQ(there.walk.edges, (std::vector<std::size_t>{0, 1}));
  const Walked stay = walk(s, 1, 1, {});
  EXPECT_EQ(stay.walk.start, 1);
  EXPECT_TRUE(stay.walk.edges.empty());
}

TEST(ComponentWalker, PicksTheAlternativeThatLandsNearestTheNextRequiredArc) {
  // From 0, two interchangeable edges land in 1 or in 2; the next required arc leaves 2.
  // Edge 0 lands in 1, its alternative 1 in 2; edge 2 is required next.
  const SmallGraph s(4, {{0, 1, 1.0}, {0, 2, 1.0}, {2, 3, 1.0}, {1, 2, 4.0}, {3, 0, 1.0}, {2, 1, 1.0}});
  std::vector<Required> required{{0, {0, 1}}, {2, {2}}};
  const Walked w = walk(s, 0, 3, required);
  EXPECT_EQ(w.walk.edges, (std::vector<std::size_t>{1, 2}));
  EXPECT_EQ(check_walk(s, w.walk, 0, 3, required), "");
}

TEST(ComponentWalker, RelaxationsAreFreeAndMakeNoStep) {
  // Node 1 lies inside node 2's segment: a robot in 1 may leave as from 2, at no cost.
  SmallGraph s;
  s.nodes = 4;
  s.edge(0, 1, 1.0);   // edge 0, arc 0
  s.relaxation(1, 2);  // arc 1
  s.edge(2, 3, 1.0);   // edge 1, arc 2
  s.edge(3, 0, 1.0);   // edge 2, arc 3
  s.edge(1, 3, 9.0);
  s.edge(2, 0, 9.0);
  s.edge(1, 0, 9.0);
  s.edge(2, 1, 9.0);
  const auto required = required_arcs({0, 2});
  const Walked w = walk(s, 0, 0, required);
  EXPECT_EQ(w.walk.edges, (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_EQ(check_walk(s, w.walk, 0, 0, required), "");
  EXPECT_EQ(w.cost, best_cost(s, 0, 0, required));
}

TEST(ComponentWalker, CrossesTheRequiredArcsInTheOrderAskedWhereTheWalkIsFree) {
  // Two loops from node 0, 0 -> 1 -> 0 and 0 -> 2 -> 0, each with its first arc required:
  // either order costs the same, and the one asked for first is crossed first.
  const SmallGraph s(3, {{0, 1, 1.0}, {1, 0, 1.0}, {0, 2, 1.0}, {2, 0, 1.0}});
  EXPECT_EQ(walk(s, 0, 0, required_arcs({2, 0})).walk.edges, (std::vector<std::size_t>{2, 3, 0, 1}));
  EXPECT_EQ(walk(s, 0, 0, required_arcs({0, 2})).walk.edges, (std::vector<std::size_t>{0, 1, 2, 3}));
}

// Random strongly connected digraphs (a cycle through every node plus random arcs, some
// of them relaxations), with 1 to 5 required arcs, some with alternatives from the same
// tail, and a given or free entry and exit. A walk whose balancing needed no join is the
// cheapest (the min-cost flow's and the Euler path's optimality); one that needed joins is
// still a valid walk. Before the alternatives' own lengths were counted, 57 of the 249
// walks needing no join were not the cheapest.
TEST(ComponentWalker, RandomGraphsAreWalkedAsCheaplyAsTheBestOrder) {
  std::mt19937 random(20261224);
  int joined = 0;
  for (int trial = 0; trial < 300; ++trial) {
    SmallGraph s;
    s.nodes = std::uniform_int_distribution<int>(3, 8)(random);
    std::uniform_int_distribution<int> node(0, s.nodes - 1);
    std::uniform_real_distribution<double> metres(0.05, 6.0);
    std::vector<int> cycle(static_cast<std::size_t>(s.nodes));
    std::iota(cycle.begin(), cycle.end(), 0);
    std::shuffle(cycle.begin(), cycle.end(), random);
    for (std::size_t i = 0; i < cycle.size(); ++i) s.edge(cycle[i], cycle[(i + 1) % cycle.size()], metres(random));
    const int extra = std::uniform_int_distribution<int>(0, 3 * s.nodes)(random);
    std::vector<int> out(static_cast<std::size_t>(s.nodes), 1);  // edges from each node (12 at most:
    for (int k = 0; k < extra; ++k) {                            // the walker then travels on all)
      const int a = node(random), b = node(random);
      if (a == b || out[static_cast<std::size_t>(a)] == 12) continue;
      ++out[static_cast<std::size_t>(a)];
      if (std::uniform_int_distribution<int>(0, 9)(random) == 0) s.relaxation(a, b);
      else s.edge(a, b, metres(random));
    }
    std::vector<std::size_t> edges;
    for (std::size_t a = 0; a < s.arcs.size(); ++a)
      if (s.arcs[a].edge >= 0) edges.push_back(a);
    std::shuffle(edges.begin(), edges.end(), random);
    const auto count = std::min<std::size_t>(edges.size(), std::uniform_int_distribution<std::size_t>(1, 5)(random));
    std::vector<Required> required;
    for (std::size_t k = 0; k < count; ++k) {
      Required r{edges[k], {edges[k]}};
      for (std::size_t a = 0; a < s.arcs.size(); ++a)  // edges from the same tail, now and then
        if (a != r.arc && s.arcs[a].edge >= 0 && s.arcs[a].tail == s.arcs[r.arc].tail &&
            std::uniform_int_distribution<int>(0, 2)(random) == 0)
          r.alternatives.push_back(a);
      required.push_back(r);
    }
    const int entry = std::uniform_int_distribution<int>(0, 3)(random) == 0 ? -1 : node(random);
    const int exit = std::uniform_int_distribution<int>(0, 2)(random) == 0 ? -1 : node(random);
    const Walked w = walk(s, entry, exit, required);
    const std::string why = check_walk(s, w.walk, entry, exit, required);
    ASSERT_EQ(why, "") << "trial " << trial;
    const long long best = best_cost(s, entry, exit, required);
    ASSERT_GE(w.cost, best) << "trial " << trial << ": cheaper than the brute force's best";
    if (w.walk.joined) {
      ++joined;
    } else {
      EXPECT_EQ(w.cost, best) << "trial " << trial << ": a walk needing no join is the cheapest";
    }
  }
  // Some instances need joins, so both kinds were walked (17 of the 43 joined ones cost up
  // to 1.69 times the best).
  EXPECT_GT(joined, 0);
  EXPECT_LT(joined, 300);
}

}  // namespace
}  // namespace surecover
