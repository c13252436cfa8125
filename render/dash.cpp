// Purpose: polyline dashing.
#include "render/dash.h"

#include <cmath>

namespace surecover::render {

std::vector<Path> dash_polyline(const Path& points, double on, double off, bool closed) {
  std::vector<Path> dashes;
  if (points.size() < 2 || !(on > 0.0)) return dashes;
  if (!(off > 0.0)) {
    Path whole = points;
    if (closed) whole.push_back(points.front());
    dashes.push_back(std::move(whole));
    return dashes;
  }
  bool drawing = true;
  double left = on;  // length left in the current dash or gap
  dashes.push_back({points.front()});
  const std::size_t n = points.size();
  const std::size_t segments = closed ? n : n - 1;
  for (std::size_t i = 0; i < segments; ++i) {
    Point a = points[i];
    const Point b = points[(i + 1) % n];
    double length = std::hypot(b.x - a.x, b.y - a.y);
    while (length > 0.0) {
      const double step = std::min(left, length);
      const double t = step / length;
      const Point p{a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t};
      if (drawing) dashes.back().push_back(p);
      a = p;
      length -= step;
      left -= step;
      if (left <= 0.0) {
        drawing = !drawing;
        left = drawing ? on : off;
        if (drawing) dashes.push_back({p});
      }
    }
  }
  std::erase_if(dashes, [](const Path& d) { return d.size() < 2; });
  return dashes;
}

}  // namespace surecover::render
