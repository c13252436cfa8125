// Purpose: grid decomposition of even-odd fills.
#include "render/cell_fill.h"

#include <algorithm>
#include <cmath>

namespace surecover::render {
namespace {

// One Sutherland-Hodgman pass against the half-plane coordinate(axis) <= limit (keep_below)
// or >= limit.
Path clip_half(const Path& in, int axis, double limit, bool keep_below) {
  Path out;
  if (in.empty()) return out;
  out.reserve(in.size() + 4);
  const auto coord = [axis](const Point& p) { return axis == 0 ? p.x : p.y; };
  const auto inside = [&](const Point& p) { return keep_below ? coord(p) <= limit : coord(p) >= limit; };
  const auto cut = [&](const Point& a, const Point& b) {
    const double t = (limit - coord(a)) / (coord(b) - coord(a));
    return axis == 0 ? Point{limit, a.y + (b.y - a.y) * t} : Point{a.x + (b.x - a.x) * t, limit};
  };
  Point prev = in.back();
  bool prev_in = inside(prev);
  for (const Point& cur : in) {
    const bool cur_in = inside(cur);
    if (cur_in != prev_in) out.push_back(cut(prev, cur));
    if (cur_in) out.push_back(cur);
    prev = cur;
    prev_in = cur_in;
  }
  return out;
}

}  // namespace

Path clip_ring(const Path& ring, const Box& box) {
  Path p = clip_half(ring, 0, box.x0, false);
  p = clip_half(p, 0, box.x1, true);
  p = clip_half(p, 1, box.y0, false);
  return clip_half(p, 1, box.y1, true);
}

CellFill split_into_cells(const std::vector<Path>& rings, double cell, const Box& bounds) {
  CellFill out;
  // Grid range: the rings' bounding box within `bounds`, in whole cells.
  double min_x = bounds.x1, min_y = bounds.y1, max_x = bounds.x0, max_y = bounds.y0;
  for (const Path& r : rings)
    for (const Point& p : r) {
      min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x);
      min_y = std::min(min_y, p.y), max_y = std::max(max_y, p.y);
    }
  min_x = std::max(min_x, bounds.x0), max_x = std::min(max_x, bounds.x1);
  min_y = std::max(min_y, bounds.y0), max_y = std::min(max_y, bounds.y1);
  if (!(min_x < max_x && min_y < max_y)) return out;
  const long cx0 = static_cast<long>(std::floor(min_x / cell)), cy0 = static_cast<long>(std::floor(min_y / cell));
  const long nx = static_cast<long>(std::floor(max_x / cell)) - cx0 + 1;
  const long ny = static_cast<long>(std::floor(max_y / cell)) - cy0 + 1;
  const auto cell_box = [&](long i, long j) {
    return Box{(cx0 + i) * cell, (cy0 + j) * cell, (cx0 + i + 1) * cell, (cy0 + j + 1) * cell};
  };

  // Cells each edge passes through (closed cells: an edge on a border marks both sides).
  std::vector<char> crossed(static_cast<std::size_t>(nx * ny), 0);
  const auto mark_row = [&](long j, double xa, double xb) {
    if (j < 0 || j >= ny) return;
    const long i0 = std::max(0L, static_cast<long>(std::floor(std::min(xa, xb) / cell)) - cx0);
    const long i1 = std::min(nx - 1, static_cast<long>(std::floor(std::max(xa, xb) / cell)) - cx0);
    for (long i = i0; i <= i1; ++i) crossed[static_cast<std::size_t>(j * nx + i)] = 1;
  };
  for (const Path& r : rings) {
    for (std::size_t k = 0; k < r.size(); ++k) {
      const Point a = r[k], b = r[(k + 1) % r.size()];
      const long j0 = static_cast<long>(std::floor(std::min(a.y, b.y) / cell)) - cy0;
      const long j1 = static_cast<long>(std::floor(std::max(a.y, b.y) / cell)) - cy0;
      if (j0 == j1 || a.y == b.y) {
        for (long j = j0; j <= j1; ++j) mark_row(j, a.x, b.x);
        continue;
      }
      // x of the edge at height y, clamped to the edge.
      const auto x_at = [&](double y) {
        const double t = std::clamp((y - a.y) / (b.y - a.y), 0.0, 1.0);
        return a.x + (b.x - a.x) * t;
      };
      for (long j = std::max(0L, j0); j <= std::min(ny - 1, j1); ++j)
        mark_row(j, x_at((cy0 + j) * cell), x_at((cy0 + j + 1) * cell));
    }
  }

  std::vector<double> crossings;
  std::vector<Path> strip_pieces;
  std::vector<std::pair<double, double>> strip_spans;  // x range of each strip piece
  for (long j = 0; j < ny; ++j) {
    // Uncrossed cells are wholly inside or outside: the parity of the rings' crossings to
    // the left of the cell's centre on its centre line decides.
    const double yc = (cy0 + j + 0.5) * cell;
    crossings.clear();
    for (const Path& r : rings)
      for (std::size_t k = 0; k < r.size(); ++k) {
        const Point a = r[k], b = r[(k + 1) % r.size()];
        if ((a.y > yc) != (b.y > yc)) crossings.push_back(a.x + (b.x - a.x) * (yc - a.y) / (b.y - a.y));
      }
    std::sort(crossings.begin(), crossings.end());
    long run_start = -1;
    const auto close_run = [&](long end) {
      if (run_start >= 0) {
        const Box a = cell_box(run_start, j), b = cell_box(end - 1, j);
        out.inside.push_back({std::max(a.x0, bounds.x0), std::max(a.y0, bounds.y0), std::min(b.x1, bounds.x1),
                              std::min(b.y1, bounds.y1)});
      }
      run_start = -1;
    };
    bool row_crossed = false;
    for (long i = 0; i < nx; ++i) {
      if (crossed[static_cast<std::size_t>(j * nx + i)]) {
        close_run(i);
        row_crossed = true;
        continue;
      }
      const double xc = (cx0 + i + 0.5) * cell;
      const auto left = std::lower_bound(crossings.begin(), crossings.end(), xc) - crossings.begin();
      if (left % 2 == 1) {
        if (run_start < 0) run_start = i;
      } else {
        close_run(i);
      }
    }
    close_run(nx);
    if (!row_crossed) continue;

    // Crossed cells: clip the rings to the row's strip, then each strip piece to its cells.
    const Box strip{cx0 * cell, (cy0 + j) * cell, (cx0 + nx) * cell, (cy0 + j + 1) * cell};
    strip_pieces.clear();
    strip_spans.clear();
    for (const Path& r : rings) {
      if (r.size() < 3) continue;
      Path p = clip_half(clip_half(r, 1, strip.y0, false), 1, strip.y1, true);
      if (p.size() < 3) continue;
      const auto by_x = [](const Point& a, const Point& b) { return a.x < b.x; };
      const auto [lo, hi] = std::minmax_element(p.begin(), p.end(), by_x);
      strip_spans.emplace_back(lo->x, hi->x);
      strip_pieces.push_back(std::move(p));
    }
    for (long i = 0; i < nx; ++i) {
      if (!crossed[static_cast<std::size_t>(j * nx + i)]) continue;
      const Box c = cell_box(i, j);
      out.crossed.push_back(c);
      for (std::size_t k = 0; k < strip_pieces.size(); ++k) {
        if (strip_spans[k].second < c.x0 || strip_spans[k].first > c.x1) continue;  // wholly beside the cell
        Path p = clip_half(clip_half(strip_pieces[k], 0, c.x0, false), 0, c.x1, true);
        if (p.size() >= 3) out.pieces.push_back(std::move(p));
      }
    }
  }
  return out;
}

}  // namespace surecover::render
