// Purpose: an independent simulator of the blind disk robot, for validating plans.
// It shares no geometry code with the planner on purpose: it works on the raw polygon of W
// (every edge and every vertex), never on the planner's configuration space.
// Units: metres and radians.
#pragma once

#include <cstdint>
#include <vector>

namespace surecover::sim {

struct Point {
  double x = 0.0;
  double y = 0.0;
};

// W as raw rings: ring 0 is the outer boundary, the others are holes; any orientation,
// open or closed (a repeated closing point is ignored).
struct World {
  std::vector<std::vector<Point>> rings;
};

// Drives a disk of radius `radius` whose centre starts at `from` (inside W, at distance
// >= radius - 1e-9 from every edge) in direction `heading` until the disk first touches an
// edge or a vertex of W; returns the centre at contact. Motion away from a wall the disk
// already touches is allowed. Throws std::runtime_error if the ray never hits (unbounded W).
// Contact means the centre enters the radius-`radius` capsule of an edge or disk of a vertex
// while approaching it; the returned point is `from` itself when the start already touches and
// the heading points into W's boundary. Sliding along a touched wall (heading within 1e-12 rad
// of parallel) and grazing a vertex by at most 1e-9 x (W's bounding-box extent, at least 1 m)
// do not stop the disk. Throws std::invalid_argument for a negative or non-finite radius or a
// non-finite start or heading.
Point drive_until_contact(const World& world, double radius, Point from, double heading);

// The same query on a uniform grid over W's edges, for long simulations: gives exactly the
// results of drive_until_contact (the same predicates on the edges near the path).
class ContactIndex {
 public:
  ContactIndex(const World& world, double radius);
  Point drive_until_contact(Point from, double heading) const;

 private:
  struct Edge {
    Point a, b;
  };
  std::vector<Edge> edges_;
  std::vector<std::vector<std::uint32_t>> cells_;  // edge indices whose capsule box meets the cell
  double radius_;
  double graze_tolerance_;
  double min_x_ = 0, min_y_ = 0, cell_ = 1;
  long nx_ = 1, ny_ = 1;
};

}  // namespace surecover::sim
