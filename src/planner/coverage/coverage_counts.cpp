// Purpose: per-sample region counts over W.
#include "planner/coverage/coverage_counts.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

namespace surecover {

CoverageCounts::CoverageCounts(const Environment& w, double spacing) : origin_(w.min_corner()), spacing_(spacing) {
  const Vec2 extent = w.max_corner() - w.min_corner();
  cols_ = std::max(1L, static_cast<long>(std::ceil(extent.x() / spacing)));
  rows_ = std::max(1L, static_cast<long>(std::ceil(extent.y() / spacing)));
  count_.assign(static_cast<std::size_t>(cols_ * rows_), 0);
  inside_.assign(count_.size(), 0);
  // Row by row, even-odd over every ring (the holes are outside).
  std::vector<double> crossings;
  for (long r = 0; r < rows_; ++r) {
    const double y = origin_.y() + (static_cast<double>(r) + 0.5) * spacing_;
    row_crossings(w, y, crossings);
    std::size_t k = 0;
    for (long c = 0; c < cols_; ++c) {
      const double x = origin_.x() + (static_cast<double>(c) + 0.5) * spacing_;
      while (k < crossings.size() && crossings[k] < x) ++k;
      inside_[static_cast<std::size_t>(r * cols_ + c)] = k % 2 == 1 ? 1 : 0;
    }
  }
}

bool CoverageCounts::same_samples(const CoverageGrid& grid) const {
  return grid.origin() == origin_ && grid.spacing() == spacing_ && grid.column_count() == cols_ && grid.row_count() == rows_;
}

template <typename Fn>
void CoverageCounts::for_each_sample_row(const StepRegion& region, Fn&& fn) const {
  const auto [lo, hi] = region.bounds();
  if (lo.x() > hi.x() || lo.y() > hi.y()) return;
  const long r0 = std::max(0L, static_cast<long>(std::ceil((lo.y() - origin_.y()) / spacing_ - 0.5)));
  const long r1 = std::min(rows_ - 1, static_cast<long>(std::floor((hi.y() - origin_.y()) / spacing_ - 0.5)));
  for (long r = r0; r <= r1; ++r) {
    const auto span = region.row(origin_.y() + (static_cast<double>(r) + 0.5) * spacing_);
    if (!span) continue;
    const long c0 = std::max(0L, static_cast<long>(std::ceil((span->first - origin_.x()) / spacing_ - 0.5)));
    const long c1 = std::min(cols_ - 1, static_cast<long>(std::floor((span->second - origin_.x()) / spacing_ - 0.5)));
    if (c0 <= c1) fn(static_cast<std::size_t>(r * cols_ + c0), static_cast<std::size_t>(r * cols_ + c1));
  }
}

// `fn` may return false to stop at that row.
template <typename Fn>
void CoverageCounts::for_each_sample_row(const CoverageGrid::SampleRows& rows, Fn&& fn) const {
  for (std::size_t k = 0; k < rows.c0.size(); ++k) {
    const long r = rows.first_row + static_cast<long>(k);
    if (!(rows.c0[k] <= rows.c1[k] && r >= 0 && r < rows_)) continue;
    const auto i0 = static_cast<std::size_t>(r * cols_ + rows.c0[k]), i1 = static_cast<std::size_t>(r * cols_ + rows.c1[k]);
    if constexpr (std::is_same_v<std::invoke_result_t<Fn&, std::size_t, std::size_t>, bool>) {
      if (!fn(i0, i1)) return;
    } else {
      fn(i0, i1);
    }
  }
}

// Branch-free, so that the compiler vectorises the loops: inside_ is 0 or 1.
void CoverageCounts::add_samples(std::size_t i0, std::size_t i1) {
  std::size_t added = 0;
  for (std::size_t i = i0; i <= i1; ++i) {
    const unsigned c = count_[i], in = inside_[i];
    added += in & static_cast<unsigned>(c == 0);
    count_[i] = static_cast<std::uint16_t>(c + (in & static_cast<unsigned>(c != 65535)));
  }
  covered_ += added;
}

void CoverageCounts::remove_samples(std::size_t i0, std::size_t i1) {
  std::size_t removed = 0;
  for (std::size_t i = i0; i <= i1; ++i) {
    const unsigned c = count_[i], in = inside_[i];
    const unsigned down = in & static_cast<unsigned>(c != 0) & static_cast<unsigned>(c != 65535);
    removed += down & static_cast<unsigned>(c == 1);
    count_[i] = static_cast<std::uint16_t>(c - down);
  }
  covered_ -= removed;
}

std::size_t CoverageCounts::unique_samples(std::size_t i0, std::size_t i1) const {
  std::size_t n = 0;
  // Samples outside W are never counted (add_samples), so a count of 1 is inside.
  for (std::size_t i = i0; i <= i1; ++i) n += count_[i] == 1 ? 1 : 0;
  return n;
}

void CoverageCounts::add(const StepRegion& region) {
  for_each_sample_row(region, [&](std::size_t i0, std::size_t i1) { add_samples(i0, i1); });
}

void CoverageCounts::remove(const StepRegion& region) {
  for_each_sample_row(region, [&](std::size_t i0, std::size_t i1) { remove_samples(i0, i1); });
}

std::size_t CoverageCounts::unique(const StepRegion& region) const {
  std::size_t n = 0;
  for_each_sample_row(region, [&](std::size_t i0, std::size_t i1) { n += unique_samples(i0, i1); });
  return n;
}

void CoverageCounts::add(const CoverageGrid::SampleRows& rows) {
  for_each_sample_row(rows, [&](std::size_t i0, std::size_t i1) { add_samples(i0, i1); });
}

void CoverageCounts::remove(const CoverageGrid::SampleRows& rows) {
  for_each_sample_row(rows, [&](std::size_t i0, std::size_t i1) { remove_samples(i0, i1); });
}

std::size_t CoverageCounts::unique(const CoverageGrid::SampleRows& rows) const {
  return unique(rows, std::numeric_limits<std::size_t>::max());
}

std::size_t CoverageCounts::unique(const CoverageGrid::SampleRows& rows, std::size_t limit) const {
  std::size_t n = 0;
  for_each_sample_row(rows, [&](std::size_t i0, std::size_t i1) {
    n += unique_samples(i0, i1);
    return n <= limit;
  });
  return n;
}

}  // namespace surecover
