// Purpose: the grid import pipeline: component choice (with the robot-size test), boundary
// tracing, one-sided simplification, conversion to metres.
#include "io/grid_import.h"

#include "io/grid_components.h"
#include "io/grid_trace.h"
#include "io/inside_simplify.h"
#include "io/reachable_region.h"
#include "io/number_format.h"
#include "planner/geometry/boost_geometry.h"

#include <boost/geometry/algorithms/area.hpp>
#include <boost/geometry/algorithms/buffer.hpp>
#include <boost/geometry/strategies/agnostic/buffer_distance_symmetric.hpp>
#include <boost/geometry/strategies/cartesian/buffer_end_round.hpp>
#include <boost/geometry/strategies/cartesian/buffer_join_round.hpp>
#include <boost/geometry/strategies/cartesian/buffer_point_circle.hpp>
#include <boost/geometry/strategies/cartesian/buffer_side_straight.hpp>
#include <boost/geometry/strategies/strategies.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <sstream>

namespace surecover::io {
namespace {

namespace bg = boost::geometry;

std::size_t vertex_count(const Polygon& p) {
  std::size_t n = p.outer.size();
  for (const Ring& h : p.holes) n += h.size();
  return n;
}

// Whether a disk of `radius` cells fits in component `id`: cheap bounds first (area,
// bounding box, an all-free square of side 2 r), then the erosion of the traced polygon.
bool robot_fits(const GridComponents& components, int width, int height, int id, double radius) {
  if (radius <= 0.0) return true;
  const GridComponent& c = components.components[static_cast<std::size_t>(id)];
  if (static_cast<double>(c.cells) < std::numbers::pi * radius * radius) return false;
  if (c.max_col - c.min_col + 1 < 2.0 * radius || c.max_row - c.min_row + 1 < 2.0 * radius) return false;
  if (c.largest_square >= 2.0 * radius) return true;
  const bgx::Polygon traced = bgx::to_boost(trace_component(components, width, height, id));
  bgx::MultiPolygon eroded;
  bg::buffer(traced, eroded, bg::strategy::buffer::distance_symmetric<double>(-radius),
             bg::strategy::buffer::side_straight(), bg::strategy::buffer::join_round(32),
             bg::strategy::buffer::end_round(32), bg::strategy::buffer::point_circle(32));
  return bg::area(eroded) > 0.0;
}

std::string metres(double v) { return format_double(v) + " m"; }

// Areas in messages: 6 significant digits (cell areas like 0.0025 m^2 sum up inexactly).
std::string square_metres(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v << " m^2";
  return s.str();
}

}  // namespace

double default_simplify(double cell_size, double robot_radius) {
  const double usual = robot_radius > 0.0 ? std::min(0.05, robot_radius / 2.0) : 0.05;
  return robot_radius > 0.0 && cell_size > usual && cell_size < robot_radius ? cell_size : usual;
}

GridImport import_grid(const OccupancyGrid& grid, const GridImportOptions& options) {
  if (grid.width <= 0 || grid.height <= 0 ||
      grid.free.size() != static_cast<std::size_t>(grid.width) * static_cast<std::size_t>(grid.height))
    throw GeometryError("the grid is empty or its cells do not match its size");
  if (!(grid.cell_size > 0.0) || !std::isfinite(grid.cell_size))
    throw GeometryError("the cell size must be a positive number of metres");
  const double simplify = options.simplify ? *options.simplify : default_simplify(grid.cell_size, options.robot_radius);
  if (!(simplify >= 0.0) || !std::isfinite(simplify))
    throw GeometryError("simplify tolerance must be a non-negative number of metres");
  if (!(options.robot_radius >= 0.0) || !std::isfinite(options.robot_radius))
    throw GeometryError("robot radius must be a non-negative number of metres");
  if (options.robot_radius > 0.0 && simplify >= options.robot_radius)
    throw GeometryError("simplify tolerance " + metres(simplify) + " must be smaller than the robot radius " +
                        metres(options.robot_radius));
  GridImport out;
  GridImportReport& r = out.report;
  r.width = grid.width;
  r.height = grid.height;
  r.cell_size = grid.cell_size;
  r.simplify = simplify;
  r.free_cells = static_cast<std::size_t>(std::count(grid.free.begin(), grid.free.end(), std::uint8_t{1}));
  if (r.free_cells == 0) throw GeometryError("the map has no free cell");
  const GridComponents components = label_components(grid);
  r.components = components.components.size();
  const double cell_area = grid.cell_size * grid.cell_size;
  const double radius_cells = options.robot_radius / grid.cell_size;

  if (options.containing) {
    const Vec2 p = *options.containing;
    const std::string where = "(" + format_double(p.x()) + ", " + format_double(p.y()) + ")";
    const std::optional<GridCell> cell = grid.cell_at(p);
    if (!cell) throw GeometryError("component containing " + where + ": the point is outside the map");
    const int id = components.label[static_cast<std::size_t>(cell->row) * grid.width + cell->col];
    if (id < 0)
      throw GeometryError("component containing " + where + ": the point is in an obstacle or unknown cell (column " +
                          std::to_string(cell->col) + ", row " + std::to_string(cell->row) + " from the bottom)");
    if (!robot_fits(components, grid.width, grid.height, id, radius_cells))
      throw GeometryError("component containing " + where + " (" + std::to_string(components.components[id].cells) +
                          " cells) is too small for the robot: no disk of radius " + metres(options.robot_radius) +
                          " fits in it");
    r.chosen = id;
  } else {
    std::vector<int> order(components.components.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return components.components[a].cells > components.components[b].cells;
    });
    for (const int id : order) {
      if (robot_fits(components, grid.width, grid.height, id, radius_cells)) {
        r.chosen = id;
        break;
      }
      ++r.too_small;
    }
    if (r.chosen < 0)
      throw GeometryError("no free component large enough for the robot: no disk of radius " +
                          metres(options.robot_radius) + " fits in any of the " + std::to_string(r.components) +
                          " components (the largest has " + std::to_string(components.components[order[0]].cells) +
                          " cells, " + square_metres(components.components[order[0]].cells * cell_area) + ")");
  }
  r.chosen_cells = components.components[static_cast<std::size_t>(r.chosen)].cells;
  r.free_area = static_cast<double>(r.chosen_cells) * cell_area;

  // Simplified in grid units (exact one-sided tests), checked and put together in metres:
  // scaling, rotating and shifting keep the shape and vertices shared by two rings (touching
  // points) map to the same point, but a vertex that only touches another ring's edge may
  // cross it after rounding, so validity must be judged on the coordinates the planner gets.
  const Polygon traced = trace_component(components, grid.width, grid.height, r.chosen);
  r.holes_traced = traced.holes.size();
  r.vertices_traced = vertex_count(traced);
  r.faces_traced = r.vertices_traced;  // a closed ring has as many edges as vertices
  const InsideSimplification simplified = simplify_inside(traced, simplify / grid.cell_size,
                                                          [&](const Vec2& v) { return grid.to_world(v); });
  r.pieces_dropped = simplified.pieces_dropped;
  r.dropped_area = simplified.dropped_area;
  out.polygon = simplified.polygon;
  // The robot's own component: free space it can never reach (behind gaps narrower than the
  // robot, however the cells connect) is cut off, as no plan could cover it.
  if (options.robot_radius > 0.0) {
    const ReachableRegion reach = reachable_region(out.polygon, options.robot_radius, options.containing);
    if (reach.components == 0)
      throw GeometryError("no disk of radius " + metres(options.robot_radius) +
                          " fits in the chosen component once simplified (tolerance " + metres(simplify) +
                          "): use a smaller --simplify");
    r.reachable_components = reach.components;
    r.unreachable_area = reach.dropped_area;
    out.polygon = reach.polygon;
  }
  r.holes = out.polygon.holes.size();
  r.vertices = vertex_count(out.polygon);
  r.faces = r.vertices;
  r.area = area(out.polygon);
  return out;
}

}  // namespace surecover::io
