// Purpose: a fine grid of sample points over W that records which are certainly covered,
// used to decide quickly whether a step's region adds coverage (Algorithm 1's test). A
// heuristic for choosing forays only: the CCR itself is always the exact union of regions.
#pragma once

#include "planner/coverage/step_region.h"

#include <cstdint>
#include <vector>

namespace surecover {

class CoverageGrid {
 public:
  // Sample points at the centres of square cells of side `spacing` metres over [lo, hi].
  CoverageGrid(const Vec2& lo, const Vec2& hi, double spacing);

  double spacing() const { return spacing_; }
  // Number of uncovered sample points inside the region, counting stops at `enough`.
  std::size_t count_uncovered(const StepRegion& region, std::size_t enough) const;
  // Marks the sample points inside the region as covered.
  void mark(const StepRegion& region);
  std::size_t covered() const { return covered_; }

 private:
  // Cell columns [first, last] whose centres lie in [lo, hi], clamped; false if none.
  bool columns(double lo, double hi, long& first, long& last) const;
  // True when every sample of row r in columns [c0, c1] is covered.
  bool row_covered(long r, long c0, long c1) const;
  // Calls fn(row, first column, last column) for the region's samples row by row, until fn
  // returns false; with skip_covered, rows fully covered under the bounding box are skipped.
  template <typename RowFn> void for_each_row(const StepRegion& region, bool skip_covered, RowFn&& fn) const;

  Vec2 origin_;
  double spacing_;
  long cols_ = 0;
  long rows_ = 0;
  long words_per_row_ = 0;
  std::vector<std::uint64_t> bits_;  // 1 = covered
  std::size_t covered_ = 0;
};

}  // namespace surecover
