// Purpose: the routers (planner/plan/route.h) through plan_coverage: the tour chains each
// step from the image of the previous one, is far shorter than Algorithm 1's route over
// the same graph and covers as much within its tolerance, keeps its budgets exactly, and
// gives the same plan on 1, 2 and 4 threads; on an open floor it keeps the slivers; a door
// between two rooms is passed; a start among components of one node still moves; one-way
// edges count for what they cover on the way.
#include "planner/plan/planner.h"

#include "planner/graph/graph_builder.h"
#include "planner/plan/components.h"
#include "planner/plan/conditioned_map.h"
#include "planner/plan/coverage_candidates.h"
#include "planner/plan/edge_regions.h"
#include "planner/plan/route_graph.h"
#include "planner/plan/route_paper.h"
#include "planner/plan/route_tour.h"
#include "planner/plan/start_choice.h"

#include "io/map_reader.h"
#include "planner/geometry/boost_geometry.h"
#include "support/claimed_plan.h"

#include <boost/geometry/algorithms/covered_by.hpp>

#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <map>
#include <numbers>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace surecover {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

Environment load(const std::string& map) { return io::read_map(testing::repo_path(map)).environment; }

PlannerOptions options_at(double theta_deg, RouterKind router) {
  PlannerOptions o;
  o.theta_max = theta_deg * kDeg;
  o.route.router = router;
  o.threads = 2;
  return o;
}

// Whether x lies on segment [p, q] within `tol` metres.
bool on_segment(const Vec2& x, const Vec2& p, const Vec2& q, double tol) {
  const Vec2 d = q - p;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0 ? std::clamp((x - p).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (p + t * d - x).norm() <= tol;
}

// Violations the independent simulator finds in the plan (10 random trials of each policy,
// 300 region points).
int simulator_violations(const Environment& env, const PlannerOptions& options, const PlanResult& r) {
  sim::ValidationOptions v;
  v.random_trials = 10;
  v.region_points = 300;
  return sim::validate_plan(testing::claimed_plan(env, options, r), v).violation_count;
}

// Whether x lies within `tol` metres of the states of a step's source: the segment [p, q],
// or with an arc centre the shorter arc of radius `rho` from p to q.
bool in_source(const Vec2& x, const PlanStep& s, double rho, double tol) {
  if (!s.from_arc_centre) return on_segment(x, s.from_p, s.from_q, tol);
  const Vec2 c = *s.from_arc_centre;
  const bool between = cross(s.from_p - c, x - c) * cross(s.from_p - c, s.from_q - c) >= -tol &&
                       cross(x - c, s.from_q - c) * cross(s.from_p - c, s.from_q - c) >= -tol;
  return std::abs((x - c).norm() - rho) <= tol && (between || (x - s.from_p).norm() <= tol || (x - s.from_q).norm() <= tol);
}

TEST(TourRouter, EachStepLeavesFromASegmentHoldingThePreviousImage) {
  for (const auto& [map, theta] : {std::pair{"maps/small/l_shape.yaml", 1.0}, std::pair{"maps/small/room_with_hole.yaml", 2.0},
                                   std::pair{"maps/small/two_rooms_door.yaml", 1.0}}) {
    const PlanResult r = plan_coverage(load(map), options_at(theta, RouterKind::kTour));
    ASSERT_GT(r.steps.size(), 2u) << map;
    EXPECT_TRUE(on_segment(r.start, r.steps[0].from_p, r.steps[0].from_q, 1e-9)) << map;
    for (std::size_t k = 1; k < r.steps.size(); ++k) {
      const PlanStep& before = r.steps[k - 1];
      const PlanStep& step = r.steps[k];
      ASSERT_EQ(before.to_arc_centre.has_value(), step.from_arc_centre.has_value()) << map << ": step " << k;
      ASSERT_TRUE(in_source(before.to_p, step, 0.3, 1e-9) && in_source(before.to_q, step, 0.3, 1e-9))
          << map << ": step " << k << " assumes states the robot may not be in";
    }
  }
}

TEST(TourRouter, ShorterThanAlgorithmOneAndCoversAsMuch) {
  for (const auto& [map, theta] : {std::pair{"maps/small/square.yaml", 1.0}, std::pair{"maps/small/l_shape.yaml", 2.0},
                                   std::pair{"maps/small/two_rooms_door.yaml", 1.5}, std::pair{"maps/small/room_with_hole.yaml", 2.0}}) {
    const Environment env = load(map);
    const PlanResult paper = plan_coverage(env, options_at(theta, RouterKind::kPaper));
    const PlanResult tour = plan_coverage(env, options_at(theta, RouterKind::kTour));
    SCOPED_TRACE(map);
    EXPECT_EQ(paper.router, RouterKind::kPaper);
    EXPECT_EQ(tour.router, RouterKind::kTour);
    EXPECT_EQ(paper.nodes, tour.nodes);  // the same graph
    // The tour may give up coverage_tolerance (0.001) of the ratio; leaving the start's
    // component may give it more. (Before the tolerance was held on the walk itself,
    // dropping the edges a walk's deadheads covered lost more: room_with_hole at 2 degrees
    // 0.0017 below, l_shape at 2 degrees 0.0012.)
    EXPECT_GE(tour.coverage_ratio, paper.coverage_ratio - PlannerOptions{}.route.coverage_tolerance);
    EXPECT_LT(tour.plan_length * 5, paper.plan_length);
    EXPECT_GT(tour.lawnmower_ratio, 1.0);  // no plan beats a lawnmower over its own CCR
    EXPECT_NEAR(tour.lawnmower_ratio, tour.plan_length / (tour.ccr_area / (2 * 0.3)), 1e-9 * tour.lawnmower_ratio);
    EXPECT_LE(tour.length_to_90, tour.length_to_99);
    EXPECT_LE(tour.length_to_99, tour.plan_length + 1e-9);
    ASSERT_FALSE(tour.coverage_curve.empty());
    EXPECT_EQ(tour.coverage_curve.back().step, tour.steps.size());
    EXPECT_NEAR(tour.coverage_curve.back().length, tour.plan_length, 1e-9 * tour.plan_length);
  }
}

TEST(TourRouter, OnAnOpenFloorTheSliversBetweenNearlyEqualHeadingsAreKept) {
  // Rays up to 17 m long: edges 0.125 theta_max apart in heading land up to 4 cm apart,
  // and with one standing for all the tour lost 0.0027 of W here against Algorithm 1.
  const Environment env = load("maps/small/hall.yaml");
  const PlanResult paper = plan_coverage(env, options_at(2.0, RouterKind::kPaper));
  const PlanResult tour = plan_coverage(env, options_at(2.0, RouterKind::kTour));
  EXPECT_EQ(paper.nodes, tour.nodes);
  EXPECT_GE(tour.coverage_ratio, paper.coverage_ratio - PlannerOptions{}.route.coverage_tolerance);
  EXPECT_LT(tour.plan_length * 5, paper.plan_length);
  EXPECT_EQ(simulator_violations(env, options_at(2.0, RouterKind::kTour), tour), 0);
}

TEST(TourRouter, ALargerToleranceGivesUpAtMostThatMuchCoverage) {
  const Environment env = load("maps/small/l_shape.yaml");
  PlannerOptions o = options_at(1.5, RouterKind::kTour);
  o.route.coverage_tolerance = 0.0;
  const PlanResult exact = plan_coverage(env, o);
  for (const double tolerance : {0.001, 0.01, 0.05}) {
    o.route.coverage_tolerance = tolerance;
    const PlanResult loose = plan_coverage(env, o);
    EXPECT_GE(loose.coverage_ratio, exact.coverage_ratio - tolerance) << tolerance;
    EXPECT_LE(loose.plan_length, exact.plan_length * 1.05) << tolerance;  // dropping edges shortens
  }
}

TEST(TourRouter, BudgetsAreKept) {
  const Environment env = load("maps/small/room_with_hole.yaml");
  // The budgets act on the route: a graph of a quarter of the default edges (1,643 nodes,
  // 266 thousand edges, 1,913 steps unbudgeted) plans five times as fast.
  const auto options = [] {
    PlannerOptions o = options_at(1.5, RouterKind::kTour);
    o.graph.adaptive.max_edges = 150000;
    return o;
  };
  const PlanResult full = plan_coverage(env, options());
  double previous = 0.0;
  for (const double fraction : {0.1, 0.3, 0.6}) {
    PlannerOptions o = options();
    o.route.max_length = fraction * full.plan_length;
    const PlanResult r = plan_coverage(env, o);
    EXPECT_LE(r.plan_length, *o.route.max_length) << fraction;  // exactly: never over
    EXPECT_LE(r.coverage_ratio, full.coverage_ratio + 1e-9) << fraction;
    EXPECT_GE(r.coverage_ratio, previous - 0.01) << fraction;  // more metres, about as much or more coverage
    previous = r.coverage_ratio;
  }
  PlannerOptions o = options();
  o.route.coverage_target = 0.5 * full.coverage_ratio;
  const PlanResult target = plan_coverage(env, o);
  // The target is met on the coverage grid's estimate, within a grid's rounding of the exact ratio.
  EXPECT_GE(target.coverage_ratio, *o.route.coverage_target - 0.01);
  EXPECT_LT(target.plan_length, full.plan_length);
}

TEST(TourRouter, TheSamePlanOnOneTwoAndFourThreads) {
  const Environment env = load("maps/small/two_rooms_door.yaml");
  PlannerOptions o = options_at(1.0, RouterKind::kTour);
  o.threads = 1;
  const PlanResult one = plan_coverage(env, o);
  for (const int threads : {2, 4}) {
    o.threads = threads;
    const PlanResult other = plan_coverage(env, o);
    ASSERT_EQ(one.steps.size(), other.steps.size()) << threads;
    for (std::size_t i = 0; i < one.steps.size(); ++i) {
      ASSERT_EQ(one.steps[i].u, other.steps[i].u) << threads << " step " << i;
      ASSERT_EQ(one.steps[i].to_p, other.steps[i].to_p) << threads << " step " << i;
    }
    EXPECT_EQ(one.ccr_area, other.ccr_area) << threads;
    EXPECT_EQ(one.plan_length, other.plan_length) << threads;
  }
}

// Whether x lies in the multipolygon (Boost.Geometry's covered_by).
bool inside(const MultiPolygon& m, const Vec2& x) {
  return boost::geometry::covered_by(bgx::to_point(x), bgx::to_boost(m));
}

// Two 3 x 3 m rooms joined by a door 1.2 m wide (0.6 m of C across): the plan certainly
// covers most of both, and the simulator finds no violation.
TEST(TourRouter, ADoorBetweenTwoRoomsIsPassed) {
  const io::MapFile map = io::read_map(testing::repo_path("maps/small/two_rooms_door.yaml"));
  const PlannerOptions options = options_at(1.0, RouterKind::kTour);
  const PlanResult r = plan_coverage(map.environment, options);
  int left = 0, right = 0, samples = 0;  // sample points of each room's inner 2.6 x 2.6 m in the CCR
  for (double x = 0.2; x < 2.8; x += 0.1)
    for (double y = 0.2; y < 2.8; y += 0.1, ++samples) {
      left += inside(r.ccr, Vec2(x, y));
      right += inside(r.ccr, Vec2(x + 3.2, y));
    }
  EXPECT_GT(left, samples / 2);
  EXPECT_GT(right, samples / 2) << "the door is not passed: " << right << " of " << samples << " points";
  EXPECT_EQ(simulator_violations(map.environment, options, r), 0);
}

// A door 0.65 m wide beside the rooms' common side wall (0.05 m of C across, 0.65 m long:
// room-32-32-4's side doors): at 1 degree the robot slides along the side wall into it
// from within 0.78 m (2 (d + 0.65) tan 1 deg <= 0.05). The plan must cover most of the
// upper room, starting in the lower one, with no violation in the simulator.
TEST(TourRouter, ATightDoorBesideASideWallIsPassed) {
  const io::MapFile map = io::read_map(testing::repo_path("maps/small/tight_side_door.yaml"));
  PlannerOptions options = options_at(1.0, RouterKind::kTour);
  options.start = map.start;
  const PlanResult r = plan_coverage(map.environment, options);
  int lower = 0, upper = 0, samples = 0;  // sample points of each room's inner 1.55 x 1.55 m in the CCR
  for (double x = 0.2; x < 1.75; x += 0.1)
    for (double y = 0.2; y < 1.75; y += 0.1, ++samples) {
      lower += inside(r.ccr, Vec2(x, y));
      upper += inside(r.ccr, Vec2(x, y + 2.6));
    }
  EXPECT_GT(lower, samples * 3 / 4);
  EXPECT_GT(upper, samples * 3 / 4) << "the door is not passed: " << upper << " of " << samples << " points";
  EXPECT_EQ(simulator_violations(map.environment, options, r), 0);
}

TEST(TourRouter, DoorsInLineArePassedByWayOfTheJambsCorner) {
  // Three rooms in a column, doors in line (maps/small/doors_in_line.yaml), start in the top
  // room. At 1 degree the rays through the first door split between the second door's
  // jamb and the room beyond: only a node on the arc of C about the jamb (the robot touching
  // its corner) holds them, or a gap segment (a stretch from which a whole cone passes both
  // doors) is the source. Without either (and without the focus on the start's reach,
  // whose extra landing rounds alone pass the first door: 0.63) the plan stays in the top
  // room.
  const io::MapFile map = io::read_map(testing::repo_path("maps/small/doors_in_line.yaml"));
  PlannerOptions options = options_at(1.0, RouterKind::kTour);
  options.start = map.start;
  const PlanResult r = plan_coverage(map.environment, options);
  EXPECT_GT(r.coverage_ratio, 0.9);
  EXPECT_TRUE(std::any_of(r.steps.begin(), r.steps.end(), [](const PlanStep& s) { return s.to_arc_centre.has_value(); }));
  EXPECT_EQ(simulator_violations(map.environment, options, r), 0);
  options.graph.adaptive.arc_segments = false;
  options.graph.adaptive.focus_below = 0.0;
  const PlanResult gaps_only = plan_coverage(map.environment, options);
  EXPECT_GT(gaps_only.coverage_ratio, 0.9);
  EXPECT_EQ(simulator_violations(map.environment, options, gaps_only), 0);
  options.graph.adaptive.gap_segments = false;
  const PlanResult faces_only = plan_coverage(map.environment, options);
  EXPECT_LT(faces_only.coverage_ratio, 0.5);
}

// The tour's candidates (plan/coverage_candidates.h) against their definition, pair by
// pair: of each source's edges to one face, clustered by heading, the one landing in the
// shortest node; then dropped when a kept edge of the same faces, a heading step at most
// one away and a heading within the sweep width comes from a strictly shorter source
// inside its source, in the same component. On Table I graphs, whose layers nest, and a
// small adaptive one, whose landing nodes do.
TEST(CoverageCandidates, MatchTheirDefinitionByBruteForce) {
  std::size_t dominated_seen = 0;
  for (const char* name : {"doors_in_line", "tight_side_door"}) {
    const io::MapFile file = io::read_map(testing::repo_path(std::string("maps/small/") + name + ".yaml"));
    const ConditionedMap map(file.environment, 0.3);
    for (const auto& [theta_deg, adaptive] : {std::pair{1.0, false}, std::pair{2.5, false}, std::pair{2.5, true}}) {
      if (adaptive && std::string(name) != "doors_in_line") continue;  // one is enough, and slow to ask
      const double theta = theta_deg * kDeg;
      GraphSettings settings;
      settings.kind = adaptive ? GraphKind::kAdaptive : GraphKind::kPaper;
      settings.adaptive.max_edges = 30000;  // fewer landing nodes: every pair of a bucket asked in 2-3 s
      const SegmentGraph g = build_graph(map.rays(), settings, theta, 2);
      const EdgeMeasures measures = measure_edges(g);
      const RouteGraph route(g, map.cspace().tolerance());
      std::vector<char> allowed(g.edges().size(), 1);
      for (std::size_t e = 0; e < allowed.size(); e += 7) allowed[e] = 0;  // some edges not allowed
      const double width = 0.125 * theta, sliver = 0.01;
      const std::vector<char> keep = coverage_candidates(g, measures, width, sliver, allowed, route.component);

      // First: per source and target face, the heading clusters of the sorted out-edges.
      std::vector<char> first(g.edges().size(), 0);
      for (std::size_t v = 0; v < g.nodes().size(); ++v) {
        std::vector<std::tuple<int, double, std::size_t>> out;  // (face, heading, edge)
        for (std::size_t k = 0; k < g.out_edges(static_cast<int>(v)).size(); ++k) {
          const std::size_t e = g.first_out_edge(static_cast<int>(v)) + k;
          out.emplace_back(g.nodes()[static_cast<std::size_t>(g.edges()[e].target)].face, g.edges()[e].u, e);
        }
        std::sort(out.begin(), out.end());
        for (std::size_t i = 0; i < out.size();) {
          const auto [face, u, e] = out[i];
          const double w = sweep_width(width, sliver, measures.length[e]);
          std::size_t best = i, j = i + 1;
          for (; j < out.size() && std::get<0>(out[j]) == face && std::get<1>(out[j]) - u <= w; ++j)
            if (g.nodes()[static_cast<std::size_t>(g.edges()[std::get<2>(out[j])].target)].length <
                g.nodes()[static_cast<std::size_t>(g.edges()[std::get<2>(out[best])].target)].length)
              best = j;
          first[std::get<2>(out[best])] = allowed[std::get<2>(out[best])];
          i = j;
        }
      }
      // Then: dominance, every kept pair asked.
      std::vector<std::size_t> kept;
      for (std::size_t e = 0; e < first.size(); ++e)
        if (first[e]) kept.push_back(e);
      const auto source = [&](std::size_t e) -> const Node& {
        return g.nodes()[static_cast<std::size_t>(g.edges()[e].source)];
      };
      const auto target_face = [&](std::size_t e) { return g.nodes()[static_cast<std::size_t>(g.edges()[e].target)].face; };
      const auto step = [&](std::size_t e) { return static_cast<long>(std::floor(g.edges()[e].u / width)); };
      std::map<std::pair<int, int>, std::vector<std::size_t>> by_faces;  // every pair asked is in one
      for (const std::size_t e : kept) by_faces[{source(e).face, target_face(e)}].push_back(e);
      std::size_t dominated = 0;
      for (const std::size_t a : kept) {
        const Node& sa = source(a);
        bool found = false;
        for (const std::size_t b : by_faces[{sa.face, target_face(a)}]) {
          const Node& sb = source(b);
          if (std::abs(step(b) - step(a)) > 1) continue;  // same faces: by_faces
          if (route.component[static_cast<std::size_t>(g.edges()[b].source)] !=
              route.component[static_cast<std::size_t>(g.edges()[a].source)])
            continue;
          const bool inside = sb.start >= sa.start - 1e-9 && sb.start + sb.length <= sa.start + sa.length + 1e-9 &&
                              sb.length < sa.length - 1e-9;
          if (inside && std::abs(wrap_angle(g.edges()[b].u - g.edges()[a].u)) <= sweep_width(width, sliver, measures.length[a]))
            found = true;
        }
        const std::string what = std::string(name) + " at " + std::to_string(theta_deg) + " degrees, edge " + std::to_string(a);
        EXPECT_EQ(static_cast<bool>(keep[a]), !found) << what;
        dominated += found;
      }
      for (std::size_t e = 0; e < keep.size(); ++e)
        if (!first[e]) {
          EXPECT_FALSE(keep[e]) << name << " edge " << e;
        }
      dominated_seen += dominated;
    }
  }
  EXPECT_GT(dominated_seen, 0u) << "no edge was dominated: the second rule went untested";
}

// A known start: the graph builds out-edges only where a robot starting there can come to
// be (GraphOptions::reach_from). Both routers then route the same steps, node to node and
// heading for heading, as over the whole graph; the edges' indices differ, as the left-out
// nodes' edges are gone. On the Table I graph (quick to build) from the maps' own starts.
TEST(Routers, AStartsReachAloneGivesTheSamePlanAsTheWholeGraph) {
  std::size_t left_out = 0;
  for (const char* name : {"doors_in_line", "tight_side_door"}) {
    const io::MapFile file = io::read_map(testing::repo_path(std::string("maps/small/") + name + ".yaml"));
    const ConditionedMap map(file.environment, 0.3);
    const BoundaryPoint at = locate_on_boundary(map.cspace(), *file.start);
    for (const double theta_deg : {1.0, 3.0}) {
      const double theta = theta_deg * kDeg;
      GraphSettings settings;
      settings.kind = GraphKind::kPaper;
      const SegmentGraph whole = build_graph(map.rays(), settings, theta, 2);
      const SegmentGraph part = build_graph(map.rays(), settings, theta, 2, nullptr, at.state);
      ASSERT_EQ(part.nodes().size(), whole.nodes().size());
      left_out += whole.edges().size() - part.edges().size();
      const auto route = [&](const SegmentGraph& g, RouterKind router) {
        const GraphComponents components(g);
        const EdgeRegions regions(g, 0.3);
        const StartChoice start = choose_start(map, g, components, file.start, theta, 4);
        const RouteInputs in{map, g, components, regions, start,
                             [&] { return make_coverage_tracker(file.environment, 1e-4, 0.01); }, theta, 0.01, 2};
        const Route r = router == RouterKind::kTour ? route_tour(in, RouteSettings{}) : route_paper(in, false);
        std::vector<std::tuple<int, int, double>> steps;
        for (const std::size_t e : r.steps) steps.emplace_back(g.edges()[e].source, g.edges()[e].target, g.edges()[e].u);
        return std::pair{r.start_node, steps};
      };
      for (const RouterKind router : {RouterKind::kTour, RouterKind::kPaper}) {
        const auto [whole_start, whole_steps] = route(whole, router);
        const auto [part_start, part_steps] = route(part, router);
        const std::string what = std::string(name) + " at " + std::to_string(theta_deg) + " degrees, " +
                                 (router == RouterKind::kTour ? "tour" : "Algorithm 1");
        EXPECT_EQ(part_start, whole_start) << what;
        EXPECT_EQ(part_steps, whole_steps) << what;
        if (router == RouterKind::kTour) {
          EXPECT_FALSE(whole_steps.empty()) << what;
        }
      }
    }
  }
  EXPECT_GT(left_out, 0u) << "every node was within the starts' reach: the restriction went untested";
}

TEST(TourRouter, AFocusedGraphCoversAtLeastAsMuchAndHoldsItsClaims) {
  // Two rooms no robot passes between (maps/small/narrow_passage.yaml), the start in the
  // left one, focused (AdaptiveGraphSettings::focus_below 1: the start reaches about half
  // of the initial nodes): the nodes out of reach are left out and more landing rounds from
  // the reached ones spend their budget. The plan covers at least what the graph with the
  // rounds spread over both rooms gives, and the simulator finds no violation.
  const Environment env = load("maps/small/narrow_passage.yaml");
  PlannerOptions focused = options_at(1.0, RouterKind::kTour);
  focused.start = Vec2(0.3, 1.0);
  focused.graph.adaptive.focus_below = 1.0;
  PlannerOptions spread = focused;
  spread.graph.adaptive.focus_below = 0.0;
  const PlanResult f = plan_coverage(env, focused);
  const PlanResult s = plan_coverage(env, spread);
  EXPECT_TRUE(f.graph_report.focused);
  EXPECT_FALSE(s.graph_report.focused);
  EXPECT_GE(f.coverage_ratio, s.coverage_ratio - 1e-9);
  EXPECT_GT(f.coverage_ratio, 0.45) << "the left room, about half of W";
  EXPECT_EQ(simulator_violations(env, focused, f), 0);
}

TEST(TourRouter, AStartWhoseComponentsAreSingleNodesStillMoves) {
  // The depot at 3 degrees from configs/real-maps.yaml's start: every node holding the
  // start is a strongly connected component of one node, and no component the start
  // reaches has an edge inside it. Before the chain fell back on its one-way edges' own
  // regions, the plan had no step at all.
  const io::MapFile map = io::read_map(testing::repo_path("maps/real/ros/nav2_depot/depot.yaml"));
  PlannerOptions options = options_at(3.0, RouterKind::kTour);
  options.start = Vec2(7.56459002270974, 7.0200000000000005);
  const PlanResult r = plan_coverage(map.environment, options);
  EXPECT_EQ(r.start_component_nodes, 1u);
  ASSERT_FALSE(r.steps.empty());
  EXPECT_GT(r.coverage_ratio, 0.0);
  EXPECT_EQ(simulator_violations(map.environment, options, r), 0);
}

TEST(TourRouter, WithoutAStartOneWayBouncesCoverOnTheWayIntoTheLargestComponent) {
  // The maze at 3 degrees without a start: the central corridor is covered only by edges
  // from nodes the largest component cannot reach. The chain counts what one-way edges
  // cover beyond every component's area, so it begins upstream and bounces in through
  // several single-node components (0.9082 of W when one-way edges were worth nothing).
  const Environment env = load("maps/maze.yaml");
  const PlannerOptions options = options_at(3.0, RouterKind::kTour);
  const PlanResult r = plan_coverage(env, options);
  EXPECT_GE(r.components_visited, 5u);
  EXPECT_GT(r.coverage_ratio, 0.912);
  EXPECT_EQ(simulator_violations(env, options, r), 0);
}

TEST(TourRouter, BadSettingsAreRefused) {
  RouteSettings s;
  s.coverage_tolerance = 1.0;
  EXPECT_THROW(validate_route_settings(s), std::invalid_argument);
  s = RouteSettings{};
  s.max_length = 0.0;
  EXPECT_THROW(validate_route_settings(s), std::invalid_argument);
  s = RouteSettings{};
  s.coverage_target = 1.5;
  EXPECT_THROW(validate_route_settings(s), std::invalid_argument);
  EXPECT_EQ(parse_router("tour"), RouterKind::kTour);
  EXPECT_EQ(parse_router("paper"), RouterKind::kPaper);
  EXPECT_THROW(parse_router("tsp"), std::invalid_argument);
}

}  // namespace
}  // namespace surecover
