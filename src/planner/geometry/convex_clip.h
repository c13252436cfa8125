// Purpose: intersection of convex polygons by half-plane clipping (Sutherland-Hodgman),
// without Boost.Geometry's general overlay: the fast path for Theorem-1 regions.
#pragma once

#include "planner/geometry/polygon.h"

namespace surecover {

// Intersection of the convex counter-clockwise open ring `subject` with the convex
// counter-clockwise open ring `clip`: the part of `subject` on the left of (or on) every
// directed side of `clip`. Each new vertex is the exact intersection of a subject side with
// a clip side's line, rounded once (the same rounding as any overlay); vertices closer than
// `merge` metres to their predecessor are dropped. Returns an empty ring when fewer than
// three vertices or no positive area remain. Sides of `clip` shorter than `merge` are
// ignored (they bound nothing).
Ring clip_convex(const Ring& subject, const Ring& clip, double merge = 1e-12);

}  // namespace surecover
