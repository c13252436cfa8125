// Purpose: exact continuous collision of a translating disk against every raw edge and vertex of W.
#include "sim/disk_simulator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace surecover::sim {
namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();

// A heading whose cosine toward a wall's normal is below this counts as sliding along the
// wall, not into it. Headings carry rounding errors of about 1e-16; a disk sliding at this
// angle sinks at most 1e-12 m into the wall per metre travelled.
constexpr double kParallelCosine = 1e-12;

// A ray passing a vertex at distance radius - depth with depth <= kGrazeRelative * (world
// scale) only grazes it and does not stop; this absorbs the rounding of a centre that slides
// along a wall past the wall's end vertex.
constexpr double kGrazeRelative = 1e-9;

// Largest extent of W's bounding box, at least the radius and at least 1 (metres): the
// scale of the absolute graze tolerance.
double world_scale(const World& world, double radius) {
  double min_x = kNever, min_y = kNever, max_x = -kNever, max_y = -kNever;
  for (const auto& ring : world.rings) {
    for (const Point& v : ring) {
      min_x = std::min(min_x, v.x);
      min_y = std::min(min_y, v.y);
      max_x = std::max(max_x, v.x);
      max_y = std::max(max_y, v.y);
    }
  }
  double scale = std::max(1.0, radius);
  if (min_x <= max_x) scale = std::max({scale, max_x - min_x, max_y - min_y});
  return scale;
}

// Earliest t >= 0 at which the centre c0 + t*d (|d| = 1) enters the closed disk of radius r
// about vertex v while approaching it; kNever if it never does or only grazes it (passes at
// a distance within graze_tolerance of r). A centre already touching (or, by rounding,
// slightly inside) and approaching gives t = 0.
double enter_vertex_disk(Point c0, Point d, Point v, double r, double graze_tolerance) {
  const double wx = c0.x - v.x;
  const double wy = c0.y - v.y;
  const double approach = wx * d.x + wy * d.y;  // d|w|^2/dt / 2 at t = 0; < 0 when approaching
  if (!(approach < 0.0)) return kNever;
  const double miss = std::abs(d.x * wy - d.y * wx);  // distance from v to the centre's line
  if (r - miss <= graze_tolerance) return kNever;
  const double dist = std::sqrt(wx * wx + wy * wy);
  if (dist <= r) return 0.0;
  // Smaller root of t^2 + 2*approach*t + (dist^2 - r^2) = 0, in the cancellation-free form.
  const double half_chord = std::sqrt((r - miss) * (r + miss));
  return (dist - r) * (dist + r) / (-approach + half_chord);
}

// Earliest t >= 0 at which the centre c0 + t*d (|d| = 1) enters the flat part of the capsule
// of radius r around segment ab, i.e. crosses a line offset by r from ab at a foot point
// within [a, b] while moving towards ab; kNever otherwise (the rounded ends belong to
// enter_vertex_disk). A centre already within r of the flat part and moving in gives t = 0.
double enter_edge_side(Point c0, Point d, Point a, Point b, double r) {
  const double ex = b.x - a.x;
  const double ey = b.y - a.y;
  const double length_sq = ex * ex + ey * ey;
  if (length_sq == 0.0) return kNever;
  const double length = std::sqrt(length_sq);
  const double rx = c0.x - a.x;
  const double ry = c0.y - a.y;
  // Quantities scaled by `length`: signed offset of c0 from the line and its rate of change.
  const double offset = ex * ry - ey * rx;
  const double rate = ex * d.y - ey * d.x;
  // The side of the line the centre is on (if exactly on it, the side it moves away from).
  const double side = offset > 0.0 ? 1.0 : offset < 0.0 ? -1.0 : (rate < 0.0 ? 1.0 : -1.0);
  const double closing_speed = -side * rate;
  if (!(closing_speed > kParallelCosine * length)) return kNever;
  const double gap = side * offset - r * length;
  const double t = gap > 0.0 ? gap / closing_speed : 0.0;
  const double foot = (ex * rx + ey * ry) + t * (ex * d.x + ey * d.y);  // scaled by length
  if (foot < 0.0 || foot > length_sq) return kNever;
  return t;
}

std::string describe_ray(Point from, double heading) {
  std::ostringstream text;
  text.precision(17);
  text << "(" << from.x << ", " << from.y << ") heading " << heading << " rad";
  return text.str();
}

void check_arguments(double radius, Point from, double heading) {
  if (!std::isfinite(radius) || radius < 0.0) {
    throw std::invalid_argument("drive_until_contact: radius must be finite and >= 0");
  }
  if (!std::isfinite(from.x) || !std::isfinite(from.y) || !std::isfinite(heading)) {
    throw std::invalid_argument("drive_until_contact: non-finite start or heading");
  }
}

}  // namespace

ContactIndex::ContactIndex(const World& world, double radius)
    : radius_(radius), graze_tolerance_(kGrazeRelative * world_scale(world, radius)) {
  if (!std::isfinite(radius) || radius < 0.0)
    throw std::invalid_argument("ContactIndex: radius must be finite and >= 0");
  double max_x = -kNever, max_y = -kNever;
  min_x_ = min_y_ = kNever;
  for (const auto& ring : world.rings)
    for (std::size_t i = 0; i < ring.size(); ++i) {
      edges_.push_back({ring[i], ring[(i + 1) % ring.size()]});
      min_x_ = std::min(min_x_, ring[i].x);
      min_y_ = std::min(min_y_, ring[i].y);
      max_x = std::max(max_x, ring[i].x);
      max_y = std::max(max_y, ring[i].y);
    }
  if (edges_.empty()) return;
  const double pad = radius + 1.0;
  min_x_ -= pad;
  min_y_ -= pad;
  max_x += pad;
  max_y += pad;
  cell_ = std::max({radius, (max_x - min_x_) / 128.0, (max_y - min_y_) / 128.0, 1e-9});
  nx_ = std::max(1L, static_cast<long>(std::ceil((max_x - min_x_) / cell_)));
  ny_ = std::max(1L, static_cast<long>(std::ceil((max_y - min_y_) / cell_)));
  cells_.resize(static_cast<std::size_t>(nx_ * ny_));
  const double reach = radius + graze_tolerance_ + 1e-9;
  for (std::size_t e = 0; e < edges_.size(); ++e) {
    const Edge& edge = edges_[e];
    const long x0 = std::clamp(static_cast<long>(std::floor((std::min(edge.a.x, edge.b.x) - reach - min_x_) / cell_)), 0L, nx_ - 1);
    const long x1 = std::clamp(static_cast<long>(std::floor((std::max(edge.a.x, edge.b.x) + reach - min_x_) / cell_)), 0L, nx_ - 1);
    const long y0 = std::clamp(static_cast<long>(std::floor((std::min(edge.a.y, edge.b.y) - reach - min_y_) / cell_)), 0L, ny_ - 1);
    const long y1 = std::clamp(static_cast<long>(std::floor((std::max(edge.a.y, edge.b.y) + reach - min_y_) / cell_)), 0L, ny_ - 1);
    for (long y = y0; y <= y1; ++y)
      for (long x = x0; x <= x1; ++x) cells_[static_cast<std::size_t>(y * nx_ + x)].push_back(static_cast<std::uint32_t>(e));
  }
}

Point ContactIndex::drive_until_contact(Point from, double heading) const {
  check_arguments(radius_, from, heading);
  const Point d{std::cos(heading), std::sin(heading)};
  double first_contact = kNever;
  // Walk the cells the centre's path crosses, in order (Amanatides-Woo). A contact at time t
  // puts the centre inside the capsule box of the touched edge, so the edge is registered in
  // the cell holding the centre at t: once the best contact is before the current cell's
  // exit, no later cell can hold an earlier one.
  long cx = static_cast<long>(std::floor((from.x - min_x_) / cell_));
  long cy = static_cast<long>(std::floor((from.y - min_y_) / cell_));
  const long step_x = d.x > 0 ? 1 : -1;
  const long step_y = d.y > 0 ? 1 : -1;
  const double next_x = min_x_ + static_cast<double>(cx + (d.x > 0 ? 1 : 0)) * cell_;
  const double next_y = min_y_ + static_cast<double>(cy + (d.y > 0 ? 1 : 0)) * cell_;
  double t_x = d.x != 0.0 ? (next_x - from.x) / d.x : kNever;
  double t_y = d.y != 0.0 ? (next_y - from.y) / d.y : kNever;
  const double dt_x = d.x != 0.0 ? cell_ / std::abs(d.x) : kNever;
  const double dt_y = d.y != 0.0 ? cell_ / std::abs(d.y) : kNever;
  while (cx >= 0 && cy >= 0 && cx < nx_ && cy < ny_) {
    for (const std::uint32_t e : cells_[static_cast<std::size_t>(cy * nx_ + cx)]) {
      const Edge& edge = edges_[e];
      first_contact = std::min(first_contact, enter_vertex_disk(from, d, edge.a, radius_, graze_tolerance_));
      first_contact = std::min(first_contact, enter_edge_side(from, d, edge.a, edge.b, radius_));
    }
    const double exit = std::min(t_x, t_y);
    if (first_contact <= exit) break;
    if (t_x < t_y) { cx += step_x; t_x += dt_x; }
    else { cy += step_y; t_y += dt_y; }
  }
  if (first_contact == kNever) {
    throw std::runtime_error("drive_until_contact: the disk never touches W when driving from " +
                             describe_ray(from, heading));
  }
  if (first_contact == 0.0) return from;
  return Point{from.x + first_contact * d.x, from.y + first_contact * d.y};
}

Point drive_until_contact(const World& world, double radius, Point from, double heading) {
  check_arguments(radius, from, heading);
  const Point d{std::cos(heading), std::sin(heading)};
  const double graze_tolerance = kGrazeRelative * world_scale(world, radius);

  double first_contact = kNever;
  for (const auto& ring : world.rings) {
    const std::size_t n = ring.size();
    // Every vertex, and every edge including the closing one; a repeated closing point only
    // adds a zero-length edge (skipped) and a duplicate vertex (harmless).
    for (std::size_t i = 0; i < n; ++i) {
      const Point& a = ring[i];
      const Point& b = ring[(i + 1) % n];
      first_contact = std::min(first_contact, enter_vertex_disk(from, d, a, radius, graze_tolerance));
      first_contact = std::min(first_contact, enter_edge_side(from, d, a, b, radius));
    }
  }
  if (first_contact == kNever) {
    throw std::runtime_error("drive_until_contact: the disk never touches W when driving from " +
                             describe_ray(from, heading));
  }
  if (first_contact == 0.0) return from;
  return Point{from.x + first_contact * d.x, from.y + first_contact * d.y};
}

}  // namespace surecover::sim
