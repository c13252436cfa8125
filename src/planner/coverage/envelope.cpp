// Purpose: the Theorem-2 envelope by a negative buffer of W.
#include "planner/coverage/envelope.h"

#include "planner/geometry/boost_geometry.h"

#include <boost/geometry/algorithms/buffer.hpp>
#include <boost/geometry/algorithms/difference.hpp>
#include <boost/geometry/strategies/strategies.hpp>
#include <boost/geometry/strategies/agnostic/buffer_distance_symmetric.hpp>
#include <boost/geometry/strategies/cartesian/buffer_end_round.hpp>
#include <boost/geometry/strategies/cartesian/buffer_join_round.hpp>
#include <boost/geometry/strategies/cartesian/buffer_point_circle.hpp>
#include <boost/geometry/strategies/cartesian/buffer_side_straight.hpp>

#include <cmath>

namespace surecover {

double envelope_reach(double rho, double theta_max) {
  return rho * (1.0 + 1.0 / std::sin(theta_max));
}

MultiPolygon coverage_envelope(const Environment& environment, double rho, double theta_max,
                               int points_per_circle) {
  namespace bg = boost::geometry;
  const bgx::Polygon w = bgx::to_boost(environment.polygon());
  const double reach = envelope_reach(rho, theta_max);
  bgx::MultiPolygon eroded;
  bg::buffer(w, eroded, bg::strategy::buffer::distance_symmetric<double>(-reach),
             bg::strategy::buffer::side_straight(),
             bg::strategy::buffer::join_round(static_cast<std::size_t>(points_per_circle)),
             bg::strategy::buffer::end_round(static_cast<std::size_t>(points_per_circle)),
             bg::strategy::buffer::point_circle(static_cast<std::size_t>(points_per_circle)));
  if (eroded.empty()) return MultiPolygon{environment.polygon()};  // every point is in reach
  bgx::MultiPolygon envelope;
  bg::difference(w, eroded, envelope);
  return bgx::from_boost(envelope);
}

}  // namespace surecover
