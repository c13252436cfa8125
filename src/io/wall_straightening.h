// Purpose: straight walls from traced cell staircases: each run of a ring's vertices that
// fits in a strip `tolerance` wide becomes one straight wall on the free side of the strip,
// so the walls get longer (the planner's nodes live on walls) and only free space is given
// up (never any added).
#pragma once

#include "planner/geometry/polygon.h"

namespace surecover::io {

// `ring` has free space on its left (an outer ring counter-clockwise, a hole clockwise),
// open. Runs of consecutive vertices are grown as long as all of them lie within
// `tolerance` of one line, on its right or on it (the line along the run's chord, moved to
// its free-most vertex); each run becomes that line, and neighbouring lines meet where they
// cross (or, where they cross farther than 2 x tolerance from the shared vertex, are joined
// there by a short wall through both projections of it). The result has free space on its
// left and lies within `tolerance` of the input; whether it gave up only free space (the
// usual case) the caller checks (simplify_inside keeps the ring only then). Rings of fewer
// than 5 vertices, and a non-positive tolerance, return the ring unchanged.
Ring straighten_ring(const Ring& ring, double tolerance);

}  // namespace surecover::io
