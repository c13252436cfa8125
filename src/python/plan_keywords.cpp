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

std::optional<double> from_python(Tag<std::optional<double>>, const std::string& name, py::handle value) {
  if (value.is_none()) return std::nullopt;
  return from_python(Tag<double>{}, name, value);
}

std::string from_python(Tag<std::string>, const std::string& name, py::handle value) {
  if (!py::isinstance<py::str>(value)) wrong_type(name, "a string", value);
  return value.cast<std::string>();
}

// An enum by its name, as the command takes it: "paper" or "adaptive", "paper" or "tour".
// A name the planner does not know is a ValueError naming the keyword.
GraphKind from_python(Tag<GraphKind>, const std::string& name, py::handle value) {
  try {
    return parse_graph_kind(from_python(Tag<std::string>{}, name, value));
  } catch (const std::invalid_argument& e) {
    throw py::value_error(name + ": " + e.what());
  }
}

RouterKind from_python(Tag<RouterKind>, const std::string& name, py::handle value) {
  try {
    return parse_router(from_python(Tag<std::string>{}, name, value));
  } catch (const std::invalid_argument& e) {
    throw py::value_error(name + ": " + e.what());
  }
}

py::object to_python(double v) { return py::float_(v); }
py::object to_python(const std::optional<double>& v) { return v ? py::object(py::float_(*v)) : py::object(py::none()); }
py::object to_python(GraphKind v) { return py::str(graph_kind_name(v)); }
py::object to_python(RouterKind v) { return py::str(router_name(v)); }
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

// A row for a member of one of PlannerOptions' groups (options.*Group).*Member.
template <auto Group, auto Member>
struct NestedField {
  using GroupType = std::remove_cvref_t<decltype(std::declval<PlannerOptions&>().*Group)>;
  using Value = std::remove_cvref_t<decltype(std::declval<GroupType&>().*Member)>;
  static void store(PlannerOptions& o, const std::string& name, py::handle value) {
    (o.*Group).*Member = from_python(Tag<Value>{}, name, value);
  }
  static py::object load(const PlannerOptions& o) { return to_python((o.*Group).*Member); }
};

template <auto Group, auto Member>
PlanKeyword nested(const char* name, const char* help) {
  return {name, help, &NestedField<Group, Member>::store, &NestedField<Group, Member>::load};
}

// node_budget lives one level further down (graph.adaptive.node_budget).
void store_node_budget(PlannerOptions& o, const std::string& name, py::handle value) {
  o.graph.adaptive.node_budget = from_python(Tag<double>{}, name, value);
}
py::object load_node_budget(const PlannerOptions& o) { return to_python(o.graph.adaptive.node_budget); }

// max_edges too: a whole number (the planner checks its range).
void store_max_edges(PlannerOptions& o, const std::string& name, py::handle value) {
  py::detail::make_caster<long long> caster;
  if (py::isinstance<py::bool_>(value) || !caster.load(value, false)) wrong_type(name, "an integer", value);
  const long long n = static_cast<long long>(caster);
  if (n < 0) throw py::value_error(name + ": must not be negative, got " + std::to_string(n));
  o.graph.adaptive.max_edges = static_cast<std::size_t>(n);
}
py::object load_max_edges(const PlannerOptions& o) { return py::int_(o.graph.adaptive.max_edges); }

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
          "reference", "the paper's graph, route and literal algorithms (Floyd-Warshall, union edge by edge): the paper's plan, slower"),
      field<&PlannerOptions::min_gain>("min_gain", "m^2 an edge must add to the certainly covered region to be crossed"),
      field<&PlannerOptions::coverage_grid>("coverage_grid", "metres between the sample points that estimate that gain"),
      nested<&PlannerOptions::graph, &GraphSettings::kind>(
          "graph", "segment graph: 'adaptive' (face, corner and landing segments) or 'paper' (Table I layers only)"),
      {"node_budget", "adaptive graph: at most this many times the layer nodes, 1 .. 100", &store_node_budget,
       &load_node_budget},
      {"max_edges", "adaptive graph: the node budget is lowered so that about this many edges are expected, 10000 .. 100000000",
       &store_max_edges, &load_max_edges},
      nested<&PlannerOptions::graph, &GraphSettings::layers>(
          "layers", "segment layers [(length, max_offset), ...], metres (default: Table I)"),
      nested<&PlannerOptions::route, &RouteSettings::router>(
          "route", "router: 'tour' (one walk, no return trips) or 'paper' (Algorithm 1)"),
      nested<&PlannerOptions::route, &RouteSettings::coverage_tolerance>(
          "coverage_tolerance", "tour: coverage ratio it may give up to drop edges, in [0, 1)"),
      nested<&PlannerOptions::route, &RouteSettings::max_length>(
          "max_length", "tour: metres of plan at most (the best plan within it); None: no limit"),
      nested<&PlannerOptions::route, &RouteSettings::coverage_target>(
          "coverage_target", "tour: stop at this coverage ratio, in (0, 1]; None: as much as it can"),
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
