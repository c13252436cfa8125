// Purpose: gain tests on the coverage grid.
#include "planner/coverage/coverage_tracker.h"

#include <cmath>

namespace surecover {

CoverageTracker::CoverageTracker(double min_gain, CoverageGrid grid) : grid_(std::move(grid)) {
  const double cell = grid_.spacing() * grid_.spacing();
  enough_ = static_cast<std::size_t>(std::floor(min_gain / cell)) + 1;
}

bool CoverageTracker::adds_coverage(const StepRegion& step) const {
  return grid_.count_uncovered(step, enough_) >= enough_;
}

std::size_t CoverageTracker::new_samples(const StepRegion& step, std::size_t enough) const {
  return grid_.count_uncovered(step, enough);
}

}  // namespace surecover
