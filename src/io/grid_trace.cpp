// Purpose: boundary tracing of a grid component along cell edges (component on the left).
#include "io/grid_trace.h"

#include <array>
#include <stdexcept>

namespace surecover::io {
namespace {

// Directions: 0 +x, 1 +y, 2 -x, 3 -y; turning left is +1, right is +3 (mod 4).
constexpr std::array<int, 4> kDx = {1, 0, -1, 0};
constexpr std::array<int, 4> kDy = {0, 1, 0, -1};

class Tracer {
 public:
  Tracer(const GridComponents& components, int width, int height, int id)
      : label_(components.label), w_(width), h_(height), id_(id),
        h_seen_(static_cast<std::size_t>(width) * (height + 1), 0),
        v_seen_(static_cast<std::size_t>(width + 1) * height, 0) {}

  bool in(int col, int row) const {
    return col >= 0 && row >= 0 && col < w_ && row < h_ &&
           label_[static_cast<std::size_t>(row) * w_ + col] == id_;
  }

  // Horizontal edge y = row, x in [col, col + 1]: a boundary edge when exactly one of the
  // cells above and below is in the component.
  bool horizontal_boundary(int col, int row) const { return in(col, row) != in(col, row - 1); }
  bool horizontal_seen(int col, int row) const { return h_seen_[static_cast<std::size_t>(row) * w_ + col] != 0; }

  // The ring through the horizontal boundary edge (col, row).
  Ring trace(int col, int row) {
    int x = in(col, row) ? col : col + 1;  // component above: walk +x; below: walk -x
    int y = row;
    int d = in(col, row) ? 0 : 2;
    const int start_x = x, start_y = y, start_d = d;
    Ring ring;
    while (true) {
      mark(x, y, d);
      x += kDx[d];
      y += kDy[d];
      const int next = next_direction(x, y, d);
      if (next != d) ring.push_back(Vec2(x, y));
      d = next;
      if (x == start_x && y == start_y && d == start_d) break;
    }
    return ring;
  }

 private:
  // The edge leaving (x, y) in direction d, marked as traced.
  void mark(int x, int y, int d) {
    switch (d) {
      case 0: h_seen_[static_cast<std::size_t>(y) * w_ + x] = 1; break;
      case 2: h_seen_[static_cast<std::size_t>(y) * w_ + (x - 1)] = 1; break;
      case 1: v_seen_[static_cast<std::size_t>(y) * (w_ + 1) + x] = 1; break;
      default: v_seen_[static_cast<std::size_t>(y - 1) * (w_ + 1) + x] = 1; break;
    }
  }

  // Arrived at vertex (x, y) moving in direction d, with the component behind-left and not
  // behind-right. The cells around the vertex: NE (x, y), NW (x-1, y), SW (x-1, y-1),
  // SE (x, y-1); ahead-left and ahead-right depend on d.
  int next_direction(int x, int y, int d) const {
    bool left = false, right = false;
    switch (d) {
      case 0: left = in(x, y); right = in(x, y - 1); break;
      case 1: left = in(x - 1, y); right = in(x, y); break;
      case 2: left = in(x - 1, y - 1); right = in(x - 1, y); break;
      default: left = in(x, y - 1); right = in(x - 1, y - 1); break;
    }
    if (left && !right) return d;            // straight on
    if (!left && !right) return (d + 1) % 4;  // around a convex corner of the component
    return (d + 3) % 4;  // a reflex corner, or a diagonal pinch (!left && right): turn towards
                         // the obstacle being followed, leaving the other side to another ring
  }

  const std::vector<int>& label_;
  int w_, h_, id_;
  std::vector<unsigned char> h_seen_;  // traced horizontal edges, (width) x (height + 1)
  std::vector<unsigned char> v_seen_;  // traced vertical edges, (width + 1) x height
};

}  // namespace

Polygon trace_component(const GridComponents& components, int width, int height, int id) {
  if (id < 0 || static_cast<std::size_t>(id) >= components.components.size())
    throw std::out_of_range("trace_component: no component " + std::to_string(id));
  const GridComponent& c = components.components[static_cast<std::size_t>(id)];
  Tracer tracer(components, width, height, id);
  Polygon polygon;
  bool have_outer = false;
  // Every ring has horizontal edges, so scanning them finds every ring; the first edge met
  // (lowest row) is on the outer ring, which is the only counter-clockwise one.
  for (int row = c.min_row; row <= c.max_row + 1; ++row) {
    for (int col = c.min_col; col <= c.max_col; ++col) {
      if (!tracer.horizontal_boundary(col, row) || tracer.horizontal_seen(col, row)) continue;
      Ring ring = tracer.trace(col, row);
      if (!have_outer) {
        polygon.outer = std::move(ring);
        have_outer = true;
      } else {
        polygon.holes.push_back(std::move(ring));
      }
    }
  }
  return polygon;
}

}  // namespace surecover::io
