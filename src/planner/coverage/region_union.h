// Purpose: union of many regions by a merge tree (NOTES.md: 30x faster than accumulating
// one polygon at a time), and the paper's accumulated union.
#pragma once

#include "planner/geometry/polygon.h"

#include <vector>

namespace surecover {

// Union of all `regions` (any ring orientation; outer rings counter-clockwise, holes
// clockwise in the result, valid for Boost.Geometry): sorted in Z order of their
// bounding-box centres (ties by index, so the order depends only on the input), then
// merged eight at a time, level by level, by Clipper on integer coordinates of about
// 1e-15 of the regions' extent (the only rounding). `threads` > 1 merges the groups of a
// level concurrently; the result does not depend on it.
MultiPolygon union_all(const std::vector<MultiPolygon>& regions, int threads = 1);

// The paper's literal variant: one union grown region by region, in input order, with
// Boost.Geometry.
MultiPolygon union_accumulated(const std::vector<MultiPolygon>& regions);

}  // namespace surecover
