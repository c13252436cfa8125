// Purpose: surecover.plan() and the surecover.Plan it returns.
#pragma once

#include "planner/plan/planner.h"
#include "python/environment_binding.h"

#include <pybind11/pybind11.h>

#include <memory>

namespace surecover::python {

// What a Python Plan holds; never changed once made.
struct PlanData {
  EnvironmentHandle environment;  // the W planned
  PlannerOptions options;         // every option as used (theta_max in radians)
  double theta_max_deg = 0.0;     // as given to plan()
  PlanResult result;
};

using PlanHandle = std::shared_ptr<PlanData>;

void bind_plan(pybind11::module_& m);

}  // namespace surecover::python
