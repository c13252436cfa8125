// Purpose: the paper's router (Algorithm 1, COMPUTECOVERAGEEDGES): forays from each
// candidate start node, keeping the one whose plan covers most.
#pragma once

#include "planner/plan/route.h"

namespace surecover {

// With `all_pairs`, reachability is read from the Floyd-Warshall matrix (the paper's
// literal variant, O(n^3)); otherwise by breadth-first search. Both give the same route.
Route route_paper(const RouteInputs& in, bool all_pairs);

}  // namespace surecover
