// Purpose: Theorem 2, the envelope of points any plan could possibly certainly cover.
#pragma once

#include "planner/geometry/environment.h"

namespace surecover {

// Distance from dW beyond which no plan can certainly cover a point:
// rho * (1 + 1 / sin(theta_max)) (NOTES.md derives it; the paper's text is garbled).
double envelope_reach(double rho, double theta_max);

// The points of W within envelope_reach of dW: W minus its erosion by that distance.
// The erosion's round joins use `points_per_circle` vertices per circle.
MultiPolygon coverage_envelope(const Environment& environment, double rho, double theta_max,
                               int points_per_circle);

}  // namespace surecover
