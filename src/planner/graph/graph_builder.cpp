// Purpose: the paper and adaptive graph builders.
#include "planner/graph/graph_builder.h"

#include "planner/graph/adaptive_nodes.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace surecover {

std::string graph_kind_name(GraphKind kind) { return kind == GraphKind::kPaper ? "paper" : "adaptive"; }

GraphKind parse_graph_kind(const std::string& name) {
  if (name == "paper") return GraphKind::kPaper;
  if (name == "adaptive") return GraphKind::kAdaptive;
  throw std::invalid_argument("must be paper or adaptive, got '" + name + "'");
}

void validate_graph_settings(const GraphSettings& s) {
  if (s.layers.empty()) throw std::invalid_argument("layers must not be empty");
  for (const Layer& l : s.layers)
    if (!(l.length > 0.0) || !(l.max_offset > 0.0) || !std::isfinite(l.length) || !std::isfinite(l.max_offset))
      throw std::invalid_argument("layer length and max offset must be positive");
  const AdaptiveGraphSettings& a = s.adaptive;
  if (!(a.node_budget >= 1.0 && a.node_budget <= 100.0))
    throw std::invalid_argument("node budget must be between 1 and 100 (times the layer nodes)");
  if (a.max_edges < kMinMaxEdges || a.max_edges > kMaxMaxEdges)
    throw std::invalid_argument("max edges must be between " + std::to_string(kMinMaxEdges) + " and " +
                                std::to_string(kMaxMaxEdges));
  if (a.landing_rounds < 0 || a.landing_rounds > 8)
    throw std::invalid_argument("landing rounds must be between 0 and 8");
  if (!(a.min_segment > 0.0) || !std::isfinite(a.min_segment))
    throw std::invalid_argument("min segment must be a positive number of metres");
  if (!(a.arc_share >= 0.0 && a.arc_share <= 10.0)) throw std::invalid_argument("arc share must be between 0 and 10");
  if (!(a.later_round_extra >= 0.0 && a.later_round_extra <= 10.0))
    throw std::invalid_argument("later round extra must be between 0 and 10");
  if (!(a.focus_below >= 0.0 && a.focus_below <= 1.0)) throw std::invalid_argument("focus below must be between 0 and 1");
}

namespace {

// The nodes placed before the landing rounds (the layers, face and corner segments) and
// the node budget for the rounds.
std::vector<Node> initial_nodes(const RayShooter& rays, const GraphSettings& settings, double theta_max, int threads,
                                GraphReport& r, std::size_t& budget) {
  const ConfigurationSpace& cs = rays.cspace();
  const AdaptiveGraphSettings& a = settings.adaptive;
  std::vector<Node> nodes = place_layers(cs, settings.layers);
  r.layer_nodes = nodes.size();
  budget = std::max(static_cast<std::size_t>(a.node_budget * static_cast<double>(nodes.size())),
                    nodes.size() + a.min_extra_nodes);
  const auto append = [&](std::vector<Node> extra, std::size_t& count) {
    if (nodes.size() + extra.size() > budget) extra.resize(budget > nodes.size() ? budget - nodes.size() : 0);
    count += extra.size();
    nodes.insert(nodes.end(), extra.begin(), extra.end());
  };
  double smallest = settings.layers.front().length;
  for (const Layer& l : settings.layers) smallest = std::min(smallest, l.length);
  if (a.face_segments) append(face_segments(cs, smallest, a.min_segment), r.face_nodes);
  if (a.corner_segments) append(corner_segments(cs, a.min_segment), r.corner_nodes);
  // The edge limit: edges from every 16th node of the seeds, times 16, grow with the
  // square of the nodes.
  constexpr std::size_t kStride = 16;
  std::vector<Node> seeds = nodes;
  std::stable_sort(seeds.begin(), seeds.end(), [](const Node& x, const Node& y) { return x.face < y.face; });
  GraphOptions sample{theta_max, threads};
  sample.source_stride = kStride;
  const double edges = static_cast<double>(SegmentGraph::build(rays, std::move(seeds), sample).edges().size() * kStride);
  if (edges > 0.0) {
    const double limit = static_cast<double>(nodes.size()) * std::sqrt(static_cast<double>(a.max_edges) / edges);
    budget = std::max(nodes.size(), std::min(budget, static_cast<std::size_t>(limit)));
  }
  return nodes;
}

// Up to `landing_rounds` rounds of landing segments appended to `nodes` within `budget`
// (which grows as the rounds allow), the first from every node, each next one from the
// nodes the round before added.
void landing_rounds(const RayShooter& rays, const AdaptiveGraphSettings& a, double theta_max, int threads,
                    std::vector<Node>& nodes, std::size_t& budget, GraphReport& r) {
  const ConfigurationSpace& cs = rays.cspace();
  std::size_t sources = 0;
  std::size_t landed_before = 0;  // nodes the previous round added
  for (int round = 0; round < a.landing_rounds; ++round) {
    // A later round grows from the nodes the one before placed (beyond a door the robot
    // has just passed): it may add a share of them beyond the budget.
    if (round > 0) budget += static_cast<std::size_t>(a.later_round_extra * static_cast<double>(landed_before));
    if (nodes.size() >= budget) break;
    LandingSettings ls;
    ls.theta_max = theta_max;
    ls.min_segment = a.min_segment;
    ls.max_new = budget - nodes.size();
    ls.max_new_on_arcs = a.arc_segments ? static_cast<std::size_t>(a.arc_share * static_cast<double>(ls.max_new)) : 0;
    ls.threads = threads;
    std::vector<Node> landed = landing_segments(rays, nodes, sources, ls);
    if (landed.empty()) break;
    landed_before = landed.size();
    // Arc nodes come on top of the budget (up to arc_share of what the round may add).
    const auto on_arcs = static_cast<std::size_t>(
        std::count_if(landed.begin(), landed.end(), [&](const Node& n) { return cs.is_arc(n.face); }));
    budget += on_arcs;
    r.arc_nodes += on_arcs;
    sources = nodes.size();
    if (nodes.size() + landed.size() > budget) landed.resize(budget > nodes.size() ? budget - nodes.size() : 0);
    r.landing_nodes += landed.size();
    nodes.insert(nodes.end(), landed.begin(), landed.end());
    ++r.landing_rounds;
  }
}

// Gap segments appended to `nodes` beyond the budget, after the landing rounds: placed
// before them they drew the rounds' images away from the doors the rounds pass
// (room_32_32_4 at 1 degree 0.934 -> 0.647; after them 0.978).
void add_gap_segments(const RayShooter& rays, const GraphSettings& settings, double theta_max, std::vector<Node>& nodes,
                      GraphReport& r) {
  if (!settings.adaptive.gap_segments) return;
  double largest = 0.0;
  for (const Layer& l : settings.layers) largest = std::max(largest, l.length);
  std::vector<Node> gaps = gap_segments(rays, nodes, theta_max, settings.adaptive.min_segment, largest);
  r.gap_nodes += gaps.size();
  nodes.insert(nodes.end(), gaps.begin(), gaps.end());
}

// The graph of `nodes`, grouped by face first as SegmentGraph::build takes them (in a
// stable order).
SegmentGraph graph_of(const RayShooter& rays, std::vector<Node> nodes, const GraphOptions& options) {
  std::stable_sort(nodes.begin(), nodes.end(), [](const Node& x, const Node& y) { return x.face < y.face; });
  return SegmentGraph::build(rays, std::move(nodes), options);
}

}  // namespace

SegmentGraph build_graph(const RayShooter& rays, const GraphSettings& settings, double theta_max, int threads,
                         GraphReport* report, const std::optional<StateSegment>& reach_from) {
  GraphReport r;
  GraphOptions options{theta_max, threads};
  options.reach_from = reach_from;
  if (settings.kind != GraphKind::kAdaptive) {
    std::vector<Node> nodes = place_layers(rays.cspace(), settings.layers);
    r.layer_nodes = nodes.size();
    SegmentGraph graph = SegmentGraph::build(rays, std::move(nodes), options);
    r.sources = graph.sources_built();
    if (report) *report = r;
    return graph;
  }
  std::size_t budget = 0;
  std::vector<Node> nodes = initial_nodes(rays, settings, theta_max, threads, r, budget);
  landing_rounds(rays, settings.adaptive, theta_max, threads, nodes, budget, r);
  add_gap_segments(rays, settings, theta_max, nodes, r);
  SegmentGraph graph = graph_of(rays, std::move(nodes), options);
  // A given start that reaches few of the nodes placed before the landing rounds: the nodes
  // it does not reach are left out, and landing rounds from those it reaches spend the
  // budget they held.
  const auto few_reached = [&] {
    std::size_t initial = 0, reached = 0;
    for (std::size_t v = 0; v < graph.nodes().size(); ++v)
      if (is_initial_node(graph.nodes()[v])) ++initial, reached += graph.built_from(static_cast<int>(v)) ? 1 : 0;
    return static_cast<double>(reached) < settings.adaptive.focus_below * static_cast<double>(initial);
  };
  if (reach_from && few_reached()) {
    std::vector<Node> kept;
    for (std::size_t v = 0; v < graph.nodes().size(); ++v)
      if (graph.built_from(static_cast<int>(v)) && !is_gap_node(graph.nodes()[v])) kept.push_back(graph.nodes()[v]);
    landing_rounds(rays, settings.adaptive, theta_max, threads, kept, budget, r);
    r.gap_nodes = 0;  // placed again, for the nodes kept
    add_gap_segments(rays, settings, theta_max, kept, r);
    r.focused = true;
    graph = graph_of(rays, std::move(kept), options);
  }
  r.sources = graph.sources_built();
  if (report) *report = r;
  return graph;
}

}  // namespace surecover
