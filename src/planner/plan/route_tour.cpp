// Purpose: the tour router: the choice of edges and the budgets, over the route graph
// (route_graph.h), its chain of components (component_chain.h) and their walks
// (component_walker.h); route_tour.h explains the method.
#include "planner/plan/route_tour.h"

#include "planner/coverage/coverage_counts.h"
#include "planner/plan/component_chain.h"
#include "planner/plan/component_walker.h"
#include "planner/plan/coverage_candidates.h"
#include "planner/plan/coverage_curve.h"
#include "planner/plan/prefix_search.h"
#include "planner/plan/reverse_delete.h"
#include "planner/plan/route_graph.h"
#include "planner/plan/scan_ahead.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>
#include <numeric>
#include <optional>
#include <queue>
#include <stdexcept>

namespace surecover {
namespace {

// Metres added to an edge's own length when ranking edges by new area per metre: about the
// deadheading that reaching a chosen edge costs (maze at 1 degree: 6 m gave 13.7 km, 3 m 16.5 km).
constexpr double kSetupMetres = 6.0;
// Edges from one source to one face whose headings differ by at most this share of
// theta_max sweep the same band but for slivers: one stands for all when choosing.
constexpr double kSameSweep = 0.125;
// ... of at most this theta_max (radians): at larger errors the slivers grow (10 m from the
// source, 0.125 x 3.5 degrees apart is 7.6 cm), and simple at 3.5 degrees covered 0.0028
// of W less than Algorithm 1 (0.0007 with this cap).
constexpr double kSameSweepCap = std::numbers::pi / 180.0;
// Share of the coverage tolerance the reverse delete may spend: the rest absorbs the
// difference between the grid's estimate and the exact union.
constexpr double kToleranceSpent = 0.5;
// Samples a drop is charged on top of those only it covers: the grid misses the slivers
// narrower than its spacing that only the dropped edge covered. Without it, the many drops
// of edges with no sample of their own lost simple at 1 degree and open at 1.5 degrees
// 0.0010 and 0.0012 of W against Algorithm 1 over the same graph.
constexpr double kSliverSamplesPerDrop = 1.0;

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
          (entry < 0 || g.nodes()[static_cast<std::size_t>(v)].length < g.nodes()[static_cast<std::size_t>(entry)].length))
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
  // Longest first, ties by edge index: one sort of (-length, index) pairs, a total order.
  {
    std::vector<std::pair<double, std::size_t>> by_length(candidates.size());
    for (std::size_t i = 0; i < candidates.size(); ++i) by_length[i] = {-measures.length[candidates[i]], candidates[i]};
    std::sort(by_length.begin(), by_length.end());
    for (std::size_t i = 0; i < candidates.size(); ++i) candidates[i] = by_length[i].second;
  }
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
    drops.unique = [&](std::size_t i, std::size_t limit) { return counts.unique(rows_of_chosen(tasks[i]), limit); };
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
  // most useful first) whose walk fits (plan/prefix_search.h: each trial is a walk), then
  // the walk cut where the nominal length reaches the budget.
  const auto nominal_lengths = [&](const Route& r) {
    std::vector<double> headings;
    if (start.first_step) headings.push_back(start.first_step->u);
    for (const std::size_t e : r.steps) headings.push_back(g.edges()[e].u);
    const Node& s = g.nodes()[static_cast<std::size_t>(std::max(r.start_node, 0))];
    // From where the plan says the robot starts (plan_coverage: the given start, or the
    // start node's middle state, on its arc for a node on an arc).
    return nominal_step_lengths(in.map.rays(), start.state ? start.state->p : middle_state(s, in.map.cspace()), headings);
  };
  const auto total = [](const std::vector<double>& l) { return std::accumulate(l.begin(), l.end(), 0.0); };
  if (const double full = settings.max_length ? total(nominal_lengths(walked)) : 0.0;
      settings.max_length && full > *settings.max_length) {
    const double metres = *settings.max_length;
    std::optional<Route> fit_walk;  // the last walk that fits: the answer's
    const std::size_t fit = longest_fitting_prefix(chosen.size(), full, metres, [&](std::size_t k) {
      Route trial = walk_chain({chosen.begin(), chosen.begin() + static_cast<std::ptrdiff_t>(k)});
      const double length = total(nominal_lengths(trial));
      if (length <= metres) fit_walk = std::move(trial);
      return length;
    });
    chosen.resize(fit);
    walked = fit > 0 ? std::move(*fit_walk) : walk_chain(chosen);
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
