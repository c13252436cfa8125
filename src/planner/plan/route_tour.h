// Purpose: the tour router (RouterKind::kTour): one walk from the start through a chain of
// strongly connected components of the graph, crossing a chosen set of edges in each,
// ordered as a directed rural postman tour; the robot never returns to the start.
//
// 1. Chain: the components form a DAG (an edge between two components is one-way); the
//    chain from the start's component (of the nodes holding a given start, the one where
//    the best chain begins) is a longest path in it weighted by each component's coverable
//    area and by what each one-way edge covers beyond every component's area (leaving the
//    start's component when that covers more); when nothing a given start reaches has any
//    area, by the one-way edges' own regions.
// 2. Choice: the edges of the chain's components, in order of estimated new area per
//    metre, are taken when they add coverage (the coverage grid, as Algorithm 1 asks), then
//    dropped again, least useful first, while the coverage given up stays within the
//    tolerance (reverse delete on per-sample counts).
// 3. Order: in each component, a min-cost flow (LEMON's network simplex) over every edge
//    balances the chosen edges' degrees with the cheapest deadheading, pieces left apart
//    are joined by shortest paths (LEMON's Dijkstra), and an Euler path of the
//    result that crosses the chosen edges in the order chosen where it is free to is
//    the walk. With a coverage target, a second reverse delete drops chosen
//    edges the deadheads covered and the walk is made again (without one, that lost more
//    than the tolerance: the new walk has other deadheads).
// Budgets: a coverage target stops the choice once reached; a maximum length keeps the
// most useful chosen edges whose tour fits, then cuts the walk at the budget.
#pragma once

#include "planner/plan/route.h"

namespace surecover {

Route route_tour(const RouteInputs& in, const RouteSettings& settings);

}  // namespace surecover
