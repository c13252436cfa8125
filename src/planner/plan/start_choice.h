// Purpose: where a plan starts: a given start snapped onto dC and the graph node (or first
// step into the graph) it leads to, or, without a given start, the candidate start nodes
// of the largest strongly connected components.
#pragma once

#include "planner/plan/components.h"
#include "planner/plan/conditioned_map.h"

#include <optional>
#include <string>
#include <vector>

namespace surecover {

// The nearest point of dC to `x` as a known state (p == q), and its distance, metres.
struct BoundaryPoint {
  StateSegment state;  // face >= 0 on a face; face == -1 on an arc
  double distance = 0.0;
};
BoundaryPoint locate_on_boundary(const ConfigurationSpace& cspace, const Vec2& x);

// A given start further than this from dC is refused, metres.
constexpr double kStartOffBoundary = 1e-6;

struct StartChoice {
  std::optional<StateSegment> state;  // the known start state, when one was given
  std::vector<int> nodes;             // candidate start nodes, in the order to try them
  std::vector<int> containing;        // every node holding the given start, ascending
  std::optional<Edge> first_step;     // from `state` on no node into nodes.front()
  std::string rule;                   // how the start was chosen, in words
};

// With `given`: snapped onto dC (throws GeometryError when it is more than kStartOffBoundary away);
// the node containing it in the largest component, else the safe first step into the
// largest component reachable, else none (stuck). Without: the first nodes of the largest
// components with a cycle (at most `candidates`, each at least a quarter of the largest).
StartChoice choose_start(const ConditionedMap& map, const SegmentGraph& graph,
                         const GraphComponents& components, const std::optional<Vec2>& given,
                         double theta_max, int candidates);

}  // namespace surecover
