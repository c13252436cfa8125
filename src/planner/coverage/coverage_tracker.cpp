// Purpose: gain tests on the coverage grid; the CCR by merge tree or by accumulation.
#include "planner/coverage/coverage_tracker.h"

#include "planner/coverage/union_tree.h"

#include <boost/geometry/algorithms/union.hpp>

#include <cmath>
#include <vector>

namespace surecover {

struct CoverageTracker::State {
  explicit State(CoverageGrid g) : grid(std::move(g)) {}
  CoverageGrid grid;
  std::vector<bgx::MultiPolygon> committed;  // kMergeTree
  bgx::MultiPolygon accumulated;             // kAccumulated
};

CoverageTracker::CoverageTracker(Strategy strategy, double min_gain, CoverageGrid grid)
    : strategy_(strategy), state_(std::make_unique<State>(std::move(grid))) {
  const double cell = state_->grid.spacing() * state_->grid.spacing();
  enough_ = static_cast<std::size_t>(std::floor(min_gain / cell)) + 1;
}
CoverageTracker::~CoverageTracker() = default;

bool CoverageTracker::adds_coverage(const StepRegion& step) const {
  return state_->grid.count_uncovered(step, enough_) >= enough_;
}

void CoverageTracker::add(const StepRegion& step, const MultiPolygon& region) {
  state_->grid.mark(step);
  if (region.empty()) return;
  bgx::MultiPolygon b = bgx::to_boost(region);
  if (strategy_ == Strategy::kAccumulated) {
    bgx::MultiPolygon merged;
    boost::geometry::union_(state_->accumulated, b, merged);
    state_->accumulated = std::move(merged);
  } else {
    state_->committed.push_back(std::move(b));
  }
}

MultiPolygon CoverageTracker::region(int threads) const {
  if (strategy_ == Strategy::kAccumulated) return bgx::from_boost(state_->accumulated);
  return bgx::from_boost(detail::union_tree(state_->committed, threads));
}

}  // namespace surecover
