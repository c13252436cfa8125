// Purpose: bit rows of covered sample points, filled and counted by analytic row intervals.
#include "planner/coverage/coverage_grid.h"

#include <algorithm>
#include <bit>
#include <cmath>

namespace surecover {
namespace {

// Bits of 64-bit word w that fall in columns [c0, c1].
std::uint64_t word_mask(long w, long c0, long c1) {
  std::uint64_t mask = ~0ULL;
  if (w == c0 / 64) mask &= ~0ULL << (c0 % 64);
  if (w == c1 / 64 && c1 % 64 != 63) mask &= (1ULL << (c1 % 64 + 1)) - 1;
  return mask;
}

}  // namespace

CoverageGrid::CoverageGrid(const Vec2& lo, const Vec2& hi, double spacing)
    : origin_(lo), spacing_(spacing) {
  cols_ = std::max(1L, static_cast<long>(std::ceil((hi.x() - lo.x()) / spacing)));
  rows_ = std::max(1L, static_cast<long>(std::ceil((hi.y() - lo.y()) / spacing)));
  words_per_row_ = (cols_ + 63) / 64;
  bits_.assign(static_cast<std::size_t>(words_per_row_ * rows_), 0);
}

bool CoverageGrid::columns(double lo, double hi, long& first, long& last) const {
  // centre of column i: origin.x + (i + 0.5) * spacing
  first = std::max(0L, static_cast<long>(std::ceil((lo - origin_.x()) / spacing_ - 0.5)));
  last = std::min(cols_ - 1, static_cast<long>(std::floor((hi - origin_.x()) / spacing_ - 0.5)));
  return first <= last;
}

bool CoverageGrid::row_covered(long r, long c0, long c1) const {
  const std::uint64_t* row = bits_.data() + r * words_per_row_;
  for (long w = c0 / 64; w <= c1 / 64; ++w) {
    const std::uint64_t mask = word_mask(w, c0, c1);
    if ((row[w] & mask) != mask) return false;
  }
  return true;
}

template <typename RowFn>
void CoverageGrid::for_each_row(const StepRegion& region, bool skip_covered, RowFn&& fn) const {
  const auto [lo, hi] = region.bounds();
  if (lo.x() > hi.x() || lo.y() > hi.y()) return;
  const long r0 = std::max(0L, static_cast<long>(std::ceil((lo.y() - origin_.y()) / spacing_ - 0.5)));
  const long r1 = std::min(rows_ - 1, static_cast<long>(std::floor((hi.y() - origin_.y()) / spacing_ - 0.5)));
  // The bounding box's columns, one more on each side against rounding of row intervals.
  long b0 = 0, b1 = 0;
  const bool box_has_columns = columns(lo.x() - spacing_, hi.x() + spacing_, b0, b1);
  for (long r = r0; r <= r1; ++r) {
    // A row whose samples under the bounding box are all covered has nothing to count:
    // skipping it saves the analytic row interval (most rows, late in Algorithm 1).
    if (skip_covered && box_has_columns && row_covered(r, b0, b1)) continue;
    const double y = origin_.y() + (static_cast<double>(r) + 0.5) * spacing_;
    const auto span = region.row(y);
    if (!span) continue;
    long c0 = 0, c1 = 0;
    if (!columns(span->first, span->second, c0, c1)) continue;
    if (!fn(r, c0, c1)) return;
  }
}

std::size_t CoverageGrid::count_uncovered(const StepRegion& region, std::size_t enough) const {
  std::size_t count = 0;
  for_each_row(region, true, [&](long r, long c0, long c1) {
    const std::uint64_t* row = bits_.data() + r * words_per_row_;
    for (long w = c0 / 64; w <= c1 / 64; ++w) {
      const std::uint64_t mask = word_mask(w, c0, c1);
      count += static_cast<std::size_t>(std::popcount(~row[w] & mask));
    }
    return count < enough;
  });
  return count;
}

void CoverageGrid::mark(const StepRegion& region) {
  for_each_row(region, false, [&](long r, long c0, long c1) {
    std::uint64_t* row = bits_.data() + r * words_per_row_;
    for (long w = c0 / 64; w <= c1 / 64; ++w) {
      const std::uint64_t mask = word_mask(w, c0, c1);
      covered_ += static_cast<std::size_t>(std::popcount(~row[w] & mask));
      row[w] |= mask;
    }
    return true;
  });
}

}  // namespace surecover
