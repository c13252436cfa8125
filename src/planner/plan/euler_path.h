// Purpose: an Euler path that crosses the most useful arcs as early as it can. Every Euler
// path of a multigraph has the same arcs, so the same length; only their order differs,
// and with it how soon a walk covers what it covers (length_to_90). LEMON's Euler iterator
// gives one order and no say in it; this one follows a rank.
#pragma once

#include <vector>

namespace surecover {

struct RankedArc {
  int tail = 0;
  int head = 0;
  long long rank = 0;  // lower: wanted earlier
};

// A path from `start` to `end` over nodes 0 .. nodes-1 using every arc once, as indices
// into `arcs` in walking order; empty when there is none (a node whose out-degree minus
// in-degree is not +1 at `start`, -1 at `end` and 0 elsewhere, all 0 when start == end; or
// arcs `end` cannot be reached from).
//
// At each node the path leaves by the arc of lowest rank left, except that each node's last
// exit is kept for last: the last exits form a tree into `end` (BEST theorem), chosen among
// the arcs of highest rank, so that the walk can never strand arcs it has not crossed.
// Ties: the lower index first. O(arcs log arcs).
std::vector<int> ranked_euler_path(int nodes, const std::vector<RankedArc>& arcs, int start, int end);

}  // namespace surecover
