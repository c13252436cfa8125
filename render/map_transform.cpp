// Purpose: map-to-canvas transform.
#include "render/map_transform.h"

#include <algorithm>
#include <stdexcept>

namespace surecover::render {

Box bounding_box(const Polygon& polygon) {
  if (polygon.outer.empty()) throw std::invalid_argument("empty map polygon");
  Box b{polygon.outer[0].x(), polygon.outer[0].y(), polygon.outer[0].x(), polygon.outer[0].y()};
  for (const Vec2& p : polygon.outer) {
    b.x0 = std::min(b.x0, p.x()), b.x1 = std::max(b.x1, p.x());
    b.y0 = std::min(b.y0, p.y()), b.y1 = std::max(b.y1, p.y());
  }
  return b;
}

MapTransform::MapTransform(const Box& world, const Box& target) {
  const double w = std::max(world.width(), 1e-12), h = std::max(world.height(), 1e-12);
  scale_ = std::min(target.width() / w, target.height() / h);
  // Centre the map in the target; y flips (canvas y grows downwards).
  const double left = target.x0 + (target.width() - w * scale_) / 2.0;
  const double top = target.y0 + (target.height() - h * scale_) / 2.0;
  offset_x_ = left - world.x0 * scale_;
  offset_y_ = top + world.y1 * scale_;
}

std::vector<Path> MapTransform::rings(const MultiPolygon& polygons) const {
  std::vector<Path> out;
  for (const Polygon& p : polygons) {
    std::vector<Path> some = rings(p);
    for (Path& r : some) out.push_back(std::move(r));
  }
  return out;
}

std::vector<Path> MapTransform::rings(const Polygon& polygon) const {
  std::vector<Path> out;
  out.push_back(path(polygon.outer));
  for (const Ring& h : polygon.holes) out.push_back(path(h));
  return out;
}

Path MapTransform::path(const std::vector<Vec2>& points) const {
  Path out;
  out.reserve(points.size());
  for (const Vec2& p : points) out.push_back((*this)(p));
  return out;
}

}  // namespace surecover::render
