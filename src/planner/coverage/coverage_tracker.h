// Purpose: the question Algorithm 1 asks of every edge, "does this region add coverage to
// the certainly covered region so far?", answered on a grid of sample points.
#pragma once

#include "planner/coverage/coverage_grid.h"

namespace surecover {

class CoverageTracker {
 public:
  // An edge adds coverage when more than `min_gain` m^2 of its region is uncovered, the
  // uncovered area being estimated on `grid` (uncovered sample points x spacing^2). This
  // only chooses forays: the CCR itself is the exact union of the crossed edges' polygons.
  CoverageTracker(double min_gain, CoverageGrid grid);

  bool adds_coverage(const StepRegion& step) const;
  // Uncovered sample points inside W in the region, counting stops at `enough`.
  std::size_t new_samples(const StepRegion& step, std::size_t enough) const;
  // The same for a region's sample rows worked out before (CoverageGrid::rows_of).
  CoverageGrid::SampleRows rows_of(const StepRegion& step) const { return grid_.rows_of(step); }
  std::size_t new_samples(const CoverageGrid::SampleRows& rows, std::size_t enough) const {
    return grid_.count_uncovered(rows, enough);
  }
  void add(const CoverageGrid::SampleRows& rows) { grid_.mark(rows); }
  // Sample points a region must add to add coverage (more than min_gain m^2).
  std::size_t enough() const { return enough_; }
  // Records a crossed step: its sample points are covered from now on.
  void add(const StepRegion& step) { grid_.mark(step); }
  const CoverageGrid& grid() const { return grid_; }
  // Sample points covered so far (x spacing^2: an estimate of the CCR's area).
  std::size_t covered_samples() const { return grid_.covered(); }

 private:
  CoverageGrid grid_;
  std::size_t enough_;  // uncovered sample points that make a gain above min_gain
};

}  // namespace surecover
