// Purpose: the certainly covered region as it grows during planning, and the question
// Algorithm 1 asks of every edge: "does this region add coverage?".
#pragma once

#include "planner/coverage/coverage_grid.h"
#include "planner/geometry/polygon.h"

#include <memory>

namespace surecover {

class CoverageTracker {
 public:
  enum class Strategy {
    kMergeTree,    // default: keep the regions, union them once by a merge tree
    kAccumulated,  // the paper's literal variant: one union polygon grown edge by edge
  };
  // An edge adds coverage when more than `min_gain` m^2 of its region is uncovered, the
  // uncovered area being estimated on `grid` (uncovered sample points x spacing^2). Both
  // strategies answer identically; they differ only in how the polygon CCR is formed.
  CoverageTracker(Strategy strategy, double min_gain, CoverageGrid grid);
  ~CoverageTracker();

  bool adds_coverage(const StepRegion& step) const;
  // Adds a crossed step: its analytic region to the grid, its polygon to the CCR.
  void add(const StepRegion& step, const MultiPolygon& region);
  // The CCR: the exact union of every polygon added.
  MultiPolygon region(int threads = 1) const;

 private:
  struct State;
  Strategy strategy_;
  std::size_t enough_;  // uncovered sample points that make a gain above min_gain
  std::unique_ptr<State> state_;
};

}  // namespace surecover
