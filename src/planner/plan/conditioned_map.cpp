// Purpose: the conditioned map: C and its ray shooter.
#include "planner/plan/conditioned_map.h"

namespace surecover {

ConditionedMap::ConditionedMap(const Environment& environment, double rho)
    : environment_(&environment), cspace_(ConfigurationSpace::build(environment, rho)), rays_(cspace_) {}

}  // namespace surecover
