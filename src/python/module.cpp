// Purpose: the `surecover` Python module: read a map, plan its guaranteed coverage,
// validate the plan (docs/PYTHON.md). Errors are Python exceptions with the command's
// one-line messages.
#include "batch/version.h"
#include "io/input_error.h"
#include "python/environment_binding.h"
#include "python/plan_binding.h"
#include "python/validation_binding.h"

#include <pybind11/pybind11.h>

PYBIND11_MODULE(surecover, m) {
  namespace py = pybind11;
  m.doc() = R"doc(
Guaranteed coverage plans for a blind disk robot with a noisy compass and a bump sensor
(Lewis, Feshbach and O'Kane, IROS 2018): read_map(), plan(), validate().
)doc";
  // Bad input (unreadable or invalid maps, settings the command refuses): a ValueError.
  py::register_exception<surecover::io::InputError>(m, "InputError", PyExc_ValueError);
  m.attr("__version__") = surecover::batch::package_version();
  m.attr("tool_version") = surecover::batch::tool_version();
  surecover::python::bind_environment(m);
  surecover::python::bind_plan(m);
  surecover::python::bind_validation(m);
}
