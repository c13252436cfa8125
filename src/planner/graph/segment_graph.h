// Purpose: the segment graph of Section VI-A: nodes are segments of possible states on
// faces of dC (and, in the adaptive graph, sub-arcs of its arcs), an edge n_i -> n_j is a safe action landing the whole segment inside n_j.
// Edges keep only what is needed to rebuild their Theorem-1 region on demand (the source
// segment is the source node's; the landing segment is stored), never a polygon.
#pragma once

#include "planner/graph/layers.h"
#include "planner/motion/safe_action.h"

#include <cstdint>
#include <optional>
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

// How build() finds the targets to test from each node. Both give the same edges.
enum class TargetSearch {
  kAuto,      // kRays when the nodes outnumber 12 x pi / theta_max rays, else kAllPairs
  kRays,      // reachable_candidates: about pi / theta_max rays per node
  kAllPairs,  // every node (cheaper on small or open maps)
};

struct GraphOptions {
  double theta_max = 0.0;  // radians, in (0, pi/2)
  int threads = 1;         // edge construction threads; the result does not depend on it
  TargetSearch targets = TargetSearch::kAuto;
  // Edges only from every source_stride-th node (a sample, to estimate the size of the
  // whole graph); 1: every node.
  std::size_t source_stride = 1;
  // A known start state: then only the nodes a robot starting there can come to be in get
  // their out-edges. Those are the nodes holding the start (or, when none does, the
  // targets of its safe first steps), then every edge's target and every node holding a
  // node reached (a robot in a segment is in every segment holding it). No plan from
  // this start leaves them, so its plans are the same as on the whole graph.
  std::optional<StateSegment> reach_from{};
};

// The nodes on the face of `at` holding its point at.p (within the tolerance of C),
// ascending; none when `at` lies on no face (an arc). `nodes` as SegmentGraph::nodes().
std::vector<int> nodes_holding(const std::vector<Node>& nodes, const ConfigurationSpace& cspace, const StateSegment& at);

// The possible states of `node` (its inward direction: the face's normal, or the radial
// direction at a sub-arc's middle).
StateSegment state_of(const Node& node, const ConfigurationSpace& cspace);
// A state of `node` in its middle (on a sub-arc the arc's middle, not the chord's).
Vec2 middle_state(const Node& node, const ConfigurationSpace& cspace);

class SegmentGraph {
 public:
  // Builds all edges between `nodes` (as placed by place_layers: grouped by face).
  static SegmentGraph build(const RayShooter& rays, std::vector<Node> nodes,
                            const GraphOptions& options);

  const std::vector<Node>& nodes() const { return nodes_; }
  // True when node `node` is a sub-arc of an arc of dC rather than a segment of a face.
  bool on_arc(int node) const {
    return static_cast<std::size_t>(nodes_[static_cast<std::size_t>(node)].face) >= face_count_;
  }
  // Edges sorted by source, then target.
  const std::vector<Edge>& edges() const { return edges_; }
  // How many nodes had their out-edges built: all but those GraphOptions::reach_from (or
  // source_stride) left out.
  std::size_t sources_built() const;
  // Whether node `node` had its out-edges built (it may have none).
  bool built_from(int node) const { return built_[static_cast<std::size_t>(node)] != 0; }
  // Indices into edges() of the edges leaving `node`.
  std::span<const Edge> out_edges(int node) const;
  std::size_t first_out_edge(int node) const { return out_offsets_[static_cast<std::size_t>(node)]; }

  // Edges from an arbitrary possible-state segment (for example a known start state that
  // lies on no node) to every node, in target order.
  std::vector<Edge> edges_from(const RayShooter& rays, const StateSegment& from,
                               std::int32_t source_id, double theta_max) const;

  StateSegment state_of(int node, const ConfigurationSpace& cspace) const;

  // The nodes an edge from `from` can reach, a superset found without testing node pairs:
  // rays from the middle of `from`, theta_max apart over the headings into C, and the nodes
  // holding (within a small pad) the points where they first meet dC. An edge with heading
  // u lands every ray from its source segment with a heading in [u - theta_max, u +
  // theta_max] inside its target, and one of the rays lies in that range, so every target
  // is found. Sorted, no repeats. Needs the index that build() makes.
  std::vector<std::size_t> reachable_candidates(const RayShooter& rays, const StateSegment& from,
                                                double theta_max) const;

 private:
  // Nodes of one layer on one face, sorted by start; an index range into by_start_.
  struct Run {
    std::size_t begin = 0;
    std::size_t end = 0;
    double max_length = 0.0;  // metres
  };
  // Edges from `from` to the nodes `targets` (sorted), in target order.
  std::vector<Edge> edges_to(const RayShooter& rays, const StateSegment& from, std::int32_t source_id,
                             double theta_max, std::span<const std::size_t> targets) const;
  // Builds by_start_, runs_ and the primitives near each primitive (bounding boxes within
  // the candidate pad: a superset of those a ray's hit point can be that close to).
  void index_candidates(const RayShooter& rays);
  static double candidate_pad(const ConfigurationSpace& cspace);
  // Calls fn(node) for every node of `face` meeting [lo - pad, hi + pad]: starting at most at
  // hi + pad and ending at least at lo - pad (with lo > hi: the nodes holding [hi, lo]).
  template <typename Fn> void for_each_node_meeting(std::size_t face, double lo, double hi, double pad, Fn&& fn) const;
  // Sets the bit (in `found`, one per node) of every node of `face` meeting [lo - pad, hi + pad].
  void add_nodes_meeting(std::size_t face, double lo, double hi, double pad, std::vector<std::uint64_t>& found) const;

  std::vector<Node> nodes_;
  std::size_t face_count_ = 0;  // faces of dC: primitive ids from here on are arcs
  std::vector<Edge> edges_;
  std::vector<char> built_;  // per node: built_from
  std::vector<std::size_t> out_offsets_;  // CSR: size nodes + 1
  std::vector<std::size_t> face_begin_;   // nodes of primitive f: [face_begin_[f], face_begin_[f+1])
  std::vector<std::size_t> by_start_;     // node indices, run by run
  std::vector<Run> runs_;                 // runs of face f: [face_runs_[f], face_runs_[f+1])
  std::vector<std::size_t> face_runs_;
  // Per primitive of dC (by primitive id): the faces near it, and the arcs when nodes lie
  // on arcs, as primitive ids.
  std::vector<std::vector<int>> primitives_near_;
};

}  // namespace surecover
