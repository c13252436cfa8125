// Purpose: surecover.validate() and surecover.Validation (validation_binding.h). The plan
// reaches the simulator as plan.json and ccr.wkt text, the way `surecover validate` reads
// it, so the simulator keeps sharing no code with the planner.
#include "python/validation_binding.h"

#include "io/plan_writer.h"
#include "io/wkt.h"
#include "python/numpy_geometry.h"
#include "python/plan_binding.h"
#include "validate/run_validation.h"

#include <pybind11/stl.h>

#include <cstdint>

namespace surecover::python {
namespace py = pybind11;

namespace {

sim::ValidationReport run_validation(const PlanHandle& plan, int trials, int points, std::uint64_t seed) {
  const sim::ValidationOptions options = validate::validation_options(trials, points, seed, "trials", "points");
  const std::string& name = plan->environment->map.name;
  const std::string plan_json =
      io::plan_to_json(name, plan->environment->map.environment, plan->options, plan->result).dump();
  const std::string ccr_wkt = io::to_wkt(plan->result.ccr);
  py::gil_scoped_release release;  // other Python threads run while this one simulates
  const sim::ClaimedPlan claimed =
      validate::parse_claimed_plan(plan_json, ccr_wkt, "plan.json of " + name, "ccr.wkt of " + name);
  return sim::validate_plan(claimed, options);
}

py::dict violation_dict(const sim::Violation& v) {
  py::dict d;
  d["kind"] = v.kind;
  d["trial"] = v.trial;
  d["step"] = v.step;
  d["where"] = point_array({v.where.x, v.where.y});
  d["amount"] = v.amount;
  return d;
}

}  // namespace

void bind_validation(py::module_& m) {
  using R = const sim::ValidationReport&;
  py::class_<sim::ValidationReport>(m, "Validation", R"doc(
What the independent simulator found when it executed a plan under +theta_max and
-theta_max every step, alternating, random-extreme and uniform disturbances (the output of
`surecover validate` for one run). Metres.
)doc")
      .def_property_readonly("ok", [](R r) { return r.violation_count == 0; }, "True when no claim was violated")
      .def_readonly("trials", &sim::ValidationReport::trials, "Simulated executions")
      .def_readonly("steps_simulated", &sim::ValidationReport::steps_simulated)
      .def_readonly("points_checked", &sim::ValidationReport::points_checked, "Region points times trials")
      .def_readonly("violation_count", &sim::ValidationReport::violation_count)
      .def_readonly("violations_by_kind", &sim::ValidationReport::violations_by_kind,
                    "Violations counted by kind: position, coverage, outside_world, beyond_envelope")
      .def_readonly("worst_position_error", &sim::ValidationReport::worst_position_error,
                    "Largest distance outside a predicted segment, metres")
      .def_readonly("worst_coverage_gap", &sim::ValidationReport::worst_coverage_gap,
                    "Largest (distance to path - rho) seen, metres; negative (a margin) when every point is covered")
      .def_property_readonly(
          "violations",
          [](R r) {
            py::list out;
            for (const sim::Violation& v : r.violations) out.append(violation_dict(v));
            return out;
          },
          "The worst violations (at most 20): dicts of kind, trial, step, where (x, y), amount (metres)")
      .def("__repr__", [](R r) {
        return "<surecover.Validation " + std::to_string(r.trials) + " trials, " + std::to_string(r.points_checked) +
               " points, " + std::to_string(r.violation_count) + " violations>";
      });

  m.def("validate", &run_validation, py::arg("plan"), py::kw_only(), py::arg("trials") = 200, py::arg("points") = 1000,
        py::arg("seed") = std::uint64_t{1}, R"doc(
Executes `plan` in the independent simulator (shares no geometry code with the planner) and
checks every claim: each position on the predicted possible-state segment, each of `points`
sampled points of the CCR within rho of every simulated path, the CCR inside W and within
the Theorem-2 reach of its walls. At least `trials` trials (>= 4), sampling from `seed`.
Raises InputError with the command's message for bad trials or points.
)doc");
}

}  // namespace surecover::python
