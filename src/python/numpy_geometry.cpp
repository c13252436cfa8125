// Purpose: conversions between the planner's geometry and numpy arrays (numpy_geometry.h).
#include "python/numpy_geometry.h"

namespace surecover::python {
namespace py = pybind11;

namespace {

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

std::string shape_text(const py::array& a) {
  std::string text = "(";
  for (py::ssize_t d = 0; d < a.ndim(); ++d) text += (d ? ", " : "") + std::to_string(a.shape(d));
  return text + (a.ndim() == 1 ? ",)" : ")");
}

// `value` as a float64 array, or a type_error naming `name` and what was `expected`.
DoubleArray float_array(py::handle value, const std::string& name, const std::string& expected) {
  DoubleArray a = DoubleArray::ensure(value);  // empty (error cleared) when numpy cannot convert
  if (!a) {
    throw py::type_error(name + ": expected " + expected + ", got " + std::string(py::str(py::type::handle_of(value).attr("__name__"))));
  }
  return a;
}

}  // namespace

py::array_t<double> point_array(const Vec2& point) {
  py::array_t<double> out(2);
  out.mutable_at(0) = point.x();
  out.mutable_at(1) = point.y();
  return out;
}

py::array_t<double> ring_array(const Ring& ring) {
  py::array_t<double> out({static_cast<py::ssize_t>(ring.size()), py::ssize_t{2}});
  auto a = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < ring.size(); ++i) {
    a(static_cast<py::ssize_t>(i), 0) = ring[i].x();
    a(static_cast<py::ssize_t>(i), 1) = ring[i].y();
  }
  return out;
}

py::list polygon_rings(const Polygon& polygon) {
  py::list rings;
  rings.append(ring_array(polygon.outer));
  for (const Ring& hole : polygon.holes) rings.append(ring_array(hole));
  return rings;
}

py::list multipolygon_rings(const MultiPolygon& polygons) {
  py::list out;
  for (const Polygon& p : polygons) out.append(polygon_rings(p));
  return out;
}

Ring ring_from(py::handle value, const std::string& name) {
  const std::string expected = "an (n, 2) array of x, y in metres";
  const DoubleArray a = float_array(value, name, expected);
  if (a.ndim() != 2 || a.shape(1) != 2)
    throw py::type_error(name + ": expected " + expected + ", got shape " + shape_text(a));
  Ring ring;
  const auto v = a.unchecked<2>();
  for (py::ssize_t i = 0; i < v.shape(0); ++i) ring.emplace_back(v(i, 0), v(i, 1));
  return ring;
}

Vec2 point_from(py::handle value, const std::string& name) {
  const std::string expected = "a point (x, y) in metres";
  const DoubleArray a = float_array(value, name, expected);
  if (a.ndim() != 1 || a.shape(0) != 2) throw py::type_error(name + ": expected " + expected + ", got shape " + shape_text(a));
  return {a.at(0), a.at(1)};
}

}  // namespace surecover::python
