// Purpose: a free/obstacle grid placed in the world: what the grid readers (ROS map_server,
// Moving AI) produce and grid_import turns into the environment W.
#pragma once

#include "planner/geometry/vec2.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace surecover::io {

struct GridCell {
  int col = 0;  // 0 = leftmost column
  int row = 0;  // 0 = bottom row (lowest y)
};

// Cell (col, row) covers [col, col + 1] x [row, row + 1] in grid units (cells); grid units
// map to metres by scaling with cell_size, rotating by yaw about (0, 0) and adding origin.
// Everything outside the grid counts as obstacle.
struct OccupancyGrid {
  int width = 0;                 // columns (along x)
  int height = 0;                // rows (along y)
  double cell_size = 1.0;        // metres per cell (> 0)
  Vec2 origin{0.0, 0.0};         // world position of the grid's lower-left corner, metres
  double yaw = 0.0;              // rotation of the grid about `origin`, radians CCW
  std::vector<std::uint8_t> free;  // width * height, index row * width + col: 1 free, 0 not

  bool is_free(int col, int row) const {
    return col >= 0 && row >= 0 && col < width && row < height &&
           free[static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
                static_cast<std::size_t>(col)] != 0;
  }
  // Grid units (cells, from the lower-left corner) -> world metres.
  Vec2 to_world(const Vec2& grid_point) const;
  // World metres -> grid units (the inverse of to_world).
  Vec2 to_grid(const Vec2& world_point) const;
  // The cell containing a world point (a point on a cell edge belongs to the cell above or
  // to the right); nullopt outside the grid.
  std::optional<GridCell> cell_at(const Vec2& world_point) const;
};

}  // namespace surecover::io
