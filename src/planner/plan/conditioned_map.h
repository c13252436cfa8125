// Purpose: stage 1 of the planner pipeline (docs/ARCHITECTURE.md): W with its configuration
// space C and the ray shooter on dC, built once and queried by every later stage.
#pragma once

#include "planner/cspace/ray_shooter.h"

namespace surecover {

class ConditionedMap {
 public:
  // Builds C for a robot of radius `rho` metres and its ray shooter. Throws GeometryError
  // when C is empty. `environment` must outlive this object, which is neither copied nor
  // moved (the shooter refers to the configuration space it holds).
  ConditionedMap(const Environment& environment, double rho);
  ConditionedMap(const ConditionedMap&) = delete;
  ConditionedMap& operator=(const ConditionedMap&) = delete;

  const Environment& environment() const { return *environment_; }
  const ConfigurationSpace& cspace() const { return cspace_; }
  const RayShooter& rays() const { return rays_; }
  double robot_radius() const { return cspace_.robot_radius(); }

 private:
  const Environment* environment_;
  ConfigurationSpace cspace_;
  RayShooter rays_;
};

}  // namespace surecover
