// Purpose: the graph builders (planner/graph/graph_builder.h, adaptive_nodes.h): the
// adaptive graph keeps the paper's layer nodes and adds face, corner and landing segments
// within its node budget; on degenerate faces (shorter than every layer, collinear
// neighbours, a gap exactly 2 rho wide) every edge still lands inside its target; the
// graph does not depend on the thread count; a start that reaches little gets the landing
// rounds where it can be.
#include "planner/graph/adaptive_nodes.h"
#include "planner/graph/graph_builder.h"
#include "planner/plan/conditioned_map.h"
#include "planner/plan/start_choice.h"

#include "io/map_reader.h"
#include "support/claimed_plan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <utility>
#include <cmath>
#include <numbers>
#include <string>

namespace surecover {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

Environment load(const std::string& map) { return io::read_map(testing::repo_path(map)).environment; }

Environment polygon_map(const Ring& outer) {
  Polygon p;
  p.outer = outer;
  return Environment::from_polygon(p);
}

GraphSettings settings(GraphKind kind) {
  GraphSettings s;
  s.kind = kind;
  return s;
}

double length_of(const Vec2& a, const Vec2& b) { return (b - a).norm(); }

// Every edge's landing segment lies on its target node's segment, or on a node's sub-arc
// (within 1e-9 m), and its heading is finite.
void expect_edges_land_in_targets(const SegmentGraph& g, const ConfigurationSpace& cs, const std::string& what) {
  for (const Edge& e : g.edges()) {
    const Node& t = g.nodes()[static_cast<std::size_t>(e.target)];
    ASSERT_GT(t.length, 0.0) << what;
    if (g.on_arc(e.target)) {
      const Arc& arc = cs.arc_of(t.face);
      for (const Vec2& x : {e.p, e.q}) {
        EXPECT_NEAR((x - arc.centre).norm(), arc.radius, 1e-9) << what;
        const double along = arc.arc_length_of(x);
        EXPECT_GE(along, t.start - 1e-9) << what;
        EXPECT_LE(along, t.start + t.length + 1e-9) << what;
      }
    } else {
      const Vec2 d = t.q - t.p;
      const double len = d.norm();
      for (const Vec2& x : {e.p, e.q}) {
        const double along = (x - t.p).dot(d) / len;
        EXPECT_GE(along, -1e-9) << what;
        EXPECT_LE(along, len + 1e-9) << what;
        EXPECT_NEAR(cross(d / len, x - t.p), 0.0, 1e-9) << what;
      }
    }
    EXPECT_TRUE(std::isfinite(e.u)) << what;
  }
}

TEST(GraphBuilder, AdaptiveGraphKeepsThePapersNodesAndAddsWithinItsBudget) {
  const Environment env = load("maps/small/l_shape.yaml");
  const ConditionedMap map(env, 0.3);
  GraphReport paper_report, adaptive_report;
  const SegmentGraph paper = build_graph(map.rays(), settings(GraphKind::kPaper), 2 * kDeg, 2, &paper_report);
  GraphSettings a = settings(GraphKind::kAdaptive);
  a.adaptive.min_extra_nodes = 0;  // the budget alone: node_budget x layer nodes
  a.adaptive.later_round_extra = 0.0;  // and no second round beyond it
  const SegmentGraph adaptive = build_graph(map.rays(), a, 2 * kDeg, 2, &adaptive_report);
  EXPECT_EQ(paper_report.layer_nodes, paper.nodes().size());
  EXPECT_EQ(paper_report.face_nodes + paper_report.corner_nodes + paper_report.landing_nodes, 0u);
  EXPECT_EQ(adaptive_report.layer_nodes, paper.nodes().size());
  EXPECT_GT(adaptive.nodes().size(), paper.nodes().size());
  // Nodes on faces within the budget; nodes on arcs and gap segments on top of it, arcs at
  // most arc_share of the landing nodes the budget left room for.
  const double budget = a.adaptive.node_budget * static_cast<double>(paper.nodes().size());
  const auto on_faces =
      static_cast<double>(adaptive.nodes().size() - adaptive_report.arc_nodes - adaptive_report.gap_nodes);
  EXPECT_LE(on_faces, budget);
  EXPECT_LE(static_cast<double>(adaptive_report.arc_nodes), a.adaptive.arc_share * (budget - static_cast<double>(paper.nodes().size())));
  EXPECT_EQ(adaptive_report.layer_nodes + adaptive_report.face_nodes + adaptive_report.corner_nodes +
                adaptive_report.gap_nodes + adaptive_report.landing_nodes,
            adaptive.nodes().size());
  // Every layer node is in the adaptive graph, unchanged.
  std::vector<std::pair<std::array<double, 4>, int>> have;
  for (const Node& n : adaptive.nodes()) have.push_back({{n.p.x(), n.p.y(), n.q.x(), n.q.y()}, n.face});
  std::sort(have.begin(), have.end());
  for (const Node& n : paper.nodes())
    EXPECT_TRUE(std::binary_search(have.begin(), have.end(), std::pair{std::array{n.p.x(), n.p.y(), n.q.x(), n.q.y()}, n.face}))
        << n.p.transpose() << " - " << n.q.transpose();
  EXPECT_GT(adaptive.edges().size(), paper.edges().size());
  expect_edges_land_in_targets(adaptive, map.cspace(), "l_shape adaptive");
  // A smaller budget gives fewer nodes.
  a.adaptive.node_budget = 1.5;
  GraphReport smaller_report;
  const SegmentGraph smaller = build_graph(map.rays(), a, 2 * kDeg, 2, &smaller_report);
  EXPECT_LT(smaller.nodes().size(), adaptive.nodes().size());
  EXPECT_LE(static_cast<double>(smaller.nodes().size() - smaller_report.arc_nodes - smaller_report.gap_nodes),
            1.5 * paper.nodes().size());
  // With the default extra a second round grows beyond the filled budget, by at most that
  // share of the first round's nodes (and its own arc nodes).
  a.adaptive.node_budget = 3.0;
  a.adaptive.later_round_extra = 0.25;
  a.adaptive.landing_rounds = 2;
  GraphReport two_report;
  const SegmentGraph two = build_graph(map.rays(), a, 2 * kDeg, 2, &two_report);
  EXPECT_EQ(adaptive_report.landing_rounds, 1);
  EXPECT_EQ(two_report.landing_rounds, 2);
  EXPECT_GT(two.nodes().size(), adaptive.nodes().size());
  const double first_round = static_cast<double>(adaptive_report.landing_nodes);
  EXPECT_LE(static_cast<double>(two.nodes().size() - adaptive.nodes().size()),
            (1.0 + a.adaptive.arc_share) * 0.25 * first_round + 1.0);
  // A third round (the default) grows from the second's nodes, by at most that share of them.
  a.adaptive.landing_rounds = 3;
  GraphReport three_report;
  const SegmentGraph three = build_graph(map.rays(), a, 2 * kDeg, 2, &three_report);
  EXPECT_EQ(three_report.landing_rounds, 3);
  EXPECT_GT(three.nodes().size(), two.nodes().size());
  const double second_round = static_cast<double>(two_report.landing_nodes - adaptive_report.landing_nodes);
  EXPECT_LE(static_cast<double>(three.nodes().size() - two.nodes().size()),
            (1.0 + a.adaptive.arc_share) * 0.25 * second_round + 1.0);
  expect_edges_land_in_targets(three, map.cspace(), "l_shape adaptive, three rounds");
}

TEST(GraphBuilder, FacesShorterThanEveryLayerGetSegments) {
  // A room with a 0.2 m notch: C's faces along the notch's mouth are shorter than the
  // smallest layer (0.25 m), so the paper graph has no node on them.
  const Environment env = polygon_map({{0, 0}, {4, 0}, {4, 4}, {2.1, 4}, {2.1, 3.8}, {1.9, 3.8}, {1.9, 4}, {0, 4}});
  const ConditionedMap map(env, 0.3);
  const ConfigurationSpace& cs = map.cspace();
  double shortest = 1e9;
  for (const Face& f : cs.faces()) shortest = std::min(shortest, f.length());
  ASSERT_LT(shortest, 0.25);
  const std::vector<Node> nodes = face_segments(cs, 0.25, 0.02);
  ASSERT_FALSE(nodes.empty());
  for (const Node& n : nodes) {
    const Face& f = cs.faces()[static_cast<std::size_t>(n.face)];
    EXPECT_LT(f.length(), 0.25);
    EXPECT_LE(length_of(n.p, n.q), f.length() + 1e-12);
    EXPECT_GE(length_of(n.p, n.q), 0.02 - 1e-12);
    EXPECT_NEAR(cross(f.unit(), n.p - f.a), 0.0, 1e-9);
    EXPECT_NEAR(cross(f.unit(), n.q - f.a), 0.0, 1e-9);
  }
  GraphReport report;
  const SegmentGraph g = build_graph(map.rays(), settings(GraphKind::kAdaptive), 1 * kDeg, 2, &report);
  EXPECT_GT(report.face_nodes, 0u);
  expect_edges_land_in_targets(g, cs, "notch");
}

TEST(GraphBuilder, CornerSegmentsEndAtTheCorner) {
  const Environment env = load("maps/small/square.yaml");
  const ConditionedMap map(env, 0.3);
  const std::vector<Node> corners = corner_segments(map.cspace(), 0.02);
  ASSERT_FALSE(corners.empty());
  // Every corner segment has one end at a vertex of C (the square's C is a 3.4 m square
  // with corners at 0.3 and 3.7).
  for (const Node& n : corners) {
    const auto at_corner = [](const Vec2& x) {
      const auto near = [](double v) { return std::abs(v - 0.3) < 1e-9 || std::abs(v - 3.7) < 1e-9; };
      return near(x.x()) && near(x.y());
    };
    EXPECT_TRUE(at_corner(n.p) || at_corner(n.q)) << n.p.transpose() << " - " << n.q.transpose();
  }
}

TEST(GraphBuilder, DegenerateMapsGiveEdgesInsideTheirTargets) {
  for (const char* m : {"maps/small/collinear.yaml", "maps/small/tiny_faces.yaml", "maps/small/hole_touching_wall.yaml",
                        "maps/small/narrow_passage.yaml", "maps/small/two_rooms_door.yaml"}) {
    const Environment env = load(m);
    const ConditionedMap map(env, 0.3);
    const SegmentGraph g = build_graph(map.rays(), settings(GraphKind::kAdaptive), 1.5 * kDeg, 2);
    EXPECT_FALSE(g.nodes().empty()) << m;
    expect_edges_land_in_targets(g, map.cspace(), m);
  }
  // A gap exactly 2 rho wide: C pinches to a point between the two rooms.
  const double rho = 0.3;
  const Environment pinch = polygon_map({{0, 0}, {3, 0}, {3, 1.2}, {3.2, 1.2}, {3.2, 0}, {6.2, 0}, {6.2, 3}, {3.2, 3},
                                         {3.2, 1.2 + 2 * rho}, {3, 1.2 + 2 * rho}, {3, 3}, {0, 3}});
  const ConditionedMap map(pinch, rho);
  const SegmentGraph g = build_graph(map.rays(), settings(GraphKind::kAdaptive), 1 * kDeg, 2);
  EXPECT_FALSE(g.nodes().empty());
  expect_edges_land_in_targets(g, map.cspace(), "gap of 2 rho");
}

TEST(GraphBuilder, LandingSegmentsOnArcsLieOnTheirArcsAndCanBeTurnedOff) {
  // Three rooms with doors in line: rays through the first door meet the second door's jamb.
  const Environment env = load("maps/small/doors_in_line.yaml");
  const ConditionedMap map(env, 0.3);
  const ConfigurationSpace& cs = map.cspace();
  GraphReport report;
  const SegmentGraph g = build_graph(map.rays(), settings(GraphKind::kAdaptive), 1 * kDeg, 2, &report);
  EXPECT_GT(report.arc_nodes, 0u);
  EXPECT_LE(report.arc_nodes, report.landing_nodes);
  std::size_t on_arcs = 0;
  bool edge_from_arc = false;
  for (std::size_t v = 0; v < g.nodes().size(); ++v) {
    const Node& n = g.nodes()[v];
    if (!g.on_arc(static_cast<int>(v))) continue;
    ++on_arcs;
    const Arc& arc = cs.arc_of(n.face);
    EXPECT_NEAR((n.p - arc.centre).norm(), arc.radius, 1e-9);
    EXPECT_NEAR((n.q - arc.centre).norm(), arc.radius, 1e-9);
    EXPECT_NEAR(arc.arc_length_of(n.p), n.start, 1e-9);
    EXPECT_NEAR(arc.arc_length_of(n.q), n.start + n.length, 1e-9);
    EXPECT_GE(n.start, -1e-9);
    EXPECT_LE(n.start + n.length, arc.length() + 1e-9);
    edge_from_arc = edge_from_arc || !g.out_edges(static_cast<int>(v)).empty();
  }
  EXPECT_EQ(on_arcs, report.arc_nodes);
  EXPECT_TRUE(edge_from_arc);  // the robot leaves a corner again
  expect_edges_land_in_targets(g, cs, "doors in line");

  GraphSettings off = settings(GraphKind::kAdaptive);
  off.adaptive.arc_segments = false;
  GraphReport off_report;
  const SegmentGraph faces_only = build_graph(map.rays(), off, 1 * kDeg, 2, &off_report);
  EXPECT_EQ(off_report.arc_nodes, 0u);
  for (std::size_t v = 0; v < faces_only.nodes().size(); ++v) EXPECT_FALSE(faces_only.on_arc(static_cast<int>(v)));
}

TEST(GraphBuilder, NoLandingSegmentIsHeldSnuglyByAnotherOfItsRound) {
  // Dense fans give many nearly equal images of one place; a node placed earlier in the
  // round that holds another within `snug` times its length makes that one redundant (as a
  // node already in the graph does for the image itself). Checked on a round with room for
  // every candidate and on one with a small budget (which then goes to other places, not to
  // near copies).
  const Environment env = load("maps/small/two_rooms_door.yaml");
  const ConditionedMap map(env, 0.3);
  const ConfigurationSpace& cs = map.cspace();
  const std::vector<Node> nodes = place_layers(cs, table_one_layers());
  const double tol = cs.tolerance();
  for (const std::size_t budget : {std::size_t{100000}, std::size_t{40}}) {
    LandingSettings ls;
    ls.theta_max = 1 * kDeg;
    ls.max_new = budget;
    ls.max_new_on_arcs = budget;
    ls.threads = 2;
    const std::vector<Node> landed = landing_segments(map.rays(), nodes, 0, ls);
    ASSERT_GT(landed.size(), 10u) << budget;
    EXPECT_LE(landed.size(), 2 * budget) << budget;
    const auto holds = [&](const Node& h, const Node& n) {
      return h.face == n.face && h.start <= n.start + tol && h.start + h.length >= n.start + n.length - tol &&
             h.length <= ls.snug * n.length * (1 - 1e-9);
    };
    for (std::size_t i = 0; i < landed.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        EXPECT_FALSE(holds(landed[j], landed[i])) << budget << " " << j << " holds " << i;
  }
}

TEST(GraphBuilder, TheGraphDoesNotDependOnTheThreadCount) {
  const Environment env = load("maps/small/room_with_hole.yaml");
  const ConditionedMap map(env, 0.3);
  const SegmentGraph one = build_graph(map.rays(), settings(GraphKind::kAdaptive), 1.5 * kDeg, 1);
  for (const int threads : {2, 4}) {
    const SegmentGraph other = build_graph(map.rays(), settings(GraphKind::kAdaptive), 1.5 * kDeg, threads);
    ASSERT_EQ(one.nodes().size(), other.nodes().size());
    ASSERT_EQ(one.edges().size(), other.edges().size());
    for (std::size_t i = 0; i < one.edges().size(); ++i) {
      EXPECT_EQ(one.edges()[i].target, other.edges()[i].target);
      EXPECT_EQ(one.edges()[i].u, other.edges()[i].u);
    }
  }
}

TEST(GraphBuilder, TheEdgeLimitLowersTheNodeBudget) {
  // On the L-shaped room at 2 degrees the node budget (3 x the layer nodes) binds under the
  // default edge limit; at the smallest limit the budget is cut towards the nodes placed
  // before the landing rounds, and a larger limit than the default changes nothing there.
  const Environment env = load("maps/small/l_shape.yaml");
  const ConditionedMap map(env, 0.3);
  GraphSettings a = settings(GraphKind::kAdaptive);
  a.adaptive.min_extra_nodes = 0;
  const auto nodes_with = [&](std::size_t max_edges, GraphReport* report) {
    a.adaptive.max_edges = max_edges;
    return build_graph(map.rays(), a, 2 * kDeg, 2, report).nodes().size();
  };
  GraphReport least_report, default_report, larger_report;
  const std::size_t least = nodes_with(kMinMaxEdges, &least_report);
  const std::size_t standard = nodes_with(AdaptiveGraphSettings{}.max_edges, &default_report);
  const std::size_t larger = nodes_with(4 * AdaptiveGraphSettings{}.max_edges, &larger_report);
  EXPECT_LT(least, standard);
  EXPECT_LT(least_report.landing_nodes, default_report.landing_nodes);
  EXPECT_EQ(larger, standard) << "the node budget binds, not the edge limit";
}

TEST(GraphBuilder, AStartThatReachesLittleGetsTheLandingRoundsWhereItCanBe) {
  // Two rooms that no robot passes between (maps/small/narrow_passage.yaml: C is two
  // components), the start in the left one, which holds about half of the initial nodes
  // (the default focus_below, 0.5, is just above them: 1 here). Without the focus the
  // landing rounds ask both rooms alike; with it the nodes out of reach are left out and
  // more rounds from the reached ones spend their budget, so more of the graph lies where
  // the robot can be.
  const Environment env = load("maps/small/narrow_passage.yaml");
  const ConditionedMap map(env, 0.3);
  const StateSegment start = locate_on_boundary(map.cspace(), Vec2(0.3, 1.0)).state;
  GraphSettings spread = settings(GraphKind::kAdaptive);
  spread.adaptive.focus_below = 0.0;
  GraphSettings focus = settings(GraphKind::kAdaptive);
  focus.adaptive.focus_below = 1.0;
  GraphReport spread_report, focused_report, whole_report;
  const SegmentGraph a = build_graph(map.rays(), spread, 1 * kDeg, 2, &spread_report, start);
  const SegmentGraph b = build_graph(map.rays(), focus, 1 * kDeg, 2, &focused_report, start);
  const SegmentGraph whole = build_graph(map.rays(), focus, 1 * kDeg, 2, &whole_report);
  EXPECT_FALSE(spread_report.focused);
  EXPECT_TRUE(focused_report.focused);
  EXPECT_FALSE(whole_report.focused) << "no start, no focus";
  EXPECT_EQ(a.nodes().size(), whole.nodes().size()) << "unfocused, a start changes only which nodes get edges";
  EXPECT_GT(focused_report.sources, spread_report.sources) << "more nodes where the start leads";
  EXPECT_LT(spread_report.sources, a.nodes().size()) << "the other room is out of reach";
  for (std::size_t v = 0; v < b.nodes().size(); ++v)
    EXPECT_TRUE(b.built_from(static_cast<int>(v)) || is_landing_node(b.nodes()[v]))
        << "a node placed before the rounds and out of reach is left out: " << v;
  expect_edges_land_in_targets(b, map.cspace(), "focused");
}

// The openings of two_rooms_door.yaml in C at most 1 m wide, worked out by hand: between
// the circles of radius rho about the door's four jambs (3.0, 0.9), (3.2, 0.9), (3.2, 2.1),
// (3.0, 2.1), along the line of each pair's centres (the pairs on one side of the door are
// closer than 2 rho: no opening between them). Wider ones, up to the largest layer, lie
// between a jamb and the far wall of a room (2.4 m).
std::vector<std::pair<Vec2, Vec2>> door_openings(double rho) {
  const Vec2 jambs[] = {{3.0, 0.9}, {3.2, 0.9}, {3.2, 2.1}, {3.0, 2.1}};
  std::vector<std::pair<Vec2, Vec2>> out;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) {
      const Vec2 d = jambs[j] - jambs[i];
      if (d.norm() <= 2 * rho) continue;
      const Vec2 u = d / d.norm();
      out.push_back({jambs[i] + rho * u, jambs[j] - rho * u});
    }
  return out;
}

// Whether the ray x + t d (t > 0) crosses segment [a, b].
bool crosses(const Vec2& x, const Vec2& d, const Vec2& a, const Vec2& b) {
  const Vec2 e = b - a;
  const double den = cross(d, e);
  if (std::abs(den) < 1e-12) return false;
  const double t = cross(a - x, e) / den, mu = cross(a - x, d) / den;
  return t > 0 && mu >= 0 && mu <= 1;
}

TEST(GraphBuilder, GapSegmentsSeeAWholeDoorFromTheirStretch) {
  const Environment env = load("maps/small/two_rooms_door.yaml");
  const ConditionedMap map(env, 0.3);
  const ConfigurationSpace& cs = map.cspace();
  const double theta = 2 * kDeg;
  const std::vector<Node> layers = place_layers(cs, table_one_layers());
  const std::vector<Node> gaps = gap_segments(map.rays(), layers, theta, 0.02, 1.0);
  ASSERT_FALSE(gaps.empty());
  const auto openings = door_openings(0.3);
  ASSERT_EQ(openings.size(), 4u);
  for (const Node& n : gaps) {
    SCOPED_TRACE(::testing::PrintToString(n.p.transpose()) + " - " + ::testing::PrintToString(n.q.transpose()));
    ASSERT_FALSE(cs.is_arc(n.face));
    const Face& f = cs.faces()[static_cast<std::size_t>(n.face)];
    EXPECT_NEAR(cross(f.unit(), n.p - f.a), 0.0, 1e-9);
    EXPECT_NEAR(cross(f.unit(), n.q - f.a), 0.0, 1e-9);
    EXPECT_GE(n.length, 0.02 - 1e-12);
    // Some heading sends both extremal rays from every point of the stretch through one
    // opening: scanned every 0.1 degree, the whole stretch sampled at five points.
    bool seen = false;
    for (int k = 0; k < 3600 && !seen; ++k) {
      const double u = k * 0.1 * kDeg;
      for (const auto& [a, b] : openings) {
        bool all = true;
        for (int i = 0; i <= 4 && all; ++i) {
          const Vec2 x = n.p + (n.q - n.p) * (i / 4.0);
          all = crosses(x, direction(u - theta), a, b) && crosses(x, direction(u + theta), a, b);
        }
        seen = seen || all;
      }
    }
    EXPECT_TRUE(seen);
  }
  // None is held snugly by a layer node or by another gap segment.
  for (std::size_t i = 0; i < gaps.size(); ++i)
    for (std::size_t j = 0; j < gaps.size() + layers.size(); ++j) {
      const Node& h = j < gaps.size() ? gaps[j] : layers[j - gaps.size()];
      if (j == i || h.face != gaps[i].face) continue;
      const bool holds = h.start <= gaps[i].start + 1e-9 && h.start + h.length >= gaps[i].start + gaps[i].length - 1e-9;
      const bool before = j >= gaps.size() || j < i;  // a layer node, or a gap segment returned before it
      EXPECT_FALSE(holds && h.length <= 1.5 * gaps[i].length && before) << i << " held by " << j;
    }
}

TEST(GraphBuilder, GapSegmentsNeedAnOpeningAndCanBeTurnedOff) {
  // The square has no corner of W that juts into the room (no arc of C): no opening.
  const ConditionedMap square(load("maps/small/square.yaml"), 0.3);
  EXPECT_TRUE(gap_segments(square.rays(), {}, 1 * kDeg, 0.02, 3.0).empty());
  // A door exactly 2 rho wide: C pinches to a point there, which is no opening (openings up
  // to 1 m: wider ones lie between a jamb and a room's far wall).
  const double rho = 0.3;
  const ConditionedMap pinch(polygon_map({{0, 0}, {3, 0}, {3, 1.2}, {3.2, 1.2}, {3.2, 0}, {6.2, 0}, {6.2, 3}, {3.2, 3},
                                          {3.2, 1.2 + 2 * rho}, {3, 1.2 + 2 * rho}, {3, 3}, {0, 3}}),
                             rho);
  EXPECT_TRUE(gap_segments(pinch.rays(), {}, 1 * kDeg, 0.02, 1.0).empty());
  // The door is passed from gap segments: some edge from one leaves its room.
  const ConditionedMap door(load("maps/small/two_rooms_door.yaml"), rho);
  GraphReport on_report, off_report;
  const SegmentGraph on = build_graph(door.rays(), settings(GraphKind::kAdaptive), 2 * kDeg, 2, &on_report);
  EXPECT_GT(on_report.gap_nodes, 0u);
  bool through = false;
  for (std::size_t v = 0; v < on.nodes().size(); ++v) {
    if (!is_gap_node(on.nodes()[v])) continue;
    const double x = on.nodes()[v].p.x();
    for (const Edge& e : on.out_edges(static_cast<int>(v))) through = through || (x < 3.0) != (e.p.x() < 3.0);
  }
  EXPECT_TRUE(through);
  expect_edges_land_in_targets(on, door.cspace(), "two rooms, gap segments");
  GraphSettings off = settings(GraphKind::kAdaptive);
  off.adaptive.gap_segments = false;
  const SegmentGraph without = build_graph(door.rays(), off, 2 * kDeg, 2, &off_report);
  EXPECT_EQ(off_report.gap_nodes, 0u);
  EXPECT_EQ(without.nodes().size() + on_report.gap_nodes, on.nodes().size());
}

TEST(GraphBuilder, BadSettingsAreRefused) {
  GraphSettings s;
  s.adaptive.node_budget = 0.5;
  EXPECT_THROW(validate_graph_settings(s), std::invalid_argument);
  s.adaptive.node_budget = 101;
  EXPECT_THROW(validate_graph_settings(s), std::invalid_argument);
  s = GraphSettings{};
  s.layers.clear();
  EXPECT_THROW(validate_graph_settings(s), std::invalid_argument);
  s = GraphSettings{};
  s.adaptive.arc_share = -1;
  EXPECT_THROW(validate_graph_settings(s), std::invalid_argument);
  s = GraphSettings{};
  s.adaptive.max_edges = kMinMaxEdges - 1;
  EXPECT_THROW(validate_graph_settings(s), std::invalid_argument);
  s.adaptive.max_edges = kMaxMaxEdges + 1;
  EXPECT_THROW(validate_graph_settings(s), std::invalid_argument);
  s.adaptive.max_edges = kMinMaxEdges;
  EXPECT_NO_THROW(validate_graph_settings(s));
  s = GraphSettings{};
  s.adaptive.later_round_extra = std::nan("");
  EXPECT_THROW(validate_graph_settings(s), std::invalid_argument);
  s = GraphSettings{};
  for (const double bad : {-0.1, 1.5, std::nan("")}) {
    s.adaptive.focus_below = bad;
    EXPECT_THROW(validate_graph_settings(s), std::invalid_argument) << bad;
  }
  s.adaptive.focus_below = 0.0;
  EXPECT_NO_THROW(validate_graph_settings(s));
  EXPECT_EQ(parse_graph_kind("paper"), GraphKind::kPaper);
  EXPECT_EQ(parse_graph_kind("adaptive"), GraphKind::kAdaptive);
  EXPECT_THROW(parse_graph_kind("table"), std::invalid_argument);
}

}  // namespace
}  // namespace surecover
