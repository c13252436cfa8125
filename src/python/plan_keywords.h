// Purpose: the keyword arguments of surecover.plan(): one table row per PlannerOptions
// field (plan_keywords.cpp), so a new planner option is one new row.
#pragma once

#include "planner/plan/planner.h"

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

namespace surecover::python {

struct PlanKeyword {
  const char* name;  // the Python keyword
  const char* help;  // one line for plan()'s docstring, with units
  // Stores `value` into `options`; throws pybind11::type_error "NAME: expected ..., got
  // TYPE" for a value of the wrong type.
  void (*store)(PlannerOptions& options, const std::string& name, pybind11::handle value);
  // The option's value as Python sees it (None for an unset optional).
  pybind11::object (*load)(const PlannerOptions& options);
  // The default as the docstring shows it; nullptr: the repr of load(default_plan_options()).
  const char* default_text = nullptr;
};

// The table, in the order plan()'s docstring lists it.
const std::vector<PlanKeyword>& plan_keywords();

// What plan() starts from: the planner's defaults, every core as worker threads (as
// `surecover plan` does).
PlannerOptions default_plan_options();

// default_plan_options() with theta_max_deg (degrees, converted to radians as the command
// converts --theta-max) and `keywords` applied. Throws pybind11::type_error for an unknown
// keyword or a value of the wrong type, io::InputError for a theta or radius the command
// refuses (same message, the setting named as in Python).
PlannerOptions plan_options(double theta_max_deg, const pybind11::kwargs& keywords);

// {keyword: value of `options`} for every row.
pybind11::dict keyword_values(const PlannerOptions& options);

// One line per row, "    name=DEFAULT: help", for plan()'s docstring.
std::string keywords_doc();

}  // namespace surecover::python
