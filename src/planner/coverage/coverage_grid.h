// Purpose: a fine grid of sample points over W that records which are certainly covered,
// used to decide quickly whether a step's region adds coverage (Algorithm 1's test). A
// heuristic for choosing forays only: the CCR itself is always the exact union of regions.
#pragma once

#include "planner/coverage/step_region.h"
#include "planner/geometry/environment.h"

#include <cstdint>
#include <vector>

namespace surecover {

// The x of every crossing of W's edges with the horizontal line at y (metres), sorted:
// a point of the line is in W when an odd number of them lie left of it (every ring alike,
// so the holes are outside).
void row_crossings(const Environment& w, double y, std::vector<double>& crossings);

class CoverageGrid {
 public:
  // Sample points at the centres of square cells of side `spacing` metres over [lo, hi].
  CoverageGrid(const Vec2& lo, const Vec2& hi, double spacing);
  // The same over W's bounding box, with the samples outside W set aside: never counted
  // as uncovered (a step's region lies in W), so the bands and rows beside walls can be
  // skipped once everything inside W there is covered.
  CoverageGrid(const Environment& w, double spacing);

  double spacing() const { return spacing_; }
  // The sample points: columns x rows at the centres of cells of `spacing` from `origin`.
  const Vec2& origin() const { return origin_; }
  long column_count() const { return cols_; }
  long row_count() const { return rows_; }
  // True when `other` has the same sample points: the SampleRows of one are the other's.
  bool same_samples(const CoverageGrid& other) const {
    return origin_ == other.origin_ && spacing_ == other.spacing_ && cols_ == other.cols_ && rows_ == other.rows_;
  }

  // The sample columns of a region, row by row: row first_row + i holds columns
  // [c0[i], c1[i]] (none when c0[i] > c1[i]). Worked out once, counted and marked many times
  // without the region's geometry.
  struct SampleRows {
    long first_row = 0;
    std::vector<std::int32_t> c0, c1;
  };
  SampleRows rows_of(const StepRegion& region) const;
  std::size_t count_uncovered(const SampleRows& rows, std::size_t enough) const;
  void mark(const SampleRows& rows);
  // Number of uncovered sample points (inside W) in the region; counting stops at `enough`.
  std::size_t count_uncovered(const StepRegion& region, std::size_t enough) const;
  // Marks the sample points inside the region as covered. count_uncovered may run on other
  // threads meanwhile (one thread marks): samples only ever become covered and every
  // shared word is accessed atomically, so such a count is at least the count after the
  // mark, and "fewer than `enough`" stays true once found.
  void mark(const StepRegion& region);
  // Marks every sample covered in `other`, which has the same samples (same_samples).
  void mark(const CoverageGrid& other);
  // Samples inside W marked covered (those outside W are never counted, as in counts).
  std::size_t covered() const { return covered_; }
  // Every sample uncovered again (as constructed).
  void clear();

 private:
  // Cell columns [first, last] whose centres lie in [lo, hi], clamped; false if none.
  bool columns(double lo, double hi, long& first, long& last) const;
  // True when every sample of row r in columns [c0, c1] (0 <= c0 <= c1) is covered or outside W.
  bool row_covered(long r, long c0, long c1) const;
  // True when every column of band b (or of block k) in [c0, c1] (0 <= c0 <= c1) is full.
  bool band_full(long b, long c0, long c1) const;
  bool block_full(long k, long c0, long c1) const;
  // Recomputes full_ of band b, word w, and block_full_ of its block.
  void update_full(long b, long w);
  // Calls fn(row, first column, last column) for the region's samples row by row, until fn
  // returns false; with skip_covered, rows fully covered under the bounding box are skipped.
  template <typename RowFn> void for_each_row(const StepRegion& region, bool skip_covered, RowFn&& fn) const;

  Vec2 origin_;
  double spacing_;
  long cols_ = 0;
  long rows_ = 0;
  long words_per_row_ = 0;
  // 1 = covered or outside W: the samples outside W are set from the start (from outside_),
  // so counts read one array. covered_ counts the samples inside W set since.
  std::vector<std::uint64_t> bits_;
  std::vector<std::uint64_t> outside_;  // 1 = outside W (all 0 without W)
  // Bands of kBandRows rows: bit c % 64 of full_[b * words_per_row_ + c / 64] is set when
  // the samples of band b in column c are all covered or outside W, so a region whose
  // extent there falls on such columns only has nothing to count. Column by column, not in
  // chunks of 8 columns: a sliver left uncovered within 8 columns of a region's extent no
  // longer sends the band's rows to be asked one by one (the maze at 1 degree: 24 % fewer
  // rows asked, 2.2 % fewer instructions in all).
  static constexpr long kBandRows = 8;
  std::vector<std::uint64_t> full_;
  // Blocks of kBlockBands bands (64 rows), the same way: block_full_[k * words_per_row_ + w]
  // is the AND of its bands' full_, so a region skips 64 rows with one extent.
  static constexpr long kBlockBands = 8;
  static constexpr long kBlockRows = kBandRows * kBlockBands;
  std::vector<std::uint64_t> block_full_;
  std::size_t covered_ = 0;
};

}  // namespace surecover
