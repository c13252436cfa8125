// Purpose: union of many regions by a pairwise merge tree (NOTES.md: 30x faster than
// accumulating one polygon at a time).
#pragma once

#include "planner/geometry/polygon.h"

#include <vector>

namespace surecover {

// Union of all `regions`, merged pairwise level by level (deterministic for a given
// input order). `threads` > 1 merges independent pairs of a level concurrently.
MultiPolygon union_all(const std::vector<MultiPolygon>& regions, int threads = 1);

// The paper's literal variant: one union grown region by region, in input order.
MultiPolygon union_accumulated(const std::vector<MultiPolygon>& regions);

}  // namespace surecover
