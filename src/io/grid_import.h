// Purpose: from an occupancy grid to the polygon of W: choose one free component, trace it
// along cell edges, simplify it without adding free space, and say what was done.
#pragma once

#include "io/occupancy_grid.h"
#include "planner/geometry/polygon.h"

#include <cstddef>
#include <optional>

namespace surecover::io {

struct GridImportOptions {
  // A world point (metres) in the wanted component; default: the largest component (by
  // area) that the robot fits in.
  std::optional<Vec2> containing;
  // Metres: tolerance of the one-sided simplification and of the straight walls; 0: exact
  // cells; none: default_simplify(the grid's cell size, robot_radius).
  std::optional<double> simplify;
  double robot_radius = 0.3;   // metres: components no disk of this radius fits in are specks; 0: none
};

// The default tolerance: 0.05 m, or half the robot radius if that is smaller; but one cell
// when the cells are larger than that and smaller than the radius (a staircase of steps one
// cell long is straightened only by a tolerance of about a cell, and every passage it may
// close, narrower than twice the tolerance, is narrower than the robot). Metres.
double default_simplify(double cell_size, double robot_radius);

struct GridImportReport {
  int width = 0, height = 0;    // cells
  double cell_size = 0.0;       // metres
  std::size_t free_cells = 0;   // in the whole grid
  std::size_t components = 0;   // 4-connected free components
  std::size_t too_small = 0;    // components larger than the chosen one that the robot does not fit in
  int chosen = -1;              // index of the chosen component (row-major order of first cells)
  std::size_t chosen_cells = 0;
  double free_area = 0.0;       // m^2: the chosen component's cells, = area of the traced polygon
  std::size_t holes_traced = 0, vertices_traced = 0;  // traced polygon (corner vertices)
  std::size_t holes = 0, vertices = 0;                // result
  double area = 0.0;            // m^2: area of the result
  double simplify = 0.0;        // metres, the tolerance used
  int pieces_dropped = 0;       // pieces cut off by simplification and dropped
  double dropped_area = 0.0;    // m^2
  std::size_t faces_traced = 0, faces = 0;  // walls (edges) before and after simplification
  int reachable_components = 1; // components of C the robot could start in
  double unreachable_area = 0.0;  // m^2 of free space no position of the robot's component reaches
};

struct GridImport {
  Polygon polygon;  // metres, outer ring CCW, holes CW, valid
  GridImportReport report;
};

// Throws GeometryError (one line, no file name) when the grid has no free cell, no
// component the robot fits in, when `containing` is outside the grid, on an obstacle cell
// or in a component too small for the robot, and for a negative or too large tolerance
// (it must be below the robot radius: simplification may then cut off only pieces behind
// passages the robot cannot pass).
GridImport import_grid(const OccupancyGrid& grid, const GridImportOptions& options);

}  // namespace surecover::io
