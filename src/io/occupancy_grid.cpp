// Purpose: placement of an occupancy grid in the world (grid units <-> metres).
#include "io/occupancy_grid.h"

#include <cmath>

namespace surecover::io {

Vec2 OccupancyGrid::to_world(const Vec2& grid_point) const {
  const Vec2 scaled = grid_point * cell_size;
  if (yaw == 0.0) return origin + scaled;  // exact for the usual unrotated maps
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  return origin + Vec2(c * scaled.x() - s * scaled.y(), s * scaled.x() + c * scaled.y());
}

Vec2 OccupancyGrid::to_grid(const Vec2& world_point) const {
  const Vec2 d = world_point - origin;
  if (yaw == 0.0) return d / cell_size;
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  return Vec2(c * d.x() + s * d.y(), -s * d.x() + c * d.y()) / cell_size;
}

std::optional<GridCell> OccupancyGrid::cell_at(const Vec2& world_point) const {
  const Vec2 g = to_grid(world_point);
  if (!std::isfinite(g.x()) || !std::isfinite(g.y())) return std::nullopt;
  const double col = std::floor(g.x());
  const double row = std::floor(g.y());
  if (col < 0.0 || row < 0.0 || col >= width || row >= height) return std::nullopt;
  return GridCell{static_cast<int>(col), static_cast<int>(row)};
}

}  // namespace surecover::io
