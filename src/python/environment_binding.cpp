// Purpose: surecover.Environment and surecover.read_map (environment_binding.h).
#include "python/environment_binding.h"

#include "io/grid_map_settings.h"
#include "io/input_error.h"
#include "io/plan_front_end.h"
#include "io/wkt.h"
#include "python/numpy_geometry.h"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <optional>

namespace surecover::python {
namespace py = pybind11;

namespace {

// The map reader's options, the grid settings named as read_map's keywords.
io::MapReadOptions read_options(const io::GridMapSettings& settings, double radius) {
  try {
    return io::map_read_options(settings, radius);
  } catch (const io::GridSettingError& e) {
    const char* keyword = e.setting == io::GridSetting::kCellSize  ? "cell_size"
                          : e.setting == io::GridSetting::kSimplify ? "simplify"
                                                                    : "component";
    throw io::InputError(std::string(keyword) + ": " + e.what());
  }
}

EnvironmentHandle read_map(const std::filesystem::path& path, std::optional<double> cell_size,
                           std::optional<double> simplify, const std::string& component, double radius) {
  io::check_robot_radius(radius, "radius");
  const io::MapReadOptions options = read_options({cell_size, simplify, component}, radius);
  auto data = std::make_shared<EnvironmentData>();
  {
    py::gil_scoped_release release;  // a large grid map takes a while to import
    io::ImportedMap imported = io::import_map(path, options);
    data->map = std::move(imported.map);
    data->format = io::format_name(imported.format);
    for (const auto& source : imported.sources) data->sources.push_back(source.string());
  }
  data->origin = path.string();
  return data;
}

EnvironmentHandle from_arrays(py::handle outer, const py::iterable& holes, const std::string& name,
                              py::handle start) {
  Polygon raw;
  raw.outer = ring_from(outer, "outer");
  int index = 0;
  for (py::handle hole : holes) raw.holes.push_back(ring_from(hole, "holes[" + std::to_string(index++) + "]"));
  auto data = std::make_shared<EnvironmentData>();
  data->map.name = name;
  if (!start.is_none()) data->map.start = point_from(start, "start");
  try {
    data->map.environment = Environment::from_polygon(raw);
  } catch (const GeometryError& e) {
    throw io::InputError(name + ": " + e.what());
  }
  data->origin = name;
  data->format = "arrays";
  return data;
}

}  // namespace

void bind_environment(py::module_& m) {
  py::class_<EnvironmentData, EnvironmentHandle>(m, "Environment", R"doc(
The free space W of a map, validated and normalised as the planner uses it: outer ring
counter-clockwise, holes clockwise, repeated and collinear vertices dropped. Metres.
Made by read_map(), or from arrays: Environment(outer, holes=(), name="polygon", start=None).
)doc")
      .def(py::init([](py::handle outer, const py::iterable& holes, const std::string& name, py::handle start) {
             return from_arrays(outer, holes, name, start);
           }),
           py::arg("outer"), py::arg("holes") = py::tuple(), py::kw_only(), py::arg("name") = "polygon",
           py::arg("start") = py::none(),
           "W from its outer ring and holes, each an (n, 2) array or list of (x, y) in metres; start: an "
           "optional known start (x, y) on the boundary of C. Raises InputError for an invalid polygon.")
      .def_property_readonly("name", [](const EnvironmentData& e) { return e.map.name; },
                             "The map's name (YAML `name`, GeoJSON properties.name, else the file's stem)")
      .def_property_readonly("origin", [](const EnvironmentData& e) { return e.origin; },
                             "The path it was read from as given (or the name): error messages start with it")
      .def_property_readonly("format", [](const EnvironmentData& e) { return e.format; },
                             "The file's format (\"YAML map\", \"WKT\", \"GeoJSON\", \"ROS map_server\", \"Moving AI\"), "
                             "or \"arrays\"")
      .def_property_readonly("sources", [](const EnvironmentData& e) { return e.sources; },
                             "Every file read (a ROS map's YAML and its image)")
      .def_property_readonly("start",
                             [](const EnvironmentData& e) -> py::object {
                               if (!e.map.start) return py::none();
                               return point_array(*e.map.start);
                             },
                             "The file's known start (x, y), or None")
      .def_property_readonly("outer", [](const EnvironmentData& e) { return ring_array(e.map.environment.polygon().outer); },
                             "Outer ring, (n, 2) float64, counter-clockwise, open")
      .def_property_readonly("holes",
                             [](const EnvironmentData& e) {
                               py::list holes = polygon_rings(e.map.environment.polygon());
                               holes.attr("pop")(0);
                               return holes;
                             },
                             "Holes, a list of (n, 2) float64 arrays, clockwise, open")
      .def_property_readonly("area", [](const EnvironmentData& e) { return e.map.environment.area(); }, "Area of W, m^2")
      .def_property_readonly("bounds",
                             [](const EnvironmentData& e) {
                               const Vec2 lo = e.map.environment.min_corner(), hi = e.map.environment.max_corner();
                               return py::make_tuple(lo.x(), lo.y(), hi.x(), hi.y());
                             },
                             "(xmin, ymin, xmax, ymax), metres")
      .def_property_readonly("wkt", [](const EnvironmentData& e) { return io::to_wkt(e.map.environment.polygon()); },
                             "W as a WKT POLYGON (plan.json's environment_wkt)")
      .def("__repr__", [](const EnvironmentData& e) {
        return "<surecover.Environment " + e.map.name + " (" + e.format + "): " +
               std::to_string(e.map.environment.polygon().holes.size()) + " holes, area " +
               std::string(py::str(py::float_(e.map.environment.area()))) + " m^2>";
      });

  m.def("read_map",
        [](const std::filesystem::path& path, std::optional<double> cell_size, std::optional<double> simplify,
           const std::string& component, double radius) {
          return read_map(path, cell_size, simplify, component, radius);
        },
        py::arg("path"), py::kw_only(), py::arg("cell_size") = py::none(), py::arg("simplify") = py::none(),
        py::arg("component") = "largest", py::arg("radius") = 0.3,
        R"doc(
Reads a map as `surecover plan` does: our YAML map format, WKT, GeoJSON, a ROS map_server
YAML (with its PGM or PNG image) or a Moving AI .map, chosen by extension and content.

Grid maps become W with these settings (polygon formats ignore them):
  cell_size: metres per cell of a Moving AI map (required for .map files)
  simplify:  tolerance in metres (default min(0.05, radius / 2), or one cell when cells are larger than that and smaller than the radius); only free space is removed
  component: "largest" (the largest free component the robot fits in) or "containing:X,Y"
  radius:    the robot radius in metres the component must fit

Raises InputError (a ValueError) with the command's one-line message, naming the file.
)doc");
}

}  // namespace surecover::python
