// Purpose: how many of a set of regions cover each sample point of W, so that what dropping
// one region would lose can be counted (the tour router's reverse delete). A heuristic for
// choosing edges only: the CCR itself is always the exact union of regions.
#pragma once

#include "planner/coverage/coverage_grid.h"
#include "planner/coverage/step_region.h"
#include "planner/geometry/environment.h"

#include <cstdint>
#include <vector>

namespace surecover {

class CoverageCounts {
 public:
  // Sample points at the centres of square cells of side `spacing` metres over W's
  // bounding box; samples outside W are never counted.
  CoverageCounts(const Environment& w, double spacing);

  double spacing() const { return spacing_; }
  // True when `grid` has the same sample points (its SampleRows may be added here).
  bool same_samples(const CoverageGrid& grid) const;
  void add(const StepRegion& region);
  // `region` must have been added before.
  void remove(const StepRegion& region);
  // Samples inside W covered by `region` and by no other region added (it must be added).
  std::size_t unique(const StepRegion& region) const;
  // The same for a region's sample rows worked out by a CoverageGrid over the same W with
  // the same spacing (CoverageGrid::rows_of: the same samples, without the geometry).
  void add(const CoverageGrid::SampleRows& rows);
  void remove(const CoverageGrid::SampleRows& rows);
  std::size_t unique(const CoverageGrid::SampleRows& rows) const;
  // The same, counted exactly up to `limit`: any value above `limit` means more than it
  // (the count stops at the first row that passes it).
  std::size_t unique(const CoverageGrid::SampleRows& rows, std::size_t limit) const;
  // Samples inside W covered by at least one region.
  std::size_t covered() const { return covered_; }

 private:
  template <typename Fn> void for_each_sample_row(const StepRegion& region, Fn&& fn) const;
  template <typename Fn> void for_each_sample_row(const CoverageGrid::SampleRows& rows, Fn&& fn) const;
  void add_samples(std::size_t i0, std::size_t i1);
  void remove_samples(std::size_t i0, std::size_t i1);
  std::size_t unique_samples(std::size_t i0, std::size_t i1) const;

  Vec2 origin_;
  double spacing_;
  long cols_ = 0;
  long rows_ = 0;
  std::vector<std::uint16_t> count_;  // saturates at 65535 (a sample under that many regions)
  std::vector<std::uint8_t> inside_;  // 1 = inside W
  std::size_t covered_ = 0;
};

}  // namespace surecover
