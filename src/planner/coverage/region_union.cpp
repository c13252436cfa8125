// Purpose: pairwise merge-tree union with Boost.Geometry.
#include "planner/coverage/region_union.h"

#include "planner/coverage/union_tree.h"

#include <boost/geometry/algorithms/union.hpp>

#include <algorithm>
#include <thread>

namespace surecover {
namespace detail {

bgx::MultiPolygon union_tree(std::vector<bgx::MultiPolygon> level, int threads) {
  if (level.empty()) return {};
  while (level.size() > 1) {
    std::vector<bgx::MultiPolygon> next((level.size() + 1) / 2);
    const auto merge = [&](std::size_t k) {
      if (2 * k + 1 < level.size()) boost::geometry::union_(level[2 * k], level[2 * k + 1], next[k]);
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

MultiPolygon union_all(const std::vector<MultiPolygon>& regions, int threads) {
  std::vector<bgx::MultiPolygon> level;
  level.reserve(regions.size());
  for (const MultiPolygon& r : regions)
    if (!r.empty()) level.push_back(bgx::to_boost(r));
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
