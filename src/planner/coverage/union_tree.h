// Purpose: private merge-tree union on Boost.Geometry models, shared by region_union.cpp
// and coverage_tracker.cpp. Include only from .cpp files.
#pragma once

#include "planner/geometry/boost_geometry.h"

#include <vector>

namespace surecover::detail {

// Pairwise union of `level`, level by level; `threads` > 1 merges pairs concurrently.
bgx::MultiPolygon union_tree(std::vector<bgx::MultiPolygon> level, int threads);

}  // namespace surecover::detail
