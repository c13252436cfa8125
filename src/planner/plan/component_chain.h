// Purpose: the chain of the tour: the strongly connected components of the route graph the
// walk goes through, and the one-way edges from each to the next (a longest path in the
// DAG of components, weighted by coverable area).
#pragma once

#include "planner/plan/route.h"
#include "planner/plan/route_graph.h"

#include <cstddef>
#include <vector>

namespace surecover {

// The components the walk goes through and the one-way arcs between them.
struct Chain {
  std::vector<int> components;
  std::vector<std::size_t> transitions;  // route-graph arcs: from components[k] to components[k + 1]
};

// Longest path in the DAG of components from the best of `starts` (or from the best
// component when `starts` is empty), weighted by each component's coverable area (the
// union of its edges' regions on a coarse grid; overlaps between components are not
// subtracted) and by what its one-way edges cover that no component does. When no
// component a given start reaches has any, by the one-way edges' own regions: crossing
// them covers too, and at a cramped start at a large error (every component reached a
// single node) they are all a plan has. `representative`: per edge, whether it counts for a
// component's area (coverage_candidates).
Chain choose_chain(const RouteInputs& in, const RouteGraph& route, const ComponentLists& lists,
                   const std::vector<char>& representative, const std::vector<int>& starts);

}  // namespace surecover
