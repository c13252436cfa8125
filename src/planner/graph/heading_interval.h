// Purpose: the interval of actions u that land a step from [p, q] inside a target segment,
// found analytically (before any ray is shot).
#pragma once

#include "planner/geometry/vec2.h"

#include <optional>

namespace surecover {

// A closed interval of angles [low, low + width], radians, width >= 0.
struct AngleInterval {
  double low = 0.0;
  double width = 0.0;
  double middle() const { return low + 0.5 * width; }
};

// Directions from x to the points of segment [a, b] when x is strictly on the left of
// a -> b (so the direction turns counter-clockwise from a to b); nullopt otherwise.
std::optional<AngleInterval> directions_to(const Vec2& x, const Vec2& a, const Vec2& b);

// Intersection of two angle intervals (each of width < pi); nullopt when disjoint.
std::optional<AngleInterval> intersect(const AngleInterval& i, const AngleInterval& j);

// The actions u for which both extremal rays (q at u - theta_max, p at u + theta_max)
// point into the target segment [a, b], ignoring obstacles, intersected with the actions
// whose extremal headings point into C from a face whose inward normal has angle
// `inward_angle` (radians), with `margin` radians to spare on each side. nullopt when empty.
std::optional<AngleInterval> landing_actions(const Vec2& p, const Vec2& q, const Vec2& a,
                                             const Vec2& b, double inward_angle, double theta_max,
                                             double margin);

}  // namespace surecover
