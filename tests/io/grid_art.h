// Purpose: test helper: occupancy grids drawn as text ('.' free, '#' obstacle, first line at
// the top), and checks of an imported polygon against its grid.
#pragma once

#include "io/occupancy_grid.h"
#include "planner/geometry/polygon.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace surecover::testing {

inline io::OccupancyGrid grid_from_art(const std::vector<std::string>& rows, double cell_size = 1.0,
                                       Vec2 origin = {0.0, 0.0}) {
  io::OccupancyGrid g;
  g.height = static_cast<int>(rows.size());
  g.width = rows.empty() ? 0 : static_cast<int>(rows[0].size());
  g.cell_size = cell_size;
  g.origin = origin;
  g.free.assign(static_cast<std::size_t>(g.width) * g.height, 0);
  for (int r = 0; r < g.height; ++r) {
    if (static_cast<int>(rows[r].size()) != g.width) throw std::invalid_argument("ragged grid art");
    for (int c = 0; c < g.width; ++c)
      g.free[static_cast<std::size_t>(g.height - 1 - r) * g.width + c] = rows[r][c] == '.' ? 1 : 0;
  }
  return g;
}

// Point in polygon (even-odd over all rings); points on an edge count as outside. Written
// here, independently of the code under test.
inline bool strictly_inside(const Polygon& p, const Vec2& x) {
  bool inside = false;
  const auto ring = [&](const Ring& r) {
    for (std::size_t i = 0, j = r.size() - 1; i < r.size(); j = i++) {
      const Vec2& a = r[i];
      const Vec2& b = r[j];
      if ((a.y() > x.y()) != (b.y() > x.y()) &&
          x.x() < (b.x() - a.x()) * (x.y() - a.y()) / (b.y() - a.y()) + a.x())
        inside = !inside;
    }
  };
  ring(p.outer);
  for (const Ring& h : p.holes) ring(h);
  return inside;
}

// Number of obstacle (not free) cells of `grid` whose centre lies inside `p` (metres).
// Points of obstacle (or unknown) cells strictly inside `p`: a lattice of per_side x per_side
// points at the centres of each cell's sub-squares (1: the cell centres). An oracle that needs
// no set operation (Boost.Geometry's difference mis-measures some rings touching at a vertex).
inline std::size_t obstacle_points_inside(const io::OccupancyGrid& grid, const Polygon& p, int per_side) {
  Vec2 lo = p.outer.front(), hi = p.outer.front();
  for (const Vec2& v : p.outer) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  std::size_t count = 0;
  for (int r = 0; r < grid.height; ++r)
    for (int c = 0; c < grid.width; ++c) {
      if (grid.is_free(c, r)) continue;
      for (int i = 0; i < per_side; ++i)
        for (int j = 0; j < per_side; ++j) {
          const Vec2 point = grid.to_world(Vec2(c + (i + 0.5) / per_side, r + (j + 0.5) / per_side));
          if (point.x() < lo.x() || point.y() < lo.y() || point.x() > hi.x() || point.y() > hi.y()) continue;
          if (strictly_inside(p, point)) ++count;
        }
    }
  return count;
}

inline std::size_t obstacle_centres_inside(const io::OccupancyGrid& grid, const Polygon& p) {
  return obstacle_points_inside(grid, p, 1);
}

}  // namespace surecover::testing
