// Purpose: plan_coverage: the pipeline of stages (conditioned map, graph, edge regions,
// route), then the certainly covered region, the steps, their lengths and the envelope.
#include "planner/plan/planner.h"

#include "planner/coverage/envelope.h"
#include "planner/plan/conditioned_map.h"
#include "planner/plan/coverage_curve.h"
#include "planner/plan/resource_usage.h"
#include "planner/plan/route_paper.h"
#include "planner/plan/route_tour.h"
#include "planner/plan/start_choice.h"

#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace surecover {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

void validate_options(const PlannerOptions& o) {
  if (!(o.robot_radius > 0.0) || !std::isfinite(o.robot_radius))
    throw std::invalid_argument("robot radius must be a positive number of metres");
  if (!(o.theta_max > 0.0) || !(o.theta_max < std::numbers::pi / 2))
    throw std::invalid_argument("theta_max must be in (0, 90) degrees");
  validate_graph_settings(o.graph);
  validate_route_settings(o.route);
  if (!(o.min_gain >= 0.0) || !std::isfinite(o.min_gain))
    throw std::invalid_argument("min_gain must be >= 0");
  if (!(o.coverage_grid > 0.0) || !std::isfinite(o.coverage_grid))
    throw std::invalid_argument("coverage_grid must be a positive number of metres");
  if (o.points_per_circle < 8 || o.envelope_points_per_circle < 8)
    throw std::invalid_argument("points per circle must be >= 8");
  if (o.start && (!std::isfinite(o.start->x()) || !std::isfinite(o.start->y())))
    throw std::invalid_argument("start must be finite");
}

GraphKind effective_graph(const PlannerOptions& o) { return o.reference ? GraphKind::kPaper : o.graph.kind; }

RouterKind effective_router(const PlannerOptions& o) { return o.reference ? RouterKind::kPaper : o.route.router; }

PlanResult plan_coverage(const Environment& environment, const PlannerOptions& options) {
  validate_options(options);
  const auto t_total = Clock::now();
  PlanResult result;
  result.free_area = environment.area();
  const double rho = options.robot_radius;
  const double theta = options.theta_max;
  const auto phase_done = [&](const char* phase, Clock::time_point t0) {
    result.timings_s[phase] = seconds_since(t0);
    result.peak_rss_mib[phase] = peak_rss_mib();
  };

  // Stage 1: C and its ray shooter.
  auto t0 = Clock::now();
  const ConditionedMap map(environment, rho);
  const ConfigurationSpace& cs = map.cspace();
  result.cspace_area = cs.area();
  result.cspace_faces = cs.faces().size();
  result.cspace_arcs = cs.arcs().size();
  result.cspace_components = cs.component_count();
  phase_done("cspace", t0);

  // Stage 2: the segment graph; with a given start, out-edges only where it can lead.
  t0 = Clock::now();
  GraphSettings graph_settings = options.graph;
  graph_settings.kind = result.graph = effective_graph(options);
  std::optional<StateSegment> reach_from;
  if (options.start) {
    const BoundaryPoint at = locate_on_boundary(cs, *options.start);
    if (at.distance <= kStartOffBoundary) reach_from = at.state;  // else choose_start refuses it
  }
  const SegmentGraph graph =
      build_graph(map.rays(), graph_settings, theta, options.threads, &result.graph_report, reach_from);
  result.nodes = graph.nodes().size();
  result.edges = graph.edges().size();
  phase_done("graph", t0);

  // Stage 3: edge regions, components and the start.
  t0 = Clock::now();
  const EdgeRegions regions(graph, rho);
  const GraphComponents components(graph);
  const StartChoice start = choose_start(map, graph, components, options.start, theta, options.start_candidates);
  result.start_rule = start.rule;
  phase_done("start", t0);

  // Stage 4: the route.
  t0 = Clock::now();
  const RouteInputs inputs{map,
                           graph,
                           components,
                           regions,
                           start,
                           [&] { return make_coverage_tracker(environment, options.min_gain, options.coverage_grid); },
                           theta,
                           options.coverage_grid,
                           options.threads};
  result.router = effective_router(options);
  const Route route = result.router == RouterKind::kPaper ? route_paper(inputs, options.reference)
                                                          : route_tour(inputs, options.route);
  result.start_node = route.start_node;
  if (!route.start_rule.empty()) result.start_rule = route.start_rule;
  result.forays = result.router == RouterKind::kPaper ? route.forays : 0;
  result.chosen_edges = result.router == RouterKind::kTour ? static_cast<std::size_t>(route.forays) : 0;
  result.components_visited = route.components.size();
  if (result.router == RouterKind::kPaper) {
    result.timings_s["all_pairs"] = route.all_pairs_s;
    result.peak_rss_mib["all_pairs"] = peak_rss_mib();
  }
  phase_done(result.router == RouterKind::kPaper ? "forays" : "route", t0);

  // The CCR: exact union of the inscribed Theorem-1 polygons of every crossed step, built
  // with radius rho - margin: the union (Boost.Geometry 1.74 decides its turns on
  // coordinates rescaled to integers) and the convex clip (one rounding per new vertex) may
  // each move a boundary outward by about 1e-7 x the map's size; a margin ten times that
  // keeps the CCR inside the true union whatever they do.
  t0 = Clock::now();
  std::vector<StepRegion> crossed;
  if (start.first_step) {
    const bool to_arc = graph.on_arc(start.first_step->target);
    const double r = arc_step_radius(rho, 0.0, false, (start.first_step->q - start.first_step->p).norm(), to_arc);
    crossed.push_back({start.state->p, start.state->q, start.first_step->p, start.first_step->q, r});
  }
  for (const std::size_t e : route.crossed) crossed.push_back(regions(e));
  const double margin = kRegionMarginPerSize * environment.scale();
  result.regions_built = crossed.size();
  result.ccr = certainly_covered_union(crossed, margin, options.points_per_circle, options.reference, options.threads);
  result.ccr_area = area(result.ccr);
  phase_done("union", t0);

  // Steps, the start state and the nominal path length.
  if (result.start_node >= 0) {
    result.start_component_nodes = components.size_of_node(result.start_node);
    if (!options.start) result.start = middle_state(graph.nodes()[static_cast<std::size_t>(result.start_node)], cs);
  }
  if (start.state) {
    result.start = start.state->p;
  } else if (result.start_node < 0) {
    if (!graph.nodes().empty()) result.start = 0.5 * (graph.nodes()[0].p + graph.nodes()[0].q);
    else if (!cs.faces().empty()) result.start = 0.5 * (cs.faces()[0].a + cs.faces()[0].b);
    else result.start = cs.arcs()[0].first();
  }
  std::vector<StepRegion> step_regions;
  std::vector<bool> first_time;
  std::vector<double> headings;
  if (start.first_step) {
    result.steps.push_back(
        {start.first_step->u, start.state->p, start.state->q, start.first_step->p, start.first_step->q, {}, {}});
    if (graph.on_arc(start.first_step->target))
      result.steps.back().to_arc_centre = cs.arc_of(graph.nodes()[static_cast<std::size_t>(start.first_step->target)].face).centre;
    step_regions.push_back(crossed.front());
    first_time.push_back(true);
  }
  std::vector<bool> seen(graph.edges().size(), false);
  for (const std::size_t e : route.steps) {
    const Edge& edge = graph.edges()[e];
    const Node& from = graph.nodes()[static_cast<std::size_t>(edge.source)];
    result.steps.push_back({edge.u, from.p, from.q, edge.p, edge.q, {}, {}});
    if (graph.on_arc(edge.source)) result.steps.back().from_arc_centre = cs.arc_of(from.face).centre;
    if (graph.on_arc(edge.target))
      result.steps.back().to_arc_centre = cs.arc_of(graph.nodes()[static_cast<std::size_t>(edge.target)].face).centre;
    step_regions.push_back(regions(e));
    first_time.push_back(!seen[e]);
    seen[e] = true;
  }
  for (const PlanStep& s : result.steps) headings.push_back(s.u);
  const std::vector<double> lengths = nominal_step_lengths(map.rays(), result.start, headings);
  for (const double l : lengths) result.plan_length += l;
  // Coverage after each step, an estimate for the curve and length_to_90/99: the route's own
  // tracker counts when it kept them, else the steps marked anew on samples twice as far apart.
  std::vector<double> covered_after;
  if (!route.covered.empty() && !start.first_step) {
    const double sample = options.coverage_grid * options.coverage_grid;
    std::size_t k = 0;  // crossed edges so far
    for (std::size_t i = 0; i < result.steps.size(); ++i) {
      if (first_time[i]) ++k;
      covered_after.push_back(k == 0 ? 0.0 : static_cast<double>(route.covered[k - 1]) * sample);
    }
  } else {
    const double curve_grid = 2.0 * options.coverage_grid;
    covered_after = covered_after_steps(make_coverage_tracker(environment, options.min_gain, curve_grid), step_regions,
                                        first_time, curve_grid * curve_grid);
  }
  const CoverageProgress progress = coverage_progress(lengths, covered_after);
  result.coverage_curve = progress.curve;
  result.length_to_90 = progress.length_to_90;
  result.length_to_99 = progress.length_to_99;
  if (result.ccr_area > 0) result.lawnmower_ratio = result.plan_length / (result.ccr_area / (2.0 * rho));

  t0 = Clock::now();
  result.envelope = coverage_envelope(environment, rho, theta, options.envelope_points_per_circle);
  result.envelope_area = area(result.envelope);
  phase_done("envelope", t0);
  result.coverage_ratio = result.ccr_area / result.free_area;
  result.timings_s["total"] = seconds_since(t_total);
  return result;
}

}  // namespace surecover
