// Purpose: bit rows of covered sample points, filled and counted by analytic row intervals.
#include "planner/coverage/coverage_grid.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <stdexcept>

namespace surecover {
namespace {

// The 64-bit words of row columns [c0, c1] (0 <= c0 <= c1): words w0 to w1, the bits of
// w0 at or right of c0 (`first`) and of w1 at or left of c1 (`last`). Worked out once per
// row, not per word: these loops are the router's innermost.
struct ColumnWords {
  std::uint64_t w0, w1, first, last;
  ColumnWords(long c0, long c1)
      : w0(static_cast<std::uint64_t>(c0) / 64), w1(static_cast<std::uint64_t>(c1) / 64),
        first(~0ULL << (static_cast<std::uint64_t>(c0) % 64)),
        last(~0ULL >> (63 - static_cast<std::uint64_t>(c1) % 64)) {}
};

// True when word(w) has every bit of the columns set.
template <typename Word> [[gnu::always_inline]] inline bool all_set(const ColumnWords& cw, Word&& word) {
  if (cw.w0 == cw.w1) return (word(cw.w0) & cw.first & cw.last) == (cw.first & cw.last);
  if ((word(cw.w0) & cw.first) != cw.first) return false;
  for (std::uint64_t w = cw.w0 + 1; w < cw.w1; ++w)
    if (word(w) != ~0ULL) return false;
  return (word(cw.w1) & cw.last) == cw.last;
}

// bits_ and full_ are read and written as relaxed atomics: count_uncovered may run on
// other threads while mark runs (coverage_grid.h). Plain loads and stores on x86-64.
template <typename T> T load(const T& v) {
  return std::atomic_ref<T>(const_cast<T&>(v)).load(std::memory_order_relaxed);
}
template <typename T> void store(T& v, T value) {
  std::atomic_ref<T>(v).store(value, std::memory_order_relaxed);
}

// Samples of one row in columns [c0, c1] (0 <= c0 <= c1) neither covered nor outside W
// (open at 1 degree: 49 instructions a row, 80 with a mask worked out per word). The bits
// of samples outside W are set from the start, so one array is read.
[[gnu::always_inline]] inline std::size_t uncovered_words(const std::uint64_t* row, long c0, long c1) {
  const ColumnWords cw(c0, c1);
  const auto free_bits = [&](std::uint64_t w) { return ~load(row[w]); };
  if (cw.w0 == cw.w1) return static_cast<std::size_t>(std::popcount(free_bits(cw.w0) & cw.first & cw.last));
  std::size_t count = static_cast<std::size_t>(std::popcount(free_bits(cw.w0) & cw.first));
  for (std::uint64_t w = cw.w0 + 1; w < cw.w1; ++w) count += static_cast<std::size_t>(std::popcount(free_bits(w)));
  return count + static_cast<std::size_t>(std::popcount(free_bits(cw.w1) & cw.last));
}

// Counting is most of the router's time; Debian's baseline x86-64 has no popcnt
// instruction, so on x86-64 the counting and marking loops below are also built for CPUs that have
// it and picked at load time (each a whole loop, so that a row costs no call through the
// picker). Not under ThreadSanitizer: the picking runs while the loader relocates, before
// TSan's runtime starts, and every binary of the tsan preset crashed there.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__POPCNT__) && !defined(__clang__) && \
    !defined(__SANITIZE_THREAD__)
#define SURECOVER_POPCNT_CLONES [[gnu::target_clones("popcnt", "default")]]
#else
#define SURECOVER_POPCNT_CLONES
#endif

// One row (the rows of a region worked out on the fly).
SURECOVER_POPCNT_CLONES
std::size_t uncovered_in_row(const std::uint64_t* row, long c0, long c1) {
  return uncovered_words(row, c0, c1);
}

// The rows of a region worked out before (CoverageGrid::SampleRows), stopping at `enough`.
SURECOVER_POPCNT_CLONES
std::size_t uncovered_in_rows(const std::uint64_t* bits, long words_per_row, const CoverageGrid::SampleRows& rows,
                              std::size_t enough) {
  std::size_t count = 0;
  for (std::size_t i = 0; i < rows.c0.size() && count < enough; ++i) {
    const long c0 = rows.c0[i], c1 = rows.c1[i];
    if (c0 > c1) continue;
    const long r = rows.first_row + static_cast<long>(i);
    count += uncovered_words(bits + r * words_per_row, c0, c1);
  }
  return count;
}

// Sets the bits of the rows (CoverageGrid::SampleRows) in `bits`; returns how many were not
// set before (samples outside W are set already, so they are not counted). The only
// writer: bits are stored as relaxed atomics for concurrent counts.
SURECOVER_POPCNT_CLONES
std::size_t mark_rows(std::uint64_t* bits, long words_per_row, const CoverageGrid::SampleRows& rows) {
  std::size_t added = 0;
  const auto set = [&](std::uint64_t& word, std::uint64_t mask) {
    added += static_cast<std::size_t>(std::popcount(~word & mask));
    store(word, word | mask);
  };
  for (std::size_t i = 0; i < rows.c0.size(); ++i) {
    const long c0 = rows.c0[i], c1 = rows.c1[i];
    if (c0 > c1) continue;
    std::uint64_t* row = bits + (rows.first_row + static_cast<long>(i)) * words_per_row;
    const ColumnWords cw(c0, c1);
    if (cw.w0 == cw.w1) {
      set(row[cw.w0], cw.first & cw.last);
      continue;
    }
    set(row[cw.w0], cw.first);
    for (std::uint64_t w = cw.w0 + 1; w < cw.w1; ++w) set(row[w], ~0ULL);
    set(row[cw.w1], cw.last);
  }
  return added;
}

#undef SURECOVER_POPCNT_CLONES

// True when every column of `flags` (one bit per column, as bits_) in [c0, c1] is set.
bool columns_full(const std::uint64_t* flags, long c0, long c1) {
  return all_set(ColumnWords(c0, c1), [&](std::uint64_t w) { return load(flags[w]); });
}

}  // namespace

CoverageGrid::CoverageGrid(const Vec2& lo, const Vec2& hi, double spacing)
    : origin_(lo), spacing_(spacing) {
  cols_ = std::max(1L, static_cast<long>(std::ceil((hi.x() - lo.x()) / spacing)));
  rows_ = std::max(1L, static_cast<long>(std::ceil((hi.y() - lo.y()) / spacing)));
  words_per_row_ = (cols_ + 63) / 64;
  bits_.assign(static_cast<std::size_t>(words_per_row_ * rows_), 0);
  outside_.assign(bits_.size(), 0);
  full_.assign(static_cast<std::size_t>(words_per_row_ * ((rows_ + kBandRows - 1) / kBandRows)), 0);
  block_full_.assign(static_cast<std::size_t>(words_per_row_ * ((rows_ + kBlockRows - 1) / kBlockRows)), 0);
}

void row_crossings(const Environment& w, double y, std::vector<double>& crossings) {
  crossings.clear();
  for (const WallEdge& e : w.edges())
    if ((e.a.y() > y) != (e.b.y() > y))
      crossings.push_back(e.a.x() + (y - e.a.y()) / (e.b.y() - e.a.y()) * (e.b.x() - e.a.x()));
  std::sort(crossings.begin(), crossings.end());
}

CoverageGrid::CoverageGrid(const Environment& w, double spacing)
    : CoverageGrid(w.min_corner(), w.max_corner(), spacing) {
  // Row by row, even-odd: a sample is inside W when an odd number of W's edges cross the
  // row to its left (every ring alike, so the holes are outside).
  std::vector<double> crossings;
  for (long r = 0; r < rows_; ++r) {
    const double y = origin_.y() + (static_cast<double>(r) + 0.5) * spacing_;
    row_crossings(w, y, crossings);
    std::uint64_t* row = outside_.data() + r * words_per_row_;
    std::size_t k = 0;  // crossings left of the current sample
    for (long c = 0; c < cols_; ++c) {
      const double x = origin_.x() + (static_cast<double>(c) + 0.5) * spacing_;
      while (k < crossings.size() && crossings[k] < x) ++k;
      if (k % 2 == 0) row[c / 64] |= 1ULL << (c % 64);
    }
  }
  bits_ = outside_;
  for (long b = 0; b * kBandRows < rows_; ++b)
    for (long wd = 0; wd < words_per_row_; ++wd) update_full(b, wd);
}

void CoverageGrid::update_full(long b, long w) {
  // Columns past the last one count as full; so do rows past the last one.
  const std::uint64_t pad = (w == words_per_row_ - 1 && cols_ % 64 != 0) ? ~0ULL << (cols_ % 64) : 0;
  std::uint64_t all = ~0ULL;
  for (long r = b * kBandRows; r < std::min(rows_, (b + 1) * kBandRows); ++r) {
    const std::size_t i = static_cast<std::size_t>(r * words_per_row_ + w);
    all &= bits_[i] | pad;  // only the writer calls this: plain reads
  }
  store(full_[static_cast<std::size_t>(b * words_per_row_ + w)], all);
  const long k = b / kBlockBands;
  const long bands = (rows_ + kBandRows - 1) / kBandRows;
  std::uint64_t block = ~0ULL;
  for (long i = k * kBlockBands; i < std::min(bands, (k + 1) * kBlockBands); ++i)
    block &= full_[static_cast<std::size_t>(i * words_per_row_ + w)];
  store(block_full_[static_cast<std::size_t>(k * words_per_row_ + w)], block);
}

bool CoverageGrid::band_full(long b, long c0, long c1) const {
  return columns_full(full_.data() + b * words_per_row_, c0, c1);
}

bool CoverageGrid::block_full(long k, long c0, long c1) const {
  return columns_full(block_full_.data() + k * words_per_row_, c0, c1);
}

void CoverageGrid::clear() {
  bits_ = outside_;
  for (long b = 0; b * kBandRows < rows_; ++b)
    for (long w = 0; w < words_per_row_; ++w) update_full(b, w);
  covered_ = 0;
}

bool CoverageGrid::columns(double lo, double hi, long& first, long& last) const {
  // centre of column i: origin.x + (i + 0.5) * spacing
  first = std::max(0L, static_cast<long>(std::ceil((lo - origin_.x()) / spacing_ - 0.5)));
  last = std::min(cols_ - 1, static_cast<long>(std::floor((hi - origin_.x()) / spacing_ - 0.5)));
  return first <= last;
}

bool CoverageGrid::row_covered(long r, long c0, long c1) const {
  const std::uint64_t* row = bits_.data() + r * words_per_row_;
  return all_set(ColumnWords(c0, c1), [&](std::uint64_t w) { return load(row[w]); });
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
  // Does the region's extent over rows [r, last] fall on full columns only (by `full`)?
  // Leaves that extent's columns in [e0, e1] when it does not.
  // The superset from two of the four axes first: when it holds no sample, or only full
  // columns, so does the extent, at half the cost.
  const auto extent_full = [&](long r, long last, long& e0, long& e1, const auto& full) {
    const double y_lo = origin_.y() + (static_cast<double>(r) + 0.5) * spacing_;
    const double y_hi = origin_.y() + (static_cast<double>(last) + 0.5) * spacing_;
    const auto wide = region.band_extent_superset(y_lo, y_hi);
    // one more column on each side against rounding
    if (!wide || !columns(wide->first - spacing_, wide->second + spacing_, e0, e1) || full(e0, e1)) return true;
    const auto extent = region.refine_band_extent(y_lo, y_hi, *wide);
    return !extent || !columns(extent->first - spacing_, extent->second + spacing_, e0, e1) || full(e0, e1);
  };
  // Columns that hold the region's samples in the rows of the current band: its band
  // extent once that is known (narrower than the bounding box when the region is slanted).
  long w0 = b0, w1 = b1;
  long k0 = b0, k1 = b1;  // ... and its block extent's
  for (long r = r0; r <= r1; ++r) {
    // Blocks (64 rows), then bands (8 rows), that the region misses (its extent there holds
    // no sample) or, with skip_covered, whose columns under its extent are all full have
    // nothing to visit: skipped without computing their rows. The region misses most rows
    // of its bounding box when it is a blob at one end of a long step (open at 1.5 degrees:
    // 66 % of its rows), and is covered over most of them late in a choice of forays.
    if (r % kBlockRows == 0 || r == r0) {
      const long last = std::min(r1, (r / kBlockRows + 1) * kBlockRows - 1);
      long e0 = 0, e1 = 0;
      if (extent_full(r, last, e0, e1,
                      [&](long c0, long c1) { return skip_covered && block_full(r / kBlockRows, c0, c1); })) {
        r = last;
        continue;
      }
      k0 = e0, k1 = e1;
    }
    if (r % kBandRows == 0 || r == r0) {
      const long last = std::min(r1, (r / kBandRows + 1) * kBandRows - 1);
      // A band full under its block's extent (a superset of its own) is skipped before its
      // own extent is worked out.
      if (skip_covered && band_full(r / kBandRows, k0, k1)) {
        r = last;
        continue;
      }
      long e0 = 0, e1 = 0;
      if (extent_full(r, last, e0, e1,
                      [&](long c0, long c1) { return skip_covered && band_full(r / kBandRows, c0, c1); })) {
        r = last;
        continue;
      }
      w0 = e0, w1 = e1;
    }
    // A row whose samples under those columns are all covered has nothing to count:
    // skipping it saves the analytic row interval.
    if (skip_covered && box_has_columns && row_covered(r, w0, w1)) continue;
    const double y = origin_.y() + (static_cast<double>(r) + 0.5) * spacing_;
    std::optional<std::pair<double, double>> span;
    if (skip_covered) {
      // The row's superset from two of the four stadia first: when its samples are all
      // covered, so are the row's, at half the cost (most rows that get this far).
      const auto wide = region.row_superset(y);
      long s0 = 0, s1 = 0;
      if (!wide || !columns(wide->first, wide->second, s0, s1) || row_covered(r, s0, s1)) continue;
      span = region.refine_row(y, *wide);
    } else {
      span = region.row(y);
    }
    if (!span) continue;
    long c0 = 0, c1 = 0;
    if (!columns(span->first, span->second, c0, c1)) continue;
    if (!fn(r, c0, c1)) return;
  }
}

std::size_t CoverageGrid::count_uncovered(const StepRegion& region, std::size_t enough) const {
  std::size_t count = 0;
  for_each_row(region, true, [&](long r, long c0, long c1) {
    count += uncovered_in_row(bits_.data() + r * words_per_row_, c0, c1);
    return count < enough;
  });
  return count;
}

CoverageGrid::SampleRows CoverageGrid::rows_of(const StepRegion& region) const {
  SampleRows out;
  long next = -1;  // the row after the last one written
  for_each_row(region, false, [&](long r, long c0, long c1) {
    if (next < 0) out.first_row = next = r;
    for (; next < r; ++next) {  // rows the region misses inside its extent
      out.c0.push_back(1);
      out.c1.push_back(0);
    }
    out.c0.push_back(static_cast<std::int32_t>(c0));
    out.c1.push_back(static_cast<std::int32_t>(c1));
    ++next;
    return true;
  });
  return out;
}

std::size_t CoverageGrid::count_uncovered(const SampleRows& rows, std::size_t enough) const {
  return uncovered_in_rows(bits_.data(), words_per_row_, rows, enough);
}

void CoverageGrid::mark(const SampleRows& rows) {
  covered_ += mark_rows(bits_.data(), words_per_row_, rows);
  // Then the full flags of the words touched, band by band.
  long band = -1, w_lo = 0, w_hi = -1;  // words touched in the current band
  const auto update_band = [&] {
    for (long w = w_lo; w <= w_hi; ++w) update_full(band, w);
  };
  for (std::size_t i = 0; i < rows.c0.size(); ++i) {
    const long c0 = rows.c0[i], c1 = rows.c1[i];
    if (c0 > c1) continue;
    const long r = rows.first_row + static_cast<long>(i);
    if (r / kBandRows != band) {
      if (band >= 0) update_band();
      band = r / kBandRows;
      w_lo = c0 / 64;
      w_hi = c1 / 64;
    } else {
      w_lo = std::min(w_lo, c0 / 64);
      w_hi = std::max(w_hi, c1 / 64);
    }
  }
  if (band >= 0) update_band();
}

void CoverageGrid::mark(const CoverageGrid& other) {
  if (!same_samples(other)) throw std::invalid_argument("CoverageGrid::mark: the grids sample different points");
  covered_ = 0;
  for (std::size_t i = 0; i < bits_.size(); ++i) {  // covered: set, and inside W here
    store(bits_[i], bits_[i] | (other.bits_[i] & ~other.outside_[i]));
    covered_ += static_cast<std::size_t>(std::popcount(bits_[i] & ~outside_[i]));
  }
  for (long b = 0; b * kBandRows < rows_; ++b)
    for (long w = 0; w < words_per_row_; ++w) update_full(b, w);
}

// The region's rows first, then marked as rows: one marking loop for both (the rows cost
// a few hundred bytes per region).
void CoverageGrid::mark(const StepRegion& region) { mark(rows_of(region)); }

}  // namespace surecover
