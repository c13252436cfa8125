// Purpose: surecover.validate(): a Plan executed by the independent simulator, as
// `surecover validate` runs a saved plan, and the surecover.Validation it returns.
#pragma once

#include <pybind11/pybind11.h>

namespace surecover::python {

void bind_validation(pybind11::module_& m);

}  // namespace surecover::python
