// Purpose: connected components of a grid's free cells. Connectivity rule: two free cells
// are connected when they share an edge (4-connectivity); cells touching only at a corner
// are not connected through that corner.
#pragma once

#include "io/occupancy_grid.h"

#include <cstddef>
#include <vector>

namespace surecover::io {

struct GridComponent {
  std::size_t cells = 0;   // number of free cells
  GridCell first;          // its first cell in row-major order from the bottom row
  int min_col = 0, max_col = 0, min_row = 0, max_row = 0;  // bounding box, inclusive
  int largest_square = 0;  // side, in cells, of the largest all-free square block in it
};

struct GridComponents {
  std::vector<int> label;                 // per cell (row * width + col): component, -1 if not free
  std::vector<GridComponent> components;  // indexed by label, in order of their first cell
};

GridComponents label_components(const OccupancyGrid& grid);

}  // namespace surecover::io
