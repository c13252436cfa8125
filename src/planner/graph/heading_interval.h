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
// Made once per source and asked for many targets: pairs whose two cones are apart by
// more than about 1e-9 radians are turned down with cross products alone, before any atan2;
// every answer is landing_actions' below, to the bit.
class LandingActions {
 public:
  LandingActions(double inward_angle, double theta_max, double margin);
  std::optional<AngleInterval> operator()(const Vec2& p, const Vec2& q, const Vec2& a, const Vec2& b) const;

 private:
  double inward_angle_, theta_max_, margin_;
  double cos_2theta_, sin_2theta_;  // the rotation by -2 theta_max that brings p's cone to q's
};

// The same interval for one target, by its definition: the directions from q to [a, b]
// turned by +theta_max, those from p turned by -theta_max, intersected, then intersected
// with the headings into C.
std::optional<AngleInterval> landing_actions(const Vec2& p, const Vec2& q, const Vec2& a,
                                             const Vec2& b, double inward_angle, double theta_max,
                                             double margin);

}  // namespace surecover
