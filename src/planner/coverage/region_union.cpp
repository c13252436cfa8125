// Purpose: union of many regions: a merge tree of Clipper (Vatti sweep) unions of eight
// neighbours on an integer grid; the paper's region-by-region variant with Boost.Geometry.
#include "planner/coverage/region_union.h"

#include "planner/geometry/boost_geometry.h"
#include "planner/geometry/clipper_paths.h"

#include <boost/geometry/algorithms/union.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <thread>

namespace surecover {
namespace {

using clipper::collect;
using clipper::IntegerFrame;
using clipper::to_path;

// Inputs per union of the merge tree. A constant, not a function of the thread count, so
// the tree (and with it every rounding) is the same whatever `threads` is. Clipper's sweep
// costs about (vertices x active edges), so small groups of neighbours are cheapest.
constexpr std::size_t kFanIn = 8;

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

struct Extent {
  Vec2 lo{INFINITY, INFINITY};
  Vec2 hi{-INFINITY, -INFINITY};
  void add(const Vec2& v) { lo = lo.cwiseMin(v); hi = hi.cwiseMax(v); }
  bool empty() const { return !(lo.x() <= hi.x()); }
};

Extent extent_of(const MultiPolygon& m) {
  Extent e;
  for (const Polygon& p : m)
    for (const Vec2& v : p.outer) e.add(v);
  return e;
}

// Indices of the regions with an outer vertex, in Z order of their bounding-box centres
// (ties by index): neighbours then fall into one block, so the blocks' unions stay small.
std::vector<std::size_t> spatial_order(const std::vector<MultiPolygon>& regions, Extent& all) {
  std::vector<std::size_t> order;
  std::vector<Vec2> centre(regions.size());
  Extent centres;
  for (std::size_t i = 0; i < regions.size(); ++i) {
    const Extent e = extent_of(regions[i]);
    if (e.empty()) continue;
    all.add(e.lo);
    all.add(e.hi);
    centre[i] = 0.5 * (e.lo + e.hi);
    centres.add(centre[i]);
    order.push_back(i);
  }
  if (order.empty()) return order;
  const double size = std::max({centres.hi.x() - centres.lo.x(), centres.hi.y() - centres.lo.y(), 1e-9});
  std::vector<std::uint32_t> key(regions.size(), 0);
  for (const std::size_t i : order) {
    const auto cell = [&](double v, double l) {
      return static_cast<std::uint32_t>(std::clamp((v - l) / size * 65535.0, 0.0, 65535.0));
    };
    key[i] = interleave(cell(centre[i].x(), centres.lo.x()), cell(centre[i].y(), centres.lo.y()));
  }
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return key[a] != key[b] ? key[a] < key[b] : a < b;
  });
  return order;
}

}  // namespace

MultiPolygon union_all(const std::vector<MultiPolygon>& regions, int threads) {
  Extent all;
  const std::vector<std::size_t> order = spatial_order(regions, all);
  if (order.empty()) return {};
  const IntegerFrame frame = clipper::frame_for(all.lo, all.hi);

  // Leaves: each region's rings as integer paths, in Z order.
  std::vector<ClipperLib::Paths> level(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    for (const Polygon& p : regions[order[k]]) {
      level[k].push_back(to_path(p.outer, false, frame));
      for (const Ring& h : p.holes) level[k].push_back(to_path(h, true, frame));
    }
  }
  // Merge tree: groups of kFanIn neighbours per level, groups merged concurrently. A
  // union's outer rings come out counter-clockwise and its holes clockwise, so it feeds
  // the next level's non-zero union as it is.
  while (level.size() > kFanIn) {
    const std::size_t groups = (level.size() + kFanIn - 1) / kFanIn;
    std::vector<ClipperLib::Paths> next(groups);
    std::atomic<std::size_t> counter{0};
    const auto work = [&] {
      for (std::size_t g = counter++; g < groups; g = counter++) {
        ClipperLib::Clipper clipper;
        const std::size_t end = std::min(level.size(), (g + 1) * kFanIn);
        for (std::size_t k = g * kFanIn; k < end; ++k) clipper.AddPaths(level[k], ClipperLib::ptSubject, true);
        clipper.Execute(ClipperLib::ctUnion, next[g], ClipperLib::pftNonZero, ClipperLib::pftNonZero);
      }
    };
    const int workers = std::max(1, std::min<int>(threads, static_cast<int>(groups)));
    std::vector<std::thread> pool;
    for (int t = 1; t < workers; ++t) pool.emplace_back(work);
    work();
    for (auto& t : pool) t.join();
    level = std::move(next);
  }
  // Root: the last group, into a tree of outer rings and holes (strictly simple only when
  // a ring of the plain result visits a point twice: valid for Clipper, not for Boost).
  ClipperLib::PolyTree tree;
  clipper::execute_valid(ClipperLib::ctUnion, [&](ClipperLib::Clipper& c) {
    for (const ClipperLib::Paths& paths : level) c.AddPaths(paths, ClipperLib::ptSubject, true);
  }, tree);
  MultiPolygon out;
  collect(tree, frame, out);
  return out;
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
