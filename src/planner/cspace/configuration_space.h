// Purpose: the boundary of the configuration space C = {x in W : B(x, rho) in W} as exact
// primitives: straight faces (W's edges offset inward by rho) and circular arcs of radius
// rho around reflex vertices of W. No chord approximation.
#pragma once

#include "planner/geometry/environment.h"

#include <vector>

namespace surecover {

// A straight face of dC, directed a -> b with the interior of C on its left.
struct Face {
  Vec2 a;
  Vec2 b;
  int wall_edge = -1;  // index into Environment::edges() of the W edge it offsets
  double length() const { return (b - a).norm(); }
  Vec2 unit() const { return (b - a) / length(); }
  Vec2 inward_normal() const { return left_normal(unit()); }
};

// An arc of dC around a reflex vertex of W, traversed clockwise about its centre from
// angle `start` to `start - sweep` (sweep in (0, pi], radians); the interior of C is
// outside the circle, on the traversal's left.
struct Arc {
  Vec2 centre = Vec2::Zero();
  double radius = 0.0;
  double start = 0.0;
  double sweep = 0.0;
  int wall_vertex = -1;  // index of the W edge that starts at the reflex vertex
  Vec2 point_at(double angle) const { return centre + radius * direction(angle); }
  Vec2 first() const { return point_at(start); }
  Vec2 last() const { return point_at(start - sweep); }
  // True when `angle` lies within the arc's angular range (tolerance in radians).
  bool contains_angle(double angle, double tolerance) const;
  // Arc length (metres) from first() to the point at `angle`, along the traversal; angles
  // just outside the range map to just below 0 or just above length().
  double arc_length_at(double angle) const;
  // The same for the direction from the centre to `point`.
  double arc_length_of(const Vec2& point) const { return arc_length_at(angle_of(point - centre)); }
  double length() const { return radius * sweep; }
  Vec2 point_at_length(double s) const { return point_at(start - s / radius); }
};

// A reference to one primitive of dC.
struct PrimitiveRef {
  enum class Kind { kFace, kArc };
  Kind kind = Kind::kFace;
  int index = -1;
  bool is_face() const { return kind == Kind::kFace; }
  friend bool operator==(const PrimitiveRef&, const PrimitiveRef&) = default;
};

class ConfigurationSpace {
 public:
  // Builds dC for a robot of radius `rho` (metres, > 0). Throws GeometryError when C is
  // empty (W narrower than the robot everywhere).
  static ConfigurationSpace build(const Environment& environment, double rho);

  const Environment& environment() const { return *environment_; }
  double robot_radius() const { return rho_; }
  const std::vector<Face>& faces() const { return faces_; }
  const std::vector<Arc>& arcs() const { return arcs_; }
  // Primitives numbered faces first, then arcs: id < faces().size() is that face, and
  // faces().size() + k is arc k (Node::face and StateSegment::face hold such ids).
  int primitive_count() const { return static_cast<int>(faces_.size() + arcs_.size()); }
  int primitive_id(const PrimitiveRef& ref) const {
    return ref.is_face() ? ref.index : static_cast<int>(faces_.size()) + ref.index;
  }
  bool is_arc(int id) const { return id >= static_cast<int>(faces_.size()); }
  const Arc& arc_of(int id) const { return arcs_[static_cast<std::size_t>(id) - faces_.size()]; }
  // Length in metres of the primitive `id`.
  double primitive_length(int id) const;
  // End points of every primitive: the vertices of C.
  const std::vector<Vec2>& vertices() const { return vertices_; }

  double area() const;       // by Green's theorem over the exact primitives
  double perimeter() const;  // total length of dC
  // Number of connected components of C and of holes in them (boundary loops with
  // positive and negative signed area).
  int component_count() const { return components_; }
  int hole_count() const { return holes_; }

  // Absolute tolerance in metres for "on the boundary" decisions (relative to the map).
  double tolerance() const { return tolerance_; }

 private:
  const Environment* environment_ = nullptr;
  double rho_ = 0.0;
  double tolerance_ = 0.0;
  std::vector<Face> faces_;
  std::vector<Arc> arcs_;
  std::vector<Vec2> vertices_;
  int components_ = 0;
  int holes_ = 0;
};

}  // namespace surecover
