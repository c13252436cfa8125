// Purpose: greedy runs of nearly collinear vertices fitted by lines on their free side.
#include "io/wall_straightening.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

namespace surecover::io {
namespace {

// A run of vertices fitted by the line {x : n . x = c}: n points to free space (the left of
// the direction d), every vertex has n . v <= c and c - n . v is the width.
struct Fit {
  Vec2 d;      // unit direction along the ring
  Vec2 n;      // unit normal towards free space
  double c;    // offset of the line
  double width;
};

// The line along the chord from vertex `first` to vertex `last` (indices modulo the ring),
// moved onto the run's free-most vertex; nullopt when the run folds back along the chord
// (a vertex behind one before it by more than `slack`) or the chord is a point.
std::optional<Fit> fit(const Ring& ring, std::size_t first, std::size_t last, double slack) {
  const std::size_t n = ring.size();
  const Vec2 span = ring[last % n] - ring[first % n];
  if (span.norm() == 0.0) return std::nullopt;
  Fit f;
  f.d = span.normalized();
  f.n = left_normal(f.d);
  double lo = 1e300, hi = -1e300, furthest = -1e300;
  for (std::size_t k = first; k != last + 1; ++k) {
    const Vec2& v = ring[k % n];
    const double along = f.d.dot(v);
    if (along < furthest - slack) return std::nullopt;
    furthest = std::max(furthest, along);
    const double s = f.n.dot(v);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  f.c = hi;
  f.width = hi - lo;
  return f;
}

// Vertices looked ahead when growing a run (a staircase's chord direction settles only
// after a few steps).
constexpr std::size_t kLookAhead = 64;

std::optional<Vec2> crossing(const Fit& a, const Fit& b) {
  const double det = a.n.x() * b.n.y() - a.n.y() * b.n.x();
  if (std::abs(det) < 1e-12) return std::nullopt;
  return Vec2((a.c * b.n.y() - a.n.y() * b.c) / det, (a.n.x() * b.c - a.c * b.n.x()) / det);
}

Vec2 project(const Fit& f, const Vec2& v) { return v + (f.c - f.n.dot(v)) * f.n; }

}  // namespace

Ring straighten_ring(const Ring& ring, double tolerance) {
  const std::size_t n = ring.size();
  if (n < 5 || !(tolerance > 0.0)) return ring;
  // Start at the sharpest turn, which no run should straddle.
  std::size_t start = 0;
  double sharpest = -1.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = (ring[i] - ring[(i + n - 1) % n]).normalized();
    const Vec2 b = (ring[(i + 1) % n] - ring[i]).normalized();
    const double turn = std::acos(std::clamp(a.dot(b), -1.0, 1.0));
    if (turn > sharpest + 1e-12) {
      sharpest = turn;
      start = i;
    }
  }
  // Greedy runs: [first, last] as long as it fits (looking ahead past vertices that do not);
  // consecutive runs share their end vertex.
  std::vector<std::size_t> ends;  // run k spans [ends[k], ends[k + 1]] (offsets from start)
  std::vector<Fit> fits;
  std::size_t first = 0;
  while (first < n) {
    std::size_t last = first + 1;
    std::optional<Fit> best = fit(ring, start + first, start + last, tolerance);
    if (!best) return ring;
    std::size_t misses = 0;
    for (std::size_t j = last + 1; j <= n && misses < kLookAhead; ++j) {
      const std::optional<Fit> f = fit(ring, start + first, start + j, tolerance);
      if (f && f->width <= tolerance) {
        best = f;
        last = j;
        misses = 0;
      } else {
        ++misses;
      }
    }
    ends.push_back(first);
    fits.push_back(*best);
    first = last;
  }
  // A greedy run can stop short of a wall's end and its successor go on along the same
  // line: neighbours that fit one strip together are merged, so that a wall is one face.
  for (bool merged = true; merged && fits.size() > 3;) {
    merged = false;
    for (std::size_t k = 0; k + 1 < fits.size() && fits.size() > 3; ++k) {
      const std::size_t to = k + 2 < fits.size() ? ends[k + 2] : n;
      const std::optional<Fit> f = fit(ring, start + ends[k], start + to, tolerance);
      if (!f || f->width > tolerance) continue;
      fits[k] = *f;
      fits.erase(fits.begin() + static_cast<std::ptrdiff_t>(k) + 1);
      ends.erase(ends.begin() + static_cast<std::ptrdiff_t>(k) + 1);
      merged = true;
    }
  }
  if (fits.size() < 3 || fits.size() >= n) return ring;  // nothing to gain, or no ring left
  // Each line's end is where it meets the next (near the vertex they share), else both
  // projections of that vertex.
  Ring out;
  for (std::size_t k = 0; k < fits.size(); ++k) {
    const Fit& a = fits[k];
    const Fit& b = fits[(k + 1) % fits.size()];
    const Vec2 shared = ring[(start + (k + 1 < fits.size() ? ends[k + 1] : 0)) % n];
    const std::optional<Vec2> x = crossing(a, b);
    if (x && (*x - shared).norm() <= 2.0 * tolerance) {
      out.push_back(*x);
    } else {
      out.push_back(project(a, shared));
      out.push_back(project(b, shared));
    }
  }
  return out;
}

}  // namespace surecover::io
