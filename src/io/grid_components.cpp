// Purpose: flood-fill labelling of 4-connected free cells, with the statistics that choose
// a component (size, bounding box, largest free square).
#include "io/grid_components.h"

#include <algorithm>

namespace surecover::io {

GridComponents label_components(const OccupancyGrid& grid) {
  const int w = grid.width;
  const int h = grid.height;
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  GridComponents out;
  out.label.assign(n, -1);
  std::vector<std::size_t> stack;
  for (std::size_t start = 0; start < n; ++start) {
    if (!grid.free[start] || out.label[start] >= 0) continue;
    const int id = static_cast<int>(out.components.size());
    GridComponent c;
    c.first = {static_cast<int>(start % w), static_cast<int>(start / w)};
    c.min_col = c.max_col = c.first.col;
    c.min_row = c.max_row = c.first.row;
    out.label[start] = id;
    stack.push_back(start);
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      const int col = static_cast<int>(i % w);
      const int row = static_cast<int>(i / w);
      ++c.cells;
      c.min_col = std::min(c.min_col, col);
      c.max_col = std::max(c.max_col, col);
      c.min_row = std::min(c.min_row, row);
      c.max_row = std::max(c.max_row, row);
      const auto visit = [&](int nc, int nr) {
        if (nc < 0 || nr < 0 || nc >= w || nr >= h) return;
        const std::size_t j = static_cast<std::size_t>(nr) * w + nc;
        if (grid.free[j] && out.label[j] < 0) {
          out.label[j] = id;
          stack.push_back(j);
        }
      };
      visit(col + 1, row);
      visit(col - 1, row);
      visit(col, row + 1);
      visit(col, row - 1);
    }
    out.components.push_back(c);
  }
  // Largest all-free square ending at each cell (its upper-right corner), one row at a time:
  // side(r, c) = 1 + min(side(r-1, c), side(r, c-1), side(r-1, c-1)). A square of free
  // cells is 4-connected, so it lies in one component.
  std::vector<int> previous(static_cast<std::size_t>(w), 0);
  std::vector<int> current(static_cast<std::size_t>(w), 0);
  for (int row = 0; row < h; ++row) {
    for (int col = 0; col < w; ++col) {
      const std::size_t i = static_cast<std::size_t>(row) * w + col;
      if (!grid.free[i]) {
        current[col] = 0;
        continue;
      }
      const int side = col == 0 ? 1 : 1 + std::min({previous[col], current[col - 1], previous[col - 1]});
      current[col] = side;
      GridComponent& c = out.components[static_cast<std::size_t>(out.label[i])];
      c.largest_square = std::max(c.largest_square, side);
    }
    std::swap(previous, current);
  }
  return out;
}

}  // namespace surecover::io
