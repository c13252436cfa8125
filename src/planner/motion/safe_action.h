// Purpose: safe actions and the next possible-state segment (Section IV).
//
// Possible states are a segment [p, q] of one straight face of dC, with the convention of
// NOTES.md: rotating q - p counter-clockwise about p points into C (so p -> q runs along
// the face's direction). A known state is p == q.
#pragma once

#include "planner/cspace/ray_shooter.h"

#include <cstddef>
#include <optional>
#include <vector>

namespace surecover {

//
// Possible states may also be a sub-arc of an arc of dC (the robot touching a convex corner
// of W): p and q are then its end points, in the arc's traversal order (C on the left as
// for faces), and the states are the arc's points between them, not the chord.
struct StateSegment {
  Vec2 p;
  Vec2 q;
  // Unit normal pointing into C at the segment (the face's inward normal, the radial
  // direction at a sub-arc's middle, or for a known state at a vertex any direction into
  // C): actions must point to its side.
  Vec2 inward;
  // Primitive of dC holding the states (ConfigurationSpace::primitive_id: a face, or an
  // arc after the faces), or -1 (a known state off every primitive).
  int face = -1;
};

struct Transition {
  Vec2 p;        // = ShootRay(q, u - theta_max)
  Vec2 q;        // = ShootRay(p, u + theta_max)
  int face = -1;  // primitive id of the face or arc holding [p, q]
};

// The next possible-state segment when action u (radians) is safe from `from` with error
// bound theta_max (radians, in (0, pi/2)); nullopt when the action is unsafe:
//  - both extremal headings must point strictly into C from the segment (from a sub-arc:
//    away from the arc's centre at both of its ends),
//  - p' and q' must lie on one primitive other than from.face: a face, or an arc whose
//    sub-arc p' -> q' faces both extremal headings (every ray enters the circle there),
//  - the quadrilateral p, q', p', q must be convex and meet no other part of dC and
//    contain no vertex of C (checked against the quadrilateral shrunk by the cspace
//    tolerance, so touching at its own corners is allowed). A source or target sub-arc
//    bulges into the quadrilateral; no other primitive of dC can lie inside its circle.
//
// Why the extremal rays bound the image on an arc as on a face: for a fixed heading, the
// ray's offset from the circle's centre moves monotonically with the start point (also
// along a source sub-arc that faces away from the heading), and for a fixed start it moves
// monotonically with the heading, so each ray crosses the chord p' q' between the extremal
// ones and, coming from the quadrilateral, crosses the sub-arc first.
std::optional<Transition> next_possible_states(const RayShooter& rays, const StateSegment& from,
                                               double u, double theta_max);

// The safe actions from one source segment, asked one heading at a time: the same answers
// as next_possible_states, to the bit, with fewer rays (a landing within a millionth of a
// primitive's length of its ends is shot: a shot may report the primitive meeting it there).
// Two known safe actions u1 < u2 landing on one face or arc g of dC with u2 - u1 <
// 2 theta_max bracket every heading u between them: each execution of u (a start in the
// segment, a heading in [u - theta_max, u + theta_max]) is an execution of u1 or of u2, so
// it is safe and lands on g, between where the extremal rays meet g (on an arc too: the
// hits move monotonically with the start and the heading, next_possible_states above).
// Then no ray is shot and no region tested. Ask the headings of a fan in an
// order that brackets most of them (every third first, then those between). Not thread-safe.
class SafeActionsFrom {
 public:
  SafeActionsFrom(const RayShooter& rays, const StateSegment& from, double theta_max);
  // As next_possible_states(rays, from, u, theta_max); u in radians.
  std::optional<Transition> operator()(double u);
  // Forgets the safe actions known so far (the next ones bracket only among themselves):
  // for headings grouped by target face, whose groups rarely bracket each other.
  void forget() { known_.clear(); }
  std::size_t tested() const { return tested_; }        // answered by next_possible_states
  std::size_t bracketed() const { return bracketed_; }  // answered without a ray

 private:
  struct Known {
    int face;    // the primitive landed on (a face or an arc)
    double rel;  // heading relative to from.inward, radians in (-pi/2, pi/2)
  };
  const RayShooter* rays_;
  StateSegment from_;
  double theta_max_;
  double base_;               // angle of from.inward
  std::vector<Known> known_;  // safe actions, by rel
  std::size_t tested_ = 0;
  std::size_t bracketed_ = 0;
};

// True when the convex polygon `corners` (counter-clockwise, 3 or 4 points) shrunk by
// `margin` metres meets no primitive of dC other than the primitives `skip_a` and `skip_b`
// (ids as ConfigurationSpace::primitive_id). Throws
// std::invalid_argument for any other number of corners.
bool region_is_clear(const RayShooter& rays, const Vec2* corners, int count, double margin,
                     int skip_a, int skip_b);

}  // namespace surecover
