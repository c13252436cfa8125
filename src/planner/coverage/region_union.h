// Purpose: union of many regions by a pairwise merge tree (NOTES.md: 30x faster than
// accumulating one polygon at a time).
#pragma once

#include "planner/geometry/polygon.h"

#include <vector>

namespace surecover {

// Union of all `regions`: sorted in Z order of their bounding-box centres (ties by index,
// so the order depends only on the input), then merged pairwise level by level.
// `threads` > 1 merges independent pairs of a level concurrently; the result does not
// depend on it.
MultiPolygon union_all(const std::vector<MultiPolygon>& regions, int threads = 1);

// The paper's literal variant: one union grown region by region, in input order.
MultiPolygon union_accumulated(const std::vector<MultiPolygon>& regions);

}  // namespace surecover
