// Purpose: the segment graph of Section VI-A: nodes are segments of possible states on
// faces of dC, an edge n_i -> n_j is a safe action landing the whole segment inside n_j.
// Edges keep only what is needed to rebuild their Theorem-1 region on demand (the source
// segment is the source node's; the landing segment is stored), never a polygon.
#pragma once

#include "planner/graph/layers.h"
#include "planner/motion/safe_action.h"

#include <cstdint>
#include <span>
#include <vector>

namespace surecover {

struct Edge {
  std::int32_t source = -1;
  std::int32_t target = -1;
  double u = 0.0;  // commanded heading, radians: the middle of the feasible interval
  Vec2 p;          // landing segment [p, q] inside the target node
  Vec2 q;
};

struct GraphOptions {
  double theta_max = 0.0;  // radians, in (0, pi/2)
  int threads = 1;         // edge construction threads; the result does not depend on it
};

class SegmentGraph {
 public:
  // Builds all edges between `nodes` (as placed by place_layers: grouped by face).
  static SegmentGraph build(const RayShooter& rays, std::vector<Node> nodes,
                            const GraphOptions& options);

  const std::vector<Node>& nodes() const { return nodes_; }
  // Edges sorted by source, then target.
  const std::vector<Edge>& edges() const { return edges_; }
  // Indices into edges() of the edges leaving `node`.
  std::span<const Edge> out_edges(int node) const;
  std::size_t first_out_edge(int node) const { return out_offsets_[static_cast<std::size_t>(node)]; }

  // Edges from an arbitrary possible-state segment (for example a known start state that
  // lies on no node) to every node, in target order.
  std::vector<Edge> edges_from(const RayShooter& rays, const StateSegment& from,
                               std::int32_t source_id, double theta_max) const;

  StateSegment state_of(int node, const ConfigurationSpace& cspace) const;

 private:
  std::vector<Node> nodes_;
  std::vector<Edge> edges_;
  std::vector<std::size_t> out_offsets_;  // CSR: size nodes + 1
  std::vector<std::size_t> face_begin_;   // nodes of face f: [face_begin_[f], face_begin_[f+1])
};

}  // namespace surecover
