// Purpose: safe actions and the next possible-state segment (Section IV).
//
// Possible states are a segment [p, q] of one straight face of dC, with the convention of
// NOTES.md: rotating q - p counter-clockwise about p points into C (so p -> q runs along
// the face's direction). A known state is p == q.
#pragma once

#include "planner/cspace/ray_shooter.h"

#include <optional>

namespace surecover {

struct StateSegment {
  Vec2 p;
  Vec2 q;
  // Unit normal pointing into C at the segment (the face's inward normal, or for a known
  // state on an arc or at a vertex, any direction into C): actions must point to its side.
  Vec2 inward;
  int face = -1;  // face of dC holding the segment, or -1 (known state off every face)
};

struct Transition {
  Vec2 p;        // = ShootRay(q, u - theta_max)
  Vec2 q;        // = ShootRay(p, u + theta_max)
  int face = -1;  // the straight face of dC holding [p, q]
};

// The next possible-state segment when action u (radians) is safe from `from` with error
// bound theta_max (radians, in (0, pi/2)); nullopt when the action is unsafe:
//  - both extremal headings must point strictly into C from the segment,
//  - p' and q' must lie on one straight face (not an arc), other than from.face,
//  - the quadrilateral p, q', p', q must be convex and meet no other part of dC and
//    contain no vertex of C (checked against the quadrilateral shrunk by the cspace
//    tolerance, so touching at its own corners is allowed).
std::optional<Transition> next_possible_states(const RayShooter& rays, const StateSegment& from,
                                               double u, double theta_max);

// True when the convex polygon `corners` (counter-clockwise, 3 or 4 points) shrunk by
// `margin` metres meets no primitive of dC other than `skip_a` and `skip_b` faces. Throws
// std::invalid_argument for any other number of corners.
bool region_is_clear(const RayShooter& rays, const Vec2* corners, int count, double margin,
                     int skip_a, int skip_b);

}  // namespace surecover
