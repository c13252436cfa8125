// Purpose: the 2-D vector type of the planner and the few exact helpers built on it.
// Units: metres for positions, radians for angles (degrees only at the I/O boundary).
#pragma once

#include <Eigen/Core>

#include <cmath>

namespace surecover {

using Vec2 = Eigen::Vector2d;

// z-component of a x b: > 0 when b is counter-clockwise from a.
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Unit vector at `angle` radians counter-clockwise from +x.
inline Vec2 direction(double angle) { return {std::cos(angle), std::sin(angle)}; }

// Left normal of a (a rotated by +90 degrees), not normalised.
inline Vec2 left_normal(const Vec2& a) { return {-a.y(), a.x()}; }

// Angle of a in (-pi, pi].
inline double angle_of(const Vec2& a) { return std::atan2(a.y(), a.x()); }

// Wraps an angle to (-pi, pi].
double wrap_angle(double a);

// Distance from point x to the closed segment [a, b].
double distance_to_segment(const Vec2& x, const Vec2& a, const Vec2& b);

}  // namespace surecover
