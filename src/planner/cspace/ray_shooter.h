// Purpose: ShootRay on dC (Section IV): the first point where a ray from a point of C
// leaves C, and the primitive it lies on. Thread-safe for concurrent queries.
#pragma once

#include "planner/cspace/configuration_space.h"

#include <memory>
#include <optional>
#include <vector>

namespace surecover {

struct RayHit {
  Vec2 point;
  double distance = 0.0;  // metres from the origin
  PrimitiveRef primitive;
};

class RayShooter {
 public:
  explicit RayShooter(const ConfigurationSpace& cspace);
  ~RayShooter();
  RayShooter(RayShooter&&) noexcept;
  RayShooter& operator=(RayShooter&&) noexcept;

  // First crossing of dC from inside to outside along the ray origin + t*direction(angle),
  // t >= 0. The origin is normally on dC: a primitive the ray only leaves (towards the
  // interior) is not a hit; a primitive the ray immediately crosses outwards is a hit at
  // distance 0. Ties at a shared end point go to the lower primitive (faces before arcs).
  // nullopt when nothing is hit (only for an origin outside C).
  std::optional<RayHit> shoot(const Vec2& origin, double angle) const;
  // The same along `unit` (= direction(angle), unit length), for a caller that has it.
  std::optional<RayHit> shoot(const Vec2& origin, const Vec2& unit) const;

  // Where the ray origin + t * unit leaves C through `primitive` (a primitive id,
  // ConfigurationSpace::primitive_id), by shoot's own arithmetic: the same point to the bit
  // as shoot's hit when shoot reports that primitive. Only hits at least `end_margin` (a
  // share of its length or sweep) from its ends count; every other primitive is ignored, so
  // the caller must know that nothing lies in between. nullopt when it misses there.
  std::optional<Vec2> crossing(int primitive, const Vec2& origin, const Vec2& unit, double end_margin) const;

  // Indices of primitives whose bounding boxes meet the axis-aligned box [lo, hi].
  void primitives_near(const Vec2& lo, const Vec2& hi, std::vector<PrimitiveRef>& out) const;

  const ConfigurationSpace& cspace() const { return *cspace_; }

 private:
  struct Index;
  const ConfigurationSpace* cspace_;
  std::unique_ptr<Index> index_;
};

}  // namespace surecover
