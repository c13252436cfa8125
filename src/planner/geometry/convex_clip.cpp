// Purpose: Sutherland-Hodgman clipping of a convex ring by the half-planes of another.
#include "planner/geometry/convex_clip.h"

#include <algorithm>
#include <cstddef>

namespace surecover {
namespace {

// Keeps the part of `in` with cross(e, x - a) >= 0, into `out`; false (and `out`
// untouched) when every vertex is kept, so the ring is unchanged.
bool clip_half_plane(const Ring& in, const Vec2& a, const Vec2& e, Ring& out) {
  const std::size_t n = in.size();
  if (std::all_of(in.begin(), in.end(), [&](const Vec2& x) { return cross(e, x - a) >= 0.0; })) return false;
  out.clear();
  double s_prev = cross(e, in[n - 1] - a);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& prev = in[i == 0 ? n - 1 : i - 1];
    const Vec2& cur = in[i];
    const double s = cross(e, cur - a);
    if ((s_prev >= 0.0) != (s >= 0.0)) {  // the side prev -> cur crosses the line
      const double t = s_prev / (s_prev - s);
      out.push_back(prev + t * (cur - prev));
    }
    if (s >= 0.0) out.push_back(cur);
    s_prev = s;
  }
  return true;
}

}  // namespace

Ring clip_convex(const Ring& subject, const Ring& clip, double merge) {
  Ring current = subject;
  Ring next;
  current.reserve(subject.size() + clip.size());
  next.reserve(subject.size() + clip.size());
  const std::size_t m = clip.size();
  // Bounding box of the current ring: a side whose half-plane holds all four corners keeps
  // every vertex (the same ring), so it is skipped in O(1). Most sides of a stadium's caps
  // are far from the other stadia's overlap.
  const auto box_of = [](const Ring& ring, Vec2& lo, Vec2& hi) {
    lo = hi = ring.front();
    for (const Vec2& v : ring) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  };
  Vec2 lo, hi;
  if (!current.empty()) box_of(current, lo, hi);
  int cuts = 0;
  for (std::size_t k = 0; k < m && current.size() >= 3; ++k) {
    const Vec2& a = clip[k];
    const Vec2 e = clip[(k + 1) % m] - a;
    if (e.norm() <= merge) continue;
    if (cross(e, Vec2(lo.x(), lo.y()) - a) >= 0.0 &&
        cross(e, Vec2(hi.x(), lo.y()) - a) >= 0.0 && cross(e, Vec2(lo.x(), hi.y()) - a) >= 0.0 &&
        cross(e, Vec2(hi.x(), hi.y()) - a) >= 0.0)
      continue;
    if (!clip_half_plane(current, a, e, next)) continue;
    current.swap(next);
    // The box only shrinks: an old, larger one still proves a side keeps everything, so it
    // is refreshed every few cuts rather than after each.
    if (++cuts % 8 == 0 && !current.empty()) box_of(current, lo, hi);
  }
  // Drop vertices that repeat their predecessor (a vertex on a clip line appears twice).
  Ring out;
  out.reserve(current.size());
  for (const Vec2& v : current)
    if (out.empty() || (v - out.back()).norm() > merge) out.push_back(v);
  while (out.size() >= 2 && (out.front() - out.back()).norm() <= merge) out.pop_back();
  if (out.size() < 3 || !(signed_area(out) > 0.0)) return {};
  return out;
}

}  // namespace surecover
