// Purpose: surecover.plan() and surecover.Plan (plan_binding.h): the planner called as
// `surecover plan` calls it, its result as numbers, strings, dictionaries and numpy arrays.
#include "python/plan_binding.h"

#include "io/plan_front_end.h"
#include "io/plan_writer.h"
#include "io/wkt.h"
#include "python/numpy_geometry.h"
#include "python/plan_keywords.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

namespace surecover::python {
namespace py = pybind11;

namespace {

PlanHandle plan(const EnvironmentHandle& environment, double theta_max_deg, const py::kwargs& keywords) {
  auto data = std::make_shared<PlanData>();
  data->environment = environment;
  data->theta_max_deg = theta_max_deg;
  data->options = plan_options(theta_max_deg, keywords);
  if (!data->options.start) data->options.start = environment->map.start;  // as the command: the map's start
  const Environment& w = environment->map.environment;
  io::check_robot_fits(w, environment->origin, data->options.robot_radius, "radius");
  {
    py::gil_scoped_release release;  // other Python threads run while this one plans
    data->result = io::plan_map(w, environment->origin, data->options);
  }
  return data;
}

// (n,) headings in degrees, as plan.json's u_deg.
py::array_t<double> headings_deg(const PlanResult& r) {
  py::array_t<double> out(static_cast<py::ssize_t>(r.steps.size()));
  auto a = out.mutable_unchecked<1>();
  for (std::size_t i = 0; i < r.steps.size(); ++i) a(static_cast<py::ssize_t>(i)) = io::heading_degrees(r.steps[i].u);
  return out;
}

// (n, 2, 2) segments [[px, py], [qx, qy]] before (`after` false) or after each step.
py::array_t<double> segments(const PlanResult& r, bool after) {
  py::array_t<double> out({static_cast<py::ssize_t>(r.steps.size()), py::ssize_t{2}, py::ssize_t{2}});
  auto a = out.mutable_unchecked<3>();
  for (std::size_t i = 0; i < r.steps.size(); ++i) {
    const PlanStep& s = r.steps[i];
    const Vec2& p = after ? s.to_p : s.from_p;
    const Vec2& q = after ? s.to_q : s.from_q;
    const auto k = static_cast<py::ssize_t>(i);
    a(k, 0, 0) = p.x();
    a(k, 0, 1) = p.y();
    a(k, 1, 0) = q.x();
    a(k, 1, 1) = q.y();
  }
  return out;
}

py::dict graph_dict(const PlanResult& r) {
  py::dict d;
  d["nodes"] = r.nodes;
  d["edges"] = r.edges;
  d["start_node"] = r.start_node;
  d["start_component_nodes"] = r.start_component_nodes;
  d["start_rule"] = r.start_rule;
  d["forays"] = r.forays;
  d["regions_built"] = r.regions_built;
  d["builder"] = graph_kind_name(r.graph);
  d["layer_nodes"] = r.graph_report.layer_nodes;
  d["face_nodes"] = r.graph_report.face_nodes;
  d["corner_nodes"] = r.graph_report.corner_nodes;
  d["gap_nodes"] = r.graph_report.gap_nodes;
  d["landing_nodes"] = r.graph_report.landing_nodes;
  d["arc_nodes"] = r.graph_report.arc_nodes;
  d["landing_rounds"] = r.graph_report.landing_rounds;
  d["nodes_with_edges"] = r.graph_report.sources;
  d["focused"] = r.graph_report.focused;
  return d;
}

// plan.json's "route": the router, its settings and what it chose.
py::dict route_dict(const PlanResult& r, const PlannerOptions& o) {
  py::dict d;
  d["router"] = router_name(r.router);
  d["coverage_tolerance"] = o.route.coverage_tolerance;
  d["max_length"] = o.route.max_length ? py::object(py::float_(*o.route.max_length)) : py::object(py::none());
  d["coverage_target"] =
      o.route.coverage_target ? py::object(py::float_(*o.route.coverage_target)) : py::object(py::none());
  d["chosen_edges"] = r.chosen_edges;
  d["components_visited"] = r.components_visited;
  return d;
}

py::dict cspace_dict(const PlanResult& r) {
  py::dict d;
  d["area"] = r.cspace_area;
  d["faces"] = r.cspace_faces;
  d["arcs"] = r.cspace_arcs;
  d["components"] = r.cspace_components;
  return d;
}

}  // namespace

void bind_plan(py::module_& m) {
  using R = const PlanData&;
  py::class_<PlanData, PlanHandle>(m, "Plan", R"doc(
A guaranteed coverage plan and what the planner found on the way: the fields of
`surecover plan`'s plan.json (docs/OUTPUT.md), the certainly covered region (CCR) and the
Theorem-2 envelope as WKT and as numpy rings, the steps as numpy arrays. Metres, m^2,
degrees, seconds.
)doc")
      .def_property_readonly("environment", [](R p) { return p.environment; }, "The Environment planned")
      .def_property_readonly("theta_max_deg", [](R p) { return p.theta_max_deg; }, "Heading error bound, degrees")
      .def_property_readonly("radius", [](R p) { return p.options.robot_radius; }, "Robot radius rho, metres")
      .def_property_readonly("options", [](R p) { return keyword_values(p.options); },
                             "Every keyword of plan() with the value used")
      .def_property_readonly("coverage_ratio", [](R p) { return p.result.coverage_ratio; }, "ccr_area / free_area")
      .def_property_readonly("ccr_area", [](R p) { return p.result.ccr_area; }, "Area of the CCR, m^2")
      .def_property_readonly("free_area", [](R p) { return p.result.free_area; }, "Area of W, m^2")
      .def_property_readonly("envelope_area", [](R p) { return p.result.envelope_area; },
                             "Area of the Theorem-2 envelope, m^2")
      .def_property_readonly("envelope_ratio", [](R p) { return p.result.envelope_area / p.result.free_area; },
                             "envelope_area / free_area")
      .def_property_readonly("plan_length", [](R p) { return p.result.plan_length; },
                             "Metres driven by the nominal (error-free) execution")
      .def_property_readonly("lawnmower_ratio", [](R p) { return p.result.lawnmower_ratio; },
                             "plan_length / (ccr_area / 2 radius): how far from a lawnmower path over the CCR")
      .def_property_readonly("length_to_90", [](R p) { return p.result.length_to_90; },
                             "Metres of plan after which 90 % of the final CCR is certainly covered")
      .def_property_readonly("length_to_99", [](R p) { return p.result.length_to_99; },
                             "Metres of plan after which 99 % of the final CCR is certainly covered")
      .def_property_readonly("coverage_curve",
                             [](R p) {
                               py::list out;
                               for (const CoveragePoint& c : p.result.coverage_curve)
                                 out.append(py::make_tuple(c.step, c.length, c.covered));
                               return out;
                             },
                             "[(steps, plan length m, m^2 certainly covered so far, estimated on the coverage grid), ...], at most about 200 points")
      .def_property_readonly("start", [](R p) { return point_array(p.result.start); },
                             "The known start state (x, y), on the boundary of C")
      .def_property_readonly("start_rule", [](R p) { return p.result.start_rule; }, "How the start was chosen")
      .def_property_readonly("headings_deg", [](R p) { return headings_deg(p.result); },
                             "(n,) commanded headings, degrees counter-clockwise from +x in [0, 360)")
      .def_property_readonly("from_segments", [](R p) { return segments(p.result, false); },
                             "(n, 2, 2) possible-state segments [p, q] before each step")
      .def_property_readonly("to_segments", [](R p) { return segments(p.result, true); },
                             "(n, 2, 2) possible-state segments [p, q] after each step")
      .def_property_readonly("ccr_wkt", [](R p) { return io::to_wkt(p.result.ccr); },
                             "The CCR as a WKT MULTIPOLYGON (ccr.wkt)")
      .def_property_readonly("ccr", [](R p) { return multipolygon_rings(p.result.ccr); },
                             "The CCR: a list of polygons, each a list of (n, 2) rings, outer first")
      .def_property_readonly("envelope_wkt", [](R p) { return io::to_wkt(p.result.envelope); },
                             "The Theorem-2 envelope as a WKT MULTIPOLYGON (envelope.wkt)")
      .def_property_readonly("envelope", [](R p) { return multipolygon_rings(p.result.envelope); },
                             "The Theorem-2 envelope as polygons of (n, 2) rings")
      .def_property_readonly("graph", [](R p) { return graph_dict(p.result); },
                             "nodes, edges, start_node, start_component_nodes, start_rule, forays, regions_built")
      .def_property_readonly("route", [](R p) { return route_dict(p.result, p.options); },
                             "plan.json's route: router, coverage_tolerance, max_length, coverage_target, chosen_edges, "
                             "components_visited")
      .def_property_readonly("cspace", [](R p) { return cspace_dict(p.result); },
                             "area, faces, arcs, components of the configuration space C")
      .def_property_readonly("timings_s", [](R p) { return p.result.timings_s; }, "Wall seconds per phase, and total")
      .def_property_readonly("peak_rss_mib", [](R p) { return p.result.peak_rss_mib; },
                             "Peak resident memory of the process (MiB) at the end of each phase")
      .def(
          "write",
          [](R p, const std::filesystem::path& dir) {
            io::write_plan_outputs(dir, p.environment->map.name, p.environment->map.environment, p.options, p.result);
          },
          py::arg("dir"),
          "Writes plan.json, ccr.wkt, ccr.geojson and envelope.wkt into dir, as `surecover plan --out dir` does")
      .def("__repr__", [](R p) {
        return "<surecover.Plan " + p.environment->map.name + " theta_max " +
               std::string(py::str(py::float_(p.theta_max_deg))) + " deg: coverage " +
               std::string(py::str(py::float_(p.result.coverage_ratio))) + ", " + std::to_string(p.result.steps.size()) +
               " steps>";
      });

  static const std::string doc = R"doc(
Plans guaranteed coverage of `environment` for a heading error bound of `theta_max_deg`
degrees (0 < theta < 90), as `surecover plan` does: the same checks, the same plan for the
same input. Keyword arguments (the planner's options):
)doc" + keywords_doc() + R"doc(
Raises InputError (a ValueError) with the command's one-line message for inputs the command
refuses, the setting named as here; TypeError for an unknown keyword or a value of the
wrong type. Other Python threads run while it plans (the GIL is released).
)doc";
  m.def("plan", &plan, py::arg("environment"), py::arg("theta_max_deg"), doc.c_str());
  m.def("plan_defaults", [] { return keyword_values(default_plan_options()); },
        "{keyword: default} of plan()'s keyword arguments");
}

}  // namespace surecover::python
