// Purpose: plan_coverage: C-space, graph, start choice, forays, union, envelope.
#include "planner/plan/planner.h"

#include "planner/coverage/certainly_covered.h"
#include "planner/coverage/coverage_tracker.h"
#include "planner/coverage/envelope.h"
#include "planner/coverage/region_union.h"
#include "planner/cspace/ray_shooter.h"
#include "planner/graph/segment_graph.h"
#include "planner/plan/forays.h"
#include "planner/plan/reachability.h"
#include "planner/plan/resource_usage.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <thread>

namespace surecover {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Where a point lies on dC: the nearest primitive and the snapped point.
struct BoundaryPoint {
  StateSegment state;  // p == q == the snapped point
  double distance = 0.0;
};

BoundaryPoint locate_on_boundary(const ConfigurationSpace& cs, const Vec2& x) {
  BoundaryPoint best;
  best.distance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < cs.faces().size(); ++i) {
    const Face& f = cs.faces()[i];
    const double t = std::clamp((x - f.a).dot(f.b - f.a) / (f.b - f.a).squaredNorm(), 0.0, 1.0);
    const Vec2 y = f.a + t * (f.b - f.a);
    const double d = (x - y).norm();
    if (d < best.distance) best = {{y, y, f.inward_normal(), static_cast<int>(i)}, d};
  }
  for (const Arc& a : cs.arcs()) {
    const double angle = angle_of(x - a.centre);
    Vec2 y;
    if (a.contains_angle(angle, 0.0)) y = a.point_at(angle);
    else y = (x - a.first()).norm() < (x - a.last()).norm() ? a.first() : a.last();
    const double d = (x - y).norm();
    if (d < best.distance) best = {{y, y, (y - a.centre).normalized(), -1}, d};
  }
  return best;
}

}  // namespace

void validate_options(const PlannerOptions& o) {
  if (!(o.robot_radius > 0.0) || !std::isfinite(o.robot_radius))
    throw std::invalid_argument("robot radius must be a positive number of metres");
  if (!(o.theta_max > 0.0) || !(o.theta_max < std::numbers::pi / 2))
    throw std::invalid_argument("theta_max must be in (0, 90) degrees");
  if (o.layers.empty()) throw std::invalid_argument("layers must not be empty");
  for (const Layer& l : o.layers)
    if (!(l.length > 0.0) || !(l.max_offset > 0.0) || !std::isfinite(l.length) ||
        !std::isfinite(l.max_offset))
      throw std::invalid_argument("layer length and max offset must be positive");
  if (!(o.min_gain >= 0.0) || !std::isfinite(o.min_gain))
    throw std::invalid_argument("min_gain must be >= 0");
  if (!(o.coverage_grid > 0.0) || !std::isfinite(o.coverage_grid))
    throw std::invalid_argument("coverage_grid must be a positive number of metres");
  if (o.points_per_circle < 8 || o.envelope_points_per_circle < 8)
    throw std::invalid_argument("points per circle must be >= 8");
  if (o.start && (!std::isfinite(o.start->x()) || !std::isfinite(o.start->y())))
    throw std::invalid_argument("start must be finite");
}

PlanResult plan_coverage(const Environment& environment, const PlannerOptions& options) {
  validate_options(options);
  const auto t_total = Clock::now();
  PlanResult result;
  result.free_area = environment.area();
  const double rho = options.robot_radius;
  const double theta = options.theta_max;

  auto t0 = Clock::now();
  const ConfigurationSpace cs = ConfigurationSpace::build(environment, rho);
  const RayShooter rays(cs);
  result.cspace_area = cs.area();
  result.cspace_faces = cs.faces().size();
  result.cspace_arcs = cs.arcs().size();
  result.cspace_components = cs.component_count();
  result.timings_s["cspace"] = seconds_since(t0);
  result.peak_rss_mib["cspace"] = peak_rss_mib();

  t0 = Clock::now();
  const SegmentGraph graph =
      SegmentGraph::build(rays, place_layers(cs, options.layers), {theta, options.threads});
  result.nodes = graph.nodes().size();
  result.edges = graph.edges().size();
  result.timings_s["graph"] = seconds_since(t0);
  result.peak_rss_mib["graph"] = peak_rss_mib();

  // Theorem-1 region of an edge, rebuilt on demand from the source node and landing.
  const auto step_of = [&](std::size_t e) {
    const Edge& edge = graph.edges()[e];
    const Node& from = graph.nodes()[static_cast<std::size_t>(edge.source)];
    return StepRegion{from.p, from.q, edge.p, edge.q, rho};
  };
  const auto new_tracker = [&] {
    return CoverageTracker(options.min_gain, CoverageGrid(environment, options.coverage_grid));
  };

  t0 = Clock::now();
  int scc_count = 0;
  const std::vector<int> scc = strongly_connected_components(graph, &scc_count);
  std::vector<std::size_t> scc_size(static_cast<std::size_t>(scc_count), 0);
  std::vector<int> scc_first(static_cast<std::size_t>(scc_count), -1);
  for (std::size_t v = 0; v < scc.size(); ++v) {
    const auto c = static_cast<std::size_t>(scc[v]);
    if (scc_size[c]++ == 0) scc_first[c] = static_cast<int>(v);
  }
  const auto larger_component = [&](int a, int b) {  // by size, then lower first node
    const auto ca = static_cast<std::size_t>(scc[static_cast<std::size_t>(a)]);
    const auto cb = static_cast<std::size_t>(scc[static_cast<std::size_t>(b)]);
    if (scc_size[ca] != scc_size[cb]) return scc_size[ca] > scc_size[cb];
    return a < b;
  };
  std::vector<int> start_nodes;          // candidates for the foray start node
  std::optional<Edge> first_step;        // a step from a known start that lies on no node
  std::optional<StateSegment> start_state;
  if (options.start) {
    const BoundaryPoint at = locate_on_boundary(cs, *options.start);
    if (at.distance > 1e-6) {
      throw GeometryError("start (" + std::to_string(options.start->x()) + ", " +
                          std::to_string(options.start->y()) +
                          ") is not on the boundary of C: it is " + std::to_string(at.distance) +
                          " m from it (the robot centre must touch a wall, rho = " +
                          std::to_string(rho) + " m)");
    }
    start_state = at.state;
    result.start = at.state.p;
    std::vector<int> containing;
    if (at.state.face >= 0) {
      for (std::size_t v = 0; v < graph.nodes().size(); ++v) {
        const Node& n = graph.nodes()[v];
        if (n.face != at.state.face) continue;
        const double s = cs.faces()[static_cast<std::size_t>(n.face)].unit().dot(result.start - cs.faces()[static_cast<std::size_t>(n.face)].a);
        if (s >= n.start - cs.tolerance() && s <= n.start + (n.q - n.p).norm() + cs.tolerance())
          containing.push_back(static_cast<int>(v));
      }
    }
    if (!containing.empty()) {
      std::sort(containing.begin(), containing.end(), larger_component);
      start_nodes = {containing.front()};
      result.start_rule = "given start; node containing it in the largest strongly connected component";
    } else {
      std::vector<Edge> out = graph.edges_from(rays, *start_state, -1, theta);
      if (!out.empty()) {
        const auto best = std::min_element(out.begin(), out.end(), [&](const Edge& a, const Edge& b) {
          return larger_component(a.target, b.target);
        });
        first_step = *best;
        start_nodes = {best->target};
        result.start_rule = "given start on no node; first step into the largest reachable strongly connected component";
      } else {
        result.start_rule = "given start on no node and no safe action leaves it: stuck";
      }
    }
  } else {
    std::vector<int> order;
    for (int c = 0; c < scc_count; ++c)
      if (scc_size[static_cast<std::size_t>(c)] >= 2) order.push_back(scc_first[static_cast<std::size_t>(c)]);
    std::sort(order.begin(), order.end(), larger_component);
    for (const int v : order) {
      if (static_cast<int>(start_nodes.size()) >= std::max(1, options.start_candidates)) break;
      const std::size_t size = scc_size[static_cast<std::size_t>(scc[static_cast<std::size_t>(v)])];
      const std::size_t largest = scc_size[static_cast<std::size_t>(scc[static_cast<std::size_t>(order.front())])];
      if (4 * size < largest) break;
      start_nodes.push_back(v);
    }
    result.start_rule = start_nodes.empty()
        ? "no cycle in the graph: empty plan"
        : "node of the strongly connected component with the largest certainly covered region, among the " +
          std::to_string(start_nodes.size()) + " largest";
  }
  result.timings_s["start"] = seconds_since(t0);
  result.peak_rss_mib["start"] = peak_rss_mib();

  // Forays from each candidate start node; keep the one covering the most.
  t0 = Clock::now();
  std::vector<int> hops;
  if (options.reference && !start_nodes.empty()) hops = floyd_warshall(graph);
  result.timings_s["all_pairs"] = seconds_since(t0);
  result.peak_rss_mib["all_pairs"] = peak_rss_mib();
  // Forays from each candidate start node; keep the one covering the most sample points.
  t0 = Clock::now();
  std::optional<ForayPlan> best_plan;
  std::size_t best_samples = 0;
  for (const int s : start_nodes) {
    const Reachability reach = options.reference ? Reachability::from_matrix(graph, hops, s)
                                                 : Reachability::by_search(graph, s);
    CoverageTracker tracker = new_tracker();
    if (first_step) tracker.add({start_state->p, start_state->q, first_step->p, first_step->q, rho});
    ForayPlan plan = plan_forays(graph, reach, step_of, tracker, options.threads);
    if (!best_plan || tracker.covered_samples() > best_samples) {
      best_samples = tracker.covered_samples();
      best_plan = std::move(plan);
      result.start_node = s;
    }
  }
  result.timings_s["forays"] = seconds_since(t0);
  result.peak_rss_mib["forays"] = peak_rss_mib();

  // The CCR: exact union of the inscribed Theorem-1 polygons of every crossed step, built
  // in parallel (each in its own slot: the order, and so the union, is deterministic).
  t0 = Clock::now();
  std::vector<std::pair<StepRegion, int>> crossed;  // region, and -1 or the edge index
  if (first_step) crossed.push_back({{start_state->p, start_state->q, first_step->p, first_step->q, rho}, -1});
  if (best_plan)
    for (const std::size_t e : best_plan->crossed) crossed.push_back({step_of(e), static_cast<int>(e)});
  std::vector<MultiPolygon> polygons(crossed.size());
  // The polygons are built with radius rho - margin: the union (Boost.Geometry 1.74 decides
  // its turns on coordinates rescaled to integers) and the convex clip (one rounding per
  // new vertex) may each move a boundary outward by about 1e-7 x the map's size; a margin
  // ten times that keeps the CCR inside the true union whatever they do.
  const double margin = kRegionMarginPerSize * environment.scale();
  const double region_rho = rho - margin;
  {
    std::atomic<std::size_t> next{0};
    const auto work = [&] {
      for (std::size_t i = next++; i < crossed.size(); i = next++) {
        const StepRegion& r = crossed[i].first;
        polygons[i] = certainly_covered(r.p, r.q, r.p2, r.q2, region_rho, options.points_per_circle);
      }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < options.threads; ++t) pool.emplace_back(work);
    work();
    for (auto& t : pool) t.join();
  }
  result.regions_built = polygons.size();
  result.ccr = options.reference ? union_accumulated(polygons) : union_all(polygons, options.threads);
  result.ccr_area = area(result.ccr);
  result.timings_s["union"] = seconds_since(t0);
  result.peak_rss_mib["union"] = peak_rss_mib();

  // Steps, the start state and the nominal path length.
  if (result.start_node >= 0) {
    const std::size_t c = static_cast<std::size_t>(scc[static_cast<std::size_t>(result.start_node)]);
    result.start_component_nodes = scc_size[c];
    const Node& n = graph.nodes()[static_cast<std::size_t>(result.start_node)];
    if (!options.start) result.start = 0.5 * (n.p + n.q);
  } else if (!options.start) {
    if (!graph.nodes().empty()) result.start = 0.5 * (graph.nodes()[0].p + graph.nodes()[0].q);
    else if (!cs.faces().empty()) result.start = 0.5 * (cs.faces()[0].a + cs.faces()[0].b);
    else result.start = cs.arcs()[0].first();
  }
  if (first_step)
    result.steps.push_back({first_step->u, start_state->p, start_state->q, first_step->p, first_step->q});
  if (best_plan) {
    result.forays = best_plan->forays;
    for (const std::size_t e : best_plan->steps) {
      const Edge& edge = graph.edges()[e];
      const Node& from = graph.nodes()[static_cast<std::size_t>(edge.source)];
      result.steps.push_back({edge.u, from.p, from.q, edge.p, edge.q});
    }
  }
  Vec2 x = result.start;
  for (const PlanStep& step : result.steps) {
    const auto hit = rays.shoot(x, step.u);
    if (!hit) break;
    result.plan_length += hit->distance;
    x = hit->point;
  }

  t0 = Clock::now();
  result.envelope = coverage_envelope(environment, rho, theta, options.envelope_points_per_circle);
  result.envelope_area = area(result.envelope);
  result.timings_s["envelope"] = seconds_since(t0);
  result.peak_rss_mib["envelope"] = peak_rss_mib();
  result.coverage_ratio = result.ccr_area / result.free_area;
  result.timings_s["total"] = seconds_since(t_total);
  return result;
}

}  // namespace surecover
