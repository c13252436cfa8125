// Purpose: stage 3 of the planner pipeline: the Theorem-1 region of each edge (rebuilt on
// demand from the source node and the stored landing segment, never stored), the coverage
// tracker that estimates what a region adds, and the exact certainly covered region of a
// set of crossed steps.
#pragma once

#include "planner/coverage/coverage_tracker.h"
#include "planner/graph/segment_graph.h"

#include <vector>

namespace surecover {

class EdgeRegions {
 public:
  // `graph` must outlive this object. rho: robot radius, metres.
  EdgeRegions(const SegmentGraph& graph, double rho) : graph_(&graph), rho_(rho) {}

  // The analytic region of edge `e`: from the source node's segment to the landing segment
  // (with the radius arc_step_radius gives when either is a sub-arc).
  StepRegion operator()(std::size_t e) const {
    const Edge& edge = graph_->edges()[e];
    const Node& from = graph_->nodes()[static_cast<std::size_t>(edge.source)];
    return StepRegion{from.p, from.q, edge.p, edge.q, radius(e)};
  }
  // The radius of edge `e`'s region (metres): rho, less a sub-arc's sagitta.
  double radius(std::size_t e) const {
    const Edge& edge = graph_->edges()[e];
    const Node& from = graph_->nodes()[static_cast<std::size_t>(edge.source)];
    const bool from_arc = graph_->on_arc(edge.source);
    const bool to_arc = graph_->on_arc(edge.target);
    return from_arc || to_arc ? arc_step_radius(rho_, (from.q - from.p).norm(), from_arc, (edge.q - edge.p).norm(), to_arc)
                              : rho_;
  }
  double robot_radius() const { return rho_; }

 private:
  const SegmentGraph* graph_;
  double rho_;
};

// A tracker over W's bounding box: sample points `spacing` metres apart, "adds coverage"
// above `min_gain` m^2.
CoverageTracker make_coverage_tracker(const Environment& environment, double min_gain, double spacing);

// The certainly covered region of `steps`: the exact union of their inscribed Theorem-1
// polygons built with each step's radius less `margin` (the planner's, planner.h) and
// `points_per_circle` vertices per circle, on `threads` threads; with `accumulate`, the
// paper's literal union grown one region at a time (Boost.Geometry). Deterministic.
MultiPolygon certainly_covered_union(const std::vector<StepRegion>& steps, double margin,
                                     int points_per_circle, bool accumulate, int threads);

}  // namespace surecover
