// Purpose: pairwise merge-tree union with Boost.Geometry.
#include "planner/coverage/region_union.h"

#include "planner/coverage/union_tree.h"

#include <boost/geometry/algorithms/union.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <thread>

namespace surecover {
namespace {

// Twice the signed area of triangle a, b, c: > 0 when c is left of a -> b.
double side(const bgx::Point& a, const bgx::Point& b, const bgx::Point& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

// A closed counter-clockwise ring with no reflex vertex.
bool is_convex(const bgx::Ring& r) {
  const std::size_t n = r.size() - 1;  // closed: the first point repeats
  if (r.size() < 4) return false;
  for (std::size_t i = 0; i < n; ++i)
    if (side(r[i], r[(i + 1) % n], r[(i + 2) % n]) < 0.0) return false;
  return true;
}

// Every vertex of `inner` on the inner side of (or on) every side of the convex `outer`.
bool inside_convex(const bgx::Ring& inner, const bgx::Ring& outer) {
  for (std::size_t i = 0; i + 1 < outer.size(); ++i)
    for (const bgx::Point& v : inner)
      if (side(outer[i], outer[i + 1], v) < 0.0) return false;
  return true;
}

bgx::Box box_of(const bgx::MultiPolygon& m) {
  bgx::Box b(bgx::Point(INFINITY, INFINITY), bgx::Point(-INFINITY, -INFINITY));
  for (const bgx::Polygon& p : m)
    for (const bgx::Point& v : p.outer()) {
      b.min_corner() = bgx::Point(std::min(b.min_corner().x(), v.x()), std::min(b.min_corner().y(), v.y()));
      b.max_corner() = bgx::Point(std::max(b.max_corner().x(), v.x()), std::max(b.max_corner().y(), v.y()));
    }
  return b;
}

bool boxes_apart(const bgx::Box& a, const bgx::Box& b) {
  return a.max_corner().x() < b.min_corner().x() || b.max_corner().x() < a.min_corner().x() ||
         a.max_corner().y() < b.min_corner().y() || b.max_corner().y() < a.min_corner().y();
}

// a u b, with two shortcuts that skip the general overlay (most merges of the tree's lowest
// levels): strictly apart boxes (the union is both lists), and one convex polygon inside
// another (the union is the container; a vertex of the inner one rounded just outside can
// only make the result smaller, never larger).
void merge_pair(const bgx::MultiPolygon& a, const bgx::MultiPolygon& b, bgx::MultiPolygon& out) {
  if (a.empty() || b.empty()) {
    out = a.empty() ? b : a;
    return;
  }
  if (boxes_apart(box_of(a), box_of(b))) {
    out = a;
    out.insert(out.end(), b.begin(), b.end());
    return;
  }
  if (a.size() == 1 && b.size() == 1 && a[0].inners().empty() && b[0].inners().empty()) {
    const bgx::Ring& ra = a[0].outer();
    const bgx::Ring& rb = b[0].outer();
    if (is_convex(rb) && inside_convex(ra, rb)) {
      out = b;
      return;
    }
    if (is_convex(ra) && inside_convex(rb, ra)) {
      out = a;
      return;
    }
  }
  boost::geometry::union_(a, b, out);
}

}  // namespace

namespace detail {

bgx::MultiPolygon union_tree(std::vector<bgx::MultiPolygon> level, int threads) {
  if (level.empty()) return {};
  while (level.size() > 1) {
    std::vector<bgx::MultiPolygon> next((level.size() + 1) / 2);
    const auto merge = [&](std::size_t k) {
      if (2 * k + 1 < level.size()) merge_pair(level[2 * k], level[2 * k + 1], next[k]);
      else next[k] = std::move(level[2 * k]);
    };
    const std::size_t pairs = next.size();
    const int workers = std::max(1, std::min<int>(threads, static_cast<int>(pairs / 4)));
    if (workers <= 1) {
      for (std::size_t k = 0; k < pairs; ++k) merge(k);
    } else {
      std::vector<std::thread> pool;
      for (int w = 0; w < workers; ++w)
        pool.emplace_back([&, w] {
          for (std::size_t k = static_cast<std::size_t>(w); k < pairs; k += static_cast<std::size_t>(workers)) merge(k);
        });
      for (auto& t : pool) t.join();
    }
    level = std::move(next);
  }
  return std::move(level.front());
}

}  // namespace detail

namespace {

// Interleaves the low 16 bits of x and y (Morton / Z order).
std::uint32_t interleave(std::uint32_t x, std::uint32_t y) {
  const auto spread = [](std::uint32_t v) {
    v &= 0xFFFF;
    v = (v | (v << 8)) & 0x00FF00FF;
    v = (v | (v << 4)) & 0x0F0F0F0F;
    v = (v | (v << 2)) & 0x33333333;
    v = (v | (v << 1)) & 0x55555555;
    return v;
  };
  return spread(x) | (spread(y) << 1);
}

// Indices of the non-empty regions in Z order of their bounding-box centres (ties by
// index): neighbours in the merge tree then overlap, so its intermediate unions stay small.
std::vector<std::size_t> spatial_order(const std::vector<MultiPolygon>& regions) {
  std::vector<std::size_t> order;
  std::vector<Vec2> centre(regions.size());
  Vec2 lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
  for (std::size_t i = 0; i < regions.size(); ++i) {
    if (regions[i].empty()) continue;
    Vec2 rlo(INFINITY, INFINITY), rhi(-INFINITY, -INFINITY);
    for (const Polygon& p : regions[i])
      for (const Vec2& v : p.outer) { rlo = rlo.cwiseMin(v); rhi = rhi.cwiseMax(v); }
    if (!(rlo.x() <= rhi.x())) continue;  // no outer vertex: nothing to merge
    centre[i] = 0.5 * (rlo + rhi);
    lo = lo.cwiseMin(centre[i]);
    hi = hi.cwiseMax(centre[i]);
    order.push_back(i);
  }
  if (order.empty()) return order;
  const double extent = std::max({hi.x() - lo.x(), hi.y() - lo.y(), 1e-9});
  std::vector<std::uint32_t> key(regions.size(), 0);
  for (const std::size_t i : order) {
    const auto cell = [&](double v, double l) {
      return static_cast<std::uint32_t>(std::clamp((v - l) / extent * 65535.0, 0.0, 65535.0));
    };
    key[i] = interleave(cell(centre[i].x(), lo.x()), cell(centre[i].y(), lo.y()));
  }
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return key[a] != key[b] ? key[a] < key[b] : a < b;
  });
  return order;
}

}  // namespace

MultiPolygon union_all(const std::vector<MultiPolygon>& regions, int threads) {
  std::vector<bgx::MultiPolygon> level;
  level.reserve(regions.size());
  for (const std::size_t i : spatial_order(regions)) level.push_back(bgx::to_boost(regions[i]));
  return bgx::from_boost(detail::union_tree(std::move(level), threads));
}

MultiPolygon union_accumulated(const std::vector<MultiPolygon>& regions) {
  bgx::MultiPolygon accumulated;
  for (const MultiPolygon& r : regions) {
    if (r.empty()) continue;
    bgx::MultiPolygon merged;
    boost::geometry::union_(accumulated, bgx::to_boost(r), merged);
    accumulated = std::move(merged);
  }
  return bgx::from_boost(accumulated);
}

}  // namespace surecover
