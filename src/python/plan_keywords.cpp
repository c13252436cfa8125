// Purpose: the table of surecover.plan()'s keyword arguments and the conversions of its
// value types (plan_keywords.h). To bind a new PlannerOptions field, add its row to
// plan_keywords(); a field of a type not yet converted needs a from_python/to_python pair.
#include "python/plan_keywords.h"

#include "io/plan_front_end.h"
#include "python/numpy_geometry.h"

#include <pybind11/stl.h>

#include <algorithm>
#include <numbers>
#include <optional>
#include <thread>
#include <type_traits>

namespace surecover::python {
namespace py = pybind11;

namespace {

std::string type_name(py::handle value) { return py::str(py::type::handle_of(value).attr("__name__")); }

[[noreturn]] void wrong_type(const std::string& name, const char* expected, py::handle value) {
  throw py::type_error(name + ": expected " + expected + ", got " + type_name(value));
}

// Python value -> option value, one overload per field type (the tag picks it).
template <typename T>
struct Tag {};

double from_python(Tag<double>, const std::string& name, py::handle value) {
  py::detail::make_caster<double> caster;
  if (py::isinstance<py::bool_>(value) || !caster.load(value, true)) wrong_type(name, "a number", value);
  return static_cast<double>(caster);
}

int from_python(Tag<int>, const std::string& name, py::handle value) {
  py::detail::make_caster<int> caster;
  if (py::isinstance<py::bool_>(value) || !caster.load(value, true)) wrong_type(name, "an integer", value);
  return static_cast<int>(caster);
}

bool from_python(Tag<bool>, const std::string& name, py::handle value) {
  if (!py::isinstance<py::bool_>(value)) wrong_type(name, "True or False", value);
  return value.cast<bool>();
}

std::optional<Vec2> from_python(Tag<std::optional<Vec2>>, const std::string& name, py::handle value) {
  if (value.is_none()) return std::nullopt;
  return point_from(value, name);
}

std::vector<Layer> from_python(Tag<std::vector<Layer>>, const std::string& name, py::handle value) {
  std::vector<Layer> layers;
  for (const Vec2& row : ring_from(value, name)) layers.push_back({row.x(), row.y()});
  return layers;
}

py::object to_python(double v) { return py::float_(v); }
py::object to_python(int v) { return py::int_(v); }
py::object to_python(bool v) { return py::bool_(v); }
py::object to_python(const std::optional<Vec2>& v) { return v ? py::object(point_array(*v)) : py::object(py::none()); }
py::object to_python(const std::vector<Layer>& layers) {
  py::list out;
  for (const Layer& l : layers) out.append(py::make_tuple(l.length, l.max_offset));
  return out;
}

// A row that reads and writes one PlannerOptions member as it is.
template <auto Member>
struct Field {
  using Value = std::remove_cvref_t<decltype(std::declval<PlannerOptions&>().*Member)>;
  static void store(PlannerOptions& o, const std::string& name, py::handle value) {
    o.*Member = from_python(Tag<Value>{}, name, value);
  }
  static py::object load(const PlannerOptions& o) { return to_python(o.*Member); }
};

template <auto Member>
PlanKeyword field(const char* name, const char* help) {
  return {name, help, &Field<Member>::store, &Field<Member>::load};
}

int all_cores() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

// threads: 0 (or less) means every core, as `surecover plan --threads`.
void store_threads(PlannerOptions& o, const std::string& name, py::handle value) {
  const int n = from_python(Tag<int>{}, name, value);
  o.threads = n > 0 ? n : all_cores();
}

}  // namespace

const std::vector<PlanKeyword>& plan_keywords() {
  static const std::vector<PlanKeyword> table = {
      field<&PlannerOptions::robot_radius>("radius", "robot radius rho, metres"),
      field<&PlannerOptions::start>(
          "start", "known start (x, y) on the boundary of C, metres; None: the map's start, else the planner chooses"),
      field<&PlannerOptions::reference>(
          "reference", "the paper's literal variant (Floyd-Warshall, union edge by edge): the same plan, slower"),
      field<&PlannerOptions::min_gain>("min_gain", "m^2 an edge must add to the certainly covered region to be crossed"),
      field<&PlannerOptions::coverage_grid>("coverage_grid", "metres between the sample points that estimate that gain"),
      field<&PlannerOptions::layers>("layers", "segment layers [(length, max_offset), ...], metres (default: Table I)"),
      field<&PlannerOptions::points_per_circle>("points_per_circle", "vertices of a full circle in stadium polygons"),
      field<&PlannerOptions::envelope_points_per_circle>("envelope_points_per_circle",
                                                         "vertices of a full circle in the Theorem-2 erosion"),
      field<&PlannerOptions::start_candidates>("start_candidates",
                                               "largest strongly connected components tried when choosing the start"),
      {"threads", "worker threads, 0: every core; results do not depend on it", &store_threads,
       &Field<&PlannerOptions::threads>::load, "0"},
  };
  return table;
}

PlannerOptions default_plan_options() {
  PlannerOptions options;
  options.threads = all_cores();
  return options;
}

PlannerOptions plan_options(double theta_max_deg, const py::kwargs& keywords) {
  io::check_theta_max_deg(theta_max_deg, "theta_max_deg");
  PlannerOptions options = default_plan_options();
  options.theta_max = theta_max_deg * std::numbers::pi / 180.0;
  const auto& table = plan_keywords();
  for (const auto& [key, value] : keywords) {
    const std::string name = py::str(key);
    const auto row = std::find_if(table.begin(), table.end(), [&](const PlanKeyword& k) { return name == k.name; });
    if (row == table.end()) {
      std::string known;
      for (const PlanKeyword& k : table) known += (known.empty() ? "" : ", ") + std::string(k.name);
      throw py::type_error("plan() got an unexpected keyword argument '" + name + "' (expected one of " + known + ")");
    }
    row->store(options, name, value);
  }
  io::check_robot_radius(options.robot_radius, "radius");
  return options;
}

py::dict keyword_values(const PlannerOptions& options) {
  py::dict values;
  for (const PlanKeyword& k : plan_keywords()) values[k.name] = k.load(options);
  return values;
}

std::string keywords_doc() {
  const PlannerOptions defaults = default_plan_options();
  std::string doc;
  for (const PlanKeyword& k : plan_keywords()) {
    const std::string value = k.default_text ? k.default_text : std::string(py::repr(k.load(defaults)));
    doc += "    " + std::string(k.name) + "=" + value + ": " + k.help + "\n";
  }
  return doc;
}

}  // namespace surecover::python
