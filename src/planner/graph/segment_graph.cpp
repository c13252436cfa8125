// Purpose: edge construction: analytic heading interval per node pair, then the safe-action
// test at its middle. Parallel over source nodes, deterministic output.
#include "planner/graph/segment_graph.h"

#include "planner/graph/heading_interval.h"

#include <atomic>
#include <thread>

namespace surecover {
namespace {

// Margin (radians) kept between an extremal heading and the source face's direction.
constexpr double kHeadingMargin = 1e-6;

}  // namespace

std::span<const Edge> SegmentGraph::out_edges(int node) const {
  const auto n = static_cast<std::size_t>(node);
  return {edges_.data() + out_offsets_[n], out_offsets_[n + 1] - out_offsets_[n]};
}

StateSegment SegmentGraph::state_of(int node, const ConfigurationSpace& cspace) const {
  const Node& n = nodes_[static_cast<std::size_t>(node)];
  return {n.p, n.q, cspace.faces()[static_cast<std::size_t>(n.face)].inward_normal(), n.face};
}

std::vector<Edge> SegmentGraph::edges_from(const RayShooter& rays, const StateSegment& from,
                                           std::int32_t source_id, double theta_max) const {
  std::vector<Edge> out;
  const ConfigurationSpace& cs = rays.cspace();
  const double tol = cs.tolerance();
  const auto& faces = cs.faces();
  for (std::size_t g = 0; g + 1 < face_begin_.size(); ++g) {
    if (static_cast<int>(g) == from.face || face_begin_[g] == face_begin_[g + 1]) continue;
    const Face& face = faces[g];
    // The target face must lie (partly) in front of the source, and the source behind
    // nothing of it: both start points strictly on the target's inner side.
    if (from.inward.dot(face.a - from.p) <= tol && from.inward.dot(face.b - from.p) <= tol &&
        from.inward.dot(face.a - from.q) <= tol && from.inward.dot(face.b - from.q) <= tol)
      continue;
    const Vec2 gdir = face.unit();
    if (cross(gdir, from.p - face.a) <= tol || cross(gdir, from.q - face.a) <= tol) continue;
    if (!landing_actions(from.p, from.q, face.a, face.b, from.inward, theta_max, kHeadingMargin))
      continue;
    for (std::size_t j = face_begin_[g]; j < face_begin_[g + 1]; ++j) {
      const Node& target = nodes_[j];
      const auto interval =
          landing_actions(from.p, from.q, target.p, target.q, from.inward, theta_max, kHeadingMargin);
      if (!interval) continue;
      const double u = wrap_angle(interval->middle());
      const auto next = next_possible_states(rays, from, u, theta_max);
      if (!next || next->face != static_cast<int>(g)) continue;
      // Landing inside the target segment, by arc length along the face.
      const double sp = gdir.dot(next->p - face.a);
      const double sq = gdir.dot(next->q - face.a);
      const double len = (target.q - target.p).norm();
      if (sp < target.start - tol || sq > target.start + len + tol) continue;
      out.push_back({source_id, static_cast<std::int32_t>(j), u, next->p, next->q});
    }
  }
  return out;
}

SegmentGraph SegmentGraph::build(const RayShooter& rays, std::vector<Node> nodes,
                                 const GraphOptions& options) {
  SegmentGraph graph;
  graph.nodes_ = std::move(nodes);
  const ConfigurationSpace& cs = rays.cspace();
  const std::size_t face_count = cs.faces().size();
  graph.face_begin_.assign(face_count + 1, 0);
  for (const Node& n : graph.nodes_) ++graph.face_begin_[static_cast<std::size_t>(n.face) + 1];
  for (std::size_t f = 0; f < face_count; ++f) graph.face_begin_[f + 1] += graph.face_begin_[f];

  const std::size_t n_nodes = graph.nodes_.size();
  std::vector<std::vector<Edge>> per_node(n_nodes);
  std::atomic<std::size_t> next_node{0};
  const auto worker = [&] {
    for (std::size_t i = next_node++; i < n_nodes; i = next_node++)
      per_node[i] = graph.edges_from(rays, graph.state_of(static_cast<int>(i), cs),
                                     static_cast<std::int32_t>(i), options.theta_max);
  };
  const int threads = std::max(1, options.threads);
  if (threads == 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
  }
  graph.out_offsets_.assign(n_nodes + 1, 0);
  std::size_t total = 0;
  for (std::size_t i = 0; i < n_nodes; ++i) total += per_node[i].size();
  graph.edges_.reserve(total);
  for (std::size_t i = 0; i < n_nodes; ++i) {
    graph.out_offsets_[i] = graph.edges_.size();
    graph.edges_.insert(graph.edges_.end(), per_node[i].begin(), per_node[i].end());
    std::vector<Edge>().swap(per_node[i]);
  }
  graph.out_offsets_[n_nodes] = graph.edges_.size();
  return graph;
}

}  // namespace surecover
