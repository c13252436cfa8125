// Purpose: layer placement, heading intervals, edges and reachability
// (planner/graph/, planner/plan/reachability.h).
#include "planner/graph/heading_interval.h"
#include "planner/graph/layers.h"
#include "planner/graph/segment_graph.h"
#include "planner/plan/components.h"
#include "planner/plan/lemon_graphs.h"
#include "planner/plan/reachability.h"

#include "io/map_reader.h"
#include "support/claimed_plan.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <numbers>
#include <random>
#include <string>

namespace surecover {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

ConfigurationSpace room_cspace(const Environment& env) { return ConfigurationSpace::build(env, 0.3); }

Environment rectangle(double w, double h) {
  Polygon p;
  p.outer = {{0, 0}, {w, 0}, {w, h}, {0, h}};
  return Environment::from_polygon(p);
}

TEST(Layers, PlacementFollowsTheOffsetFormula) {
  const Environment env = rectangle(10.6, 3.6);  // faces 10.0 and 3.0 long
  const ConfigurationSpace cs = room_cspace(env);
  const std::vector<Node> nodes = place_layers(cs, {{3.0, 2.0}});
  // 10 m face: ceil(7 / 2) = 4 gaps of 1.75 m, 5 segments; 3 m face: exactly one.
  EXPECT_EQ(nodes.size(), 2u * 5u + 2u * 1u);
  for (const Node& n : nodes) {
    const Face& f = cs.faces()[static_cast<std::size_t>(n.face)];
    EXPECT_NEAR((n.q - n.p).norm(), 3.0, 1e-9);
    if (f.length() > 5) {
      EXPECT_NEAR(std::remainder(n.start, 1.75), 0.0, 1e-9);
    }
    EXPECT_NEAR(cross(f.unit(), n.p - f.a), 0.0, 1e-9);  // on the face
  }
  // The last segment of a face ends at the face's end.
  const Node& last = nodes[4];
  EXPECT_NEAR((last.q - cs.faces()[static_cast<std::size_t>(last.face)].b).norm(), 0.0, 1e-12);
}

TEST(Layers, FacesShorterThanALayerGetNone) {
  const Environment env = rectangle(2.6, 0.8);  // faces 2.0 and 0.2 long
  const ConfigurationSpace cs = room_cspace(env);
  const std::vector<Node> nodes = place_layers(cs, table_one_layers());
  for (const Node& n : nodes) EXPECT_GT(cs.faces()[static_cast<std::size_t>(n.face)].length(), 1.0);
  EXPECT_FALSE(nodes.empty());
}

TEST(HeadingInterval, DirectionsAndIntersectionsAcrossTheBranchCut) {
  const auto d = directions_to({0, 0}, {-1, -0.1}, {-1, 0.1});  // around pi, seen from the origin
  EXPECT_FALSE(d.has_value());  // (0,0) is on the right of a -> b
  const auto e = directions_to({0, 0}, {-1, 0.1}, {-1, -0.1});
  ASSERT_TRUE(e);
  EXPECT_NEAR(e->width, 2 * std::atan(0.1), 1e-12);
  const auto i = intersect({3.0, 0.5}, {-3.0, 0.5});  // 3.0 .. 3.5 and -3.0 .. -2.5 (= 3.28 .. 3.78)
  ASSERT_TRUE(i);
  EXPECT_NEAR(i->width, 3.5 - (2 * std::numbers::pi - 3.0), 1e-12);
  EXPECT_FALSE(intersect({0.0, 0.1}, {1.0, 0.1}));
}

// LandingActions turns down pairs whose cones are apart with cross products alone: every
// answer must be landing_actions', to the bit, also where the cones touch or nearly do.
TEST(HeadingInterval, LandingActionsAnswersAsTheDefinitionToTheBit) {
  std::mt19937_64 random(20261225);
  std::uniform_real_distribution<double> coordinate(-5.0, 5.0), unit(0.0, 1.0);
  const double gaps[] = {-0.1, -1e-2, -1e-3, -1e-6, -1e-8, -2e-9, -5e-10, -1e-12, 0.0,
                         1e-12, 5e-10, 2e-9, 1e-8, 1e-6, 1e-3, 1e-2, 0.1};
  std::size_t empty = 0, found = 0, near_touching = 0, cones_apart = 0;
  for (int trial = 0; trial < 60000; ++trial) {
    const double theta = (0.25 + 4.5 * unit(random)) * kDeg;
    const double inward = std::numbers::pi * (2.0 * unit(random) - 1.0);
    const double margin = unit(random) < 0.5 ? 1e-6 : 1e-6 + 0.05 * unit(random);
    // A source along the face across `inward` (q right of p seen from inside, as on a face,
    // or left of it), targets in front of it: anywhere, or placed so that one cone's end
    // (q's turned by +theta, p's by -theta) is `gap` radians past the other's start, with a
    // long or a short target.
    const Vec2 along = direction(inward - std::numbers::pi / 2);
    const Vec2 p = Vec2(coordinate(random), coordinate(random));
    const Vec2 q = p + (trial % 8 < 4 ? 1.0 : -1.0) * (0.01 + 2.0 * unit(random)) * along;
    const Vec2 n = direction(inward);
    const Vec2 a = p + coordinate(random) * along + (coordinate(random) + 5.5) * n;
    Vec2 b = p + coordinate(random) * along + (coordinate(random) + 5.5) * n;
    const int mode = trial % 4;
    const double gap = mode == 0 ? 0.0 : gaps[static_cast<std::size_t>(trial / 4) % std::size(gaps)];
    if (mode == 1) b = q + (0.1 + 8.0 * unit(random)) * direction(angle_of(a - p) - 2.0 * theta + gap);
    if (mode == 2) b = p + (0.1 + 8.0 * unit(random)) * direction(angle_of(a - q) + 2.0 * theta + gap);
    if (mode == 3) b = p + (a - p).norm() * (0.95 + 0.1 * unit(random)) * direction(angle_of(a - q) + 2.0 * theta + gap);
    const LandingActions landing(inward, theta, margin);
    const auto fast = landing(p, q, a, b);
    const auto definition = landing_actions(p, q, a, b, inward, theta, margin);
    ASSERT_EQ(fast.has_value(), definition.has_value()) << "trial " << trial << " gap " << gap;
    if (fast) {
      EXPECT_EQ(std::bit_cast<std::uint64_t>(fast->low), std::bit_cast<std::uint64_t>(definition->low));
      EXPECT_EQ(std::bit_cast<std::uint64_t>(fast->width), std::bit_cast<std::uint64_t>(definition->width));
      ++found;
    } else {
      ++empty;
    }
    const auto from_q = directions_to(q, a, b), from_p = directions_to(p, a, b);
    if (from_q && from_p) {
      const bool apart = !intersect({from_q->low + theta, from_q->width}, {from_p->low - theta, from_p->width});
      cones_apart += apart;
      near_touching += mode != 0 && std::abs(gap) < 1e-7;
    }
  }
  // Both answers are common, many pairs have cones apart (what the cross products decide)
  // and many have them within a hair of touching.
  EXPECT_GT(found, 1000u);
  EXPECT_GT(empty, 1000u);
  EXPECT_GT(cones_apart, 5000u);
  EXPECT_GT(near_touching, 1000u);
}

TEST(SegmentGraph, EdgesLandInsideTheirTargetsAndDoNotDependOnThreads) {
  const Environment env = io::read_map(testing::repo_path("maps/small/room_with_hole.yaml")).environment;
  const ConfigurationSpace cs = room_cspace(env);
  const RayShooter rays(cs);
  const SegmentGraph one = SegmentGraph::build(rays, place_layers(cs, table_one_layers()), {1 * kDeg, 1});
  const SegmentGraph two = SegmentGraph::build(rays, place_layers(cs, table_one_layers()), {1 * kDeg, 2});
  ASSERT_EQ(one.edges().size(), two.edges().size());
  ASSERT_GT(one.edges().size(), 1000u);
  for (std::size_t e = 0; e < one.edges().size(); ++e) {
    const Edge& a = one.edges()[e];
    const Edge& b = two.edges()[e];
    ASSERT_EQ(a.source, b.source);
    ASSERT_EQ(a.target, b.target);
    ASSERT_EQ(a.u, b.u);
    const Node& t = one.nodes()[static_cast<std::size_t>(a.target)];
    const Vec2 dir = (t.q - t.p).normalized();
    EXPECT_GE(dir.dot(a.p - t.p), -1e-7);
    EXPECT_LE(dir.dot(a.q - t.p), (t.q - t.p).norm() + 1e-7);
    // Re-running the safe-action test at the stored heading gives the stored landing.
    const auto again = next_possible_states(rays, one.state_of(a.source, cs), a.u, 1 * kDeg);
    ASSERT_TRUE(again);
    EXPECT_EQ(again->p, a.p);
  }
  for (std::size_t v = 0; v + 1 < one.nodes().size(); ++v)
    EXPECT_EQ(one.first_out_edge(static_cast<int>(v)) + one.out_edges(static_cast<int>(v)).size(),
              one.first_out_edge(static_cast<int>(v) + 1));
}

// The definition of an edge, pair by pair, without any pruning: the target face in front
// of the source and the source on its inner side, the target's heading interval, the
// safe-action test at its middle, the landing inside the target.
std::vector<Edge> edges_by_definition(const SegmentGraph& g, const RayShooter& rays, const StateSegment& from,
                                      std::int32_t id, double theta) {
  std::vector<Edge> out;
  const ConfigurationSpace& cs = rays.cspace();
  const double tol = cs.tolerance();
  for (std::size_t j = 0; j < g.nodes().size(); ++j) {
    const Node& t = g.nodes()[j];
    if (t.face == from.face) continue;
    const Face& face = cs.faces()[static_cast<std::size_t>(t.face)];
    if (from.inward.dot(face.a - from.p) <= tol && from.inward.dot(face.b - from.p) <= tol &&
        from.inward.dot(face.a - from.q) <= tol && from.inward.dot(face.b - from.q) <= tol)
      continue;
    if (cross(face.unit(), from.p - face.a) <= tol || cross(face.unit(), from.q - face.a) <= tol) continue;
    const auto interval = landing_actions(from.p, from.q, t.p, t.q, angle_of(from.inward), theta, 1e-6);
    if (!interval) continue;
    const double u = wrap_angle(interval->middle());
    const auto next = next_possible_states(rays, from, u, theta);
    if (!next || next->face != t.face) continue;
    const double sp = face.unit().dot(next->p - face.a);
    const double sq = face.unit().dot(next->q - face.a);
    if (sp < t.start - tol || sq > t.start + (t.q - t.p).norm() + tol) continue;
    out.push_back({id, static_cast<std::int32_t>(j), u, next->p, next->q});
  }
  return out;
}

std::vector<Edge> edges_by_definition(const SegmentGraph& g, const RayShooter& rays, double theta) {
  std::vector<Edge> out;
  for (std::size_t i = 0; i < g.nodes().size(); ++i) {
    const std::vector<Edge> from_i =
        edges_by_definition(g, rays, g.state_of(static_cast<int>(i), rays.cspace()), static_cast<std::int32_t>(i), theta);
    out.insert(out.end(), from_i.begin(), from_i.end());
  }
  return out;
}

void expect_same_edges(const std::vector<Edge>& a, const std::vector<Edge>& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t e = 0; e < a.size(); ++e) {
    ASSERT_EQ(a[e].source, b[e].source) << what << " edge " << e;
    ASSERT_EQ(a[e].target, b[e].target) << what << " edge " << e;
    ASSERT_EQ(a[e].u, b[e].u) << what << " edge " << e;
    ASSERT_EQ(a[e].p, b[e].p) << what << " edge " << e;
    ASSERT_EQ(a[e].q, b[e].q) << what << " edge " << e;
  }
}

TEST(SegmentGraph, CandidatesByRaysAndTheAngleTestLoseNoEdge) {
  // Every pruning build() does (targets found by rays, the subtended-angle test, the
  // face-level tests) against the definition, on the degenerate small maps: a passage
  // just wider than 2 rho, a hole touching the wall, tiny and collinear faces.
  for (const char* map : {"room_with_hole", "narrow_passage", "hole_touching_wall", "tiny_faces", "collinear",
                          "two_rooms_door", "l_shape", "wide_passage"}) {
    const Environment env = io::read_map(testing::repo_path(std::string("maps/small/") + map + ".yaml")).environment;
    const ConfigurationSpace cs = room_cspace(env);
    const RayShooter rays(cs);
    for (const double theta : {0.5 * kDeg, 1 * kDeg, 3 * kDeg, 10 * kDeg}) {
      const std::string what = std::string(map) + " at " + std::to_string(theta / kDeg) + " degrees";
      const SegmentGraph by_rays = SegmentGraph::build(rays, place_layers(cs, table_one_layers()),
                                                       {theta, 2, TargetSearch::kRays});
      const SegmentGraph all = SegmentGraph::build(rays, place_layers(cs, table_one_layers()),
                                                   {theta, 1, TargetSearch::kAllPairs});
      expect_same_edges(by_rays.edges(), all.edges(), what + ", rays against all pairs");
      expect_same_edges(all.edges(), edges_by_definition(all, rays, theta), what + ", against the definition");
    }
  }
}

TEST(SegmentGraph, EdgesFromAKnownStartPointAgreeWithTheDefinition) {
  // A known start lies on no node: a point on a face (the face's normal) or on an arc
  // (pointing away from its centre, face -1). edges_from applies the angle test too.
  for (const char* map : {"room_with_hole", "l_shape", "hole_touching_wall"}) {
    const Environment env = io::read_map(testing::repo_path(std::string("maps/small/") + map + ".yaml")).environment;
    const ConfigurationSpace cs = room_cspace(env);
    const RayShooter rays(cs);
    const SegmentGraph g = SegmentGraph::build(rays, place_layers(cs, table_one_layers()), {1 * kDeg, 1});
    std::vector<StateSegment> starts;
    for (std::size_t f = 0; f < cs.faces().size(); ++f) {
      const Face& face = cs.faces()[f];
      const Vec2 x = face.a + 0.37 * (face.b - face.a);
      starts.push_back({x, x, face.inward_normal(), static_cast<int>(f)});
    }
    for (const Arc& a : cs.arcs()) {
      const Vec2 x = a.point_at(a.start - 0.5 * a.sweep);
      starts.push_back({x, x, (x - a.centre).normalized(), -1});
    }
    std::size_t edges = 0;
    for (const double theta : {0.5 * kDeg, 2 * kDeg}) {
      for (const StateSegment& s : starts) {
        const std::vector<Edge> got = g.edges_from(rays, s, -1, theta);
        expect_same_edges(got, edges_by_definition(g, rays, s, -1, theta), std::string(map) + " from a point");
        edges += got.size();
      }
    }
    EXPECT_GT(edges, 100u) << map;
  }
}

TEST(SegmentGraph, AGivenStartBuildsTheOutEdgesOfTheNodesItReachesOnly) {
  // Three rooms in a column (doors_in_line), and two rooms (tight_side_door), each from its
  // start, on the Table I graph: the closure is worked out here from the whole graph, by
  // edges and by nodes holding a reached node (the router's relaxations). Inside it the
  // out-edges are the whole graph's, bit for bit; outside it there are none; and some
  // node is left out, so the restriction is exercised. A start on no node (an arc) begins
  // from the targets of its safe first steps.
  std::size_t left_out = 0;
  for (const char* map : {"doors_in_line", "tight_side_door"}) {
    const io::MapFile file = io::read_map(testing::repo_path(std::string("maps/small/") + map + ".yaml"));
    const ConfigurationSpace cs = room_cspace(file.environment);
    const RayShooter rays(cs);
    const std::vector<Node> nodes = place_layers(cs, table_one_layers());
    for (const double theta : {1 * kDeg, 3 * kDeg}) {
      const SegmentGraph whole = SegmentGraph::build(rays, nodes, {theta, 2});
      std::vector<StateSegment> starts;
      const Face& first = cs.faces()[static_cast<std::size_t>(whole.nodes().front().face)];
      starts.push_back({first.a + 0.4 * (first.b - first.a), first.a + 0.4 * (first.b - first.a), first.inward_normal(),
                        whole.nodes().front().face});
      const Arc& arc = cs.arcs().front();
      const Vec2 x = arc.point_at(arc.start - 0.5 * arc.sweep);
      starts.push_back({x, x, (x - arc.centre).normalized(), -1});
      for (const StateSegment& start : starts) {
        GraphOptions options{theta, 2};
        options.reach_from = start;
        const SegmentGraph part = SegmentGraph::build(rays, nodes, options);
        std::vector<int> seeds = nodes_holding(whole.nodes(), cs, start);
        if (start.face < 0) {
          EXPECT_TRUE(seeds.empty());
        }
        if (seeds.empty())
          for (const Edge& e : whole.edges_from(rays, start, -1, theta)) seeds.push_back(e.target);
        std::vector<char> reached(whole.nodes().size(), 0);
        std::vector<int> stack;
        for (const int v : seeds)
          if (!reached[static_cast<std::size_t>(v)]) reached[static_cast<std::size_t>(v)] = 1, stack.push_back(v);
        while (!stack.empty()) {
          const int v = stack.back();
          stack.pop_back();
          std::vector<int> next;
          for (const Edge& e : whole.out_edges(v)) next.push_back(e.target);
          const Node& n = whole.nodes()[static_cast<std::size_t>(v)];
          for (std::size_t h = 0; h < whole.nodes().size(); ++h) {
            const Node& m = whole.nodes()[h];
            if (m.face == n.face && m.start <= n.start + cs.tolerance() &&
                m.start + m.length >= n.start + n.length - cs.tolerance())
              next.push_back(static_cast<int>(h));
          }
          for (const int w : next)
            if (!reached[static_cast<std::size_t>(w)]) reached[static_cast<std::size_t>(w)] = 1, stack.push_back(w);
        }
        const std::string what = std::string(map) + " at " + std::to_string(theta / kDeg) + " degrees from (" +
                                 std::to_string(start.p.x()) + ", " + std::to_string(start.p.y()) + ")";
        ASSERT_EQ(part.nodes().size(), whole.nodes().size()) << what;
        std::size_t in_closure = 0;
        for (std::size_t v = 0; v < whole.nodes().size(); ++v) {
          const auto got = part.out_edges(static_cast<int>(v));
          if (!reached[v]) {
            EXPECT_TRUE(got.empty()) << what << ": node " << v << " is out of reach";
            ++left_out;
            continue;
          }
          ++in_closure;
          const auto want = whole.out_edges(static_cast<int>(v));
          ASSERT_EQ(got.size(), want.size()) << what << ": node " << v;
          for (std::size_t k = 0; k < got.size(); ++k) {
            EXPECT_EQ(got[k].target, want[k].target) << what;
            EXPECT_EQ(got[k].u, want[k].u) << what;
            EXPECT_EQ(got[k].p, want[k].p) << what;
            EXPECT_EQ(got[k].q, want[k].q) << what;
          }
        }
        EXPECT_GE(part.sources_built(), in_closure) << what << ": the holders' tolerance is wider than the router's";
        EXPECT_GT(in_closure, 0u) << what;
      }
    }
  }
  EXPECT_GT(left_out, 0u) << "no start left a node out: the restriction went untested";
}

TEST(SegmentGraph, CandidatesByRaysOnTheMazeEqualAllPairs) {
  const Environment env = io::read_map(testing::repo_path("maps/maze.yaml")).environment;
  const ConfigurationSpace cs = room_cspace(env);
  const RayShooter rays(cs);
  const std::vector<Node> nodes = place_layers(cs, table_one_layers());
  for (const double theta : {1 * kDeg, 2.5 * kDeg}) {
    const SegmentGraph by_rays = SegmentGraph::build(rays, nodes, {theta, 2, TargetSearch::kRays});
    const SegmentGraph all = SegmentGraph::build(rays, nodes, {theta, 2, TargetSearch::kAllPairs});
    ASSERT_GT(all.edges().size(), 10000u);
    expect_same_edges(by_rays.edges(), all.edges(), "maze at " + std::to_string(theta / kDeg) + " degrees");
  }
}

TEST(LemonGraphs, StrongComponentsAreMutualReachabilityInTopologicalOrder) {
  const Environment env = io::read_map(testing::repo_path("maps/small/two_rooms_door.yaml")).environment;
  const ConfigurationSpace cs = room_cspace(env);
  const RayShooter rays(cs);
  const SegmentGraph g = SegmentGraph::build(rays, place_layers(cs, table_one_layers()), {1.5 * kDeg, 2});
  std::vector<lemon_graphs::Arc> arcs;
  for (const Edge& e : g.edges()) arcs.push_back({e.source, e.target, 0});
  const int n = static_cast<int>(g.nodes().size());
  int count = 0;
  const std::vector<int> component = lemon_graphs::strong_components(n, arcs, &count);
  ASSERT_GT(count, 1);
  // Two nodes share a component exactly when each reaches the other (Floyd-Warshall, an
  // independent computation).
  const std::vector<int> hops = floyd_warshall(g);
  const auto reaches = [&](int u, int v) { return hops[static_cast<std::size_t>(u) * static_cast<std::size_t>(n) + static_cast<std::size_t>(v)] <= n; };
  for (int u = 0; u < n; ++u)
    for (int v = 0; v < n; ++v)
      ASSERT_EQ(component[static_cast<std::size_t>(u)] == component[static_cast<std::size_t>(v)], reaches(u, v) && reaches(v, u))
          << u << " " << v;
  for (const lemon_graphs::Arc& a : arcs)
    EXPECT_LE(component[static_cast<std::size_t>(a.tail)], component[static_cast<std::size_t>(a.head)]) << "topological";
  // The arcs in another order (not sorted by tail): the same partition.
  std::vector<lemon_graphs::Arc> reversed(arcs.rbegin(), arcs.rend());
  int reversed_count = 0;
  const std::vector<int> other = lemon_graphs::strong_components(n, reversed, &reversed_count);
  EXPECT_EQ(reversed_count, count);
  for (const lemon_graphs::Arc& a : arcs)
    EXPECT_EQ(other[static_cast<std::size_t>(a.tail)] == other[static_cast<std::size_t>(a.head)],
              component[static_cast<std::size_t>(a.tail)] == component[static_cast<std::size_t>(a.head)]);
}

TEST(Reachability, SearchAndFloydWarshallAgree) {
  const Environment env = io::read_map(testing::repo_path("maps/small/two_rooms_door.yaml")).environment;
  const ConfigurationSpace cs = room_cspace(env);
  const RayShooter rays(cs);
  const SegmentGraph g = SegmentGraph::build(rays, place_layers(cs, table_one_layers()), {1.5 * kDeg, 2});
  const GraphComponents scc(g);
  ASSERT_GT(scc.count(), 1);
  const std::vector<int> hops = floyd_warshall(g);
  for (const int start : {0, static_cast<int>(g.nodes().size()) / 2}) {
    const Reachability bfs = Reachability::by_search(g, start);
    const Reachability fw = Reachability::from_matrix(g, hops, start);
    for (int v = 0; v < static_cast<int>(g.nodes().size()); ++v) {
      ASSERT_EQ(bfs.from_start(v), fw.from_start(v));
      ASSERT_EQ(bfs.to_start(v), fw.to_start(v));
      // Same SCC as the start <=> reachable both ways.
      EXPECT_EQ(scc.of(v) == scc.of(start),
                bfs.from_start(v) && bfs.to_start(v));
      if (bfs.from_start(v)) {
        const auto path = bfs.path_from_start(v);
        ASSERT_EQ(path, fw.path_from_start(v));
        int at = start;  // the path is connected and ends at v
        for (const std::size_t e : path) {
          ASSERT_EQ(g.edges()[e].source, at);
          at = g.edges()[e].target;
        }
        EXPECT_EQ(at, v);
      }
      if (bfs.to_start(v)) {
        ASSERT_EQ(bfs.path_to_start(v), fw.path_to_start(v));
      }
    }
  }
}

}  // namespace
}  // namespace surecover
