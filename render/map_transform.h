// Purpose: from map coordinates (metres, y up) to canvas coordinates (pixel units, y down):
// a uniform scale that fits a map's bounding box into a canvas rectangle.
#pragma once

#include "planner/geometry/polygon.h"
#include "render/canvas.h"

#include <vector>

namespace surecover::render {

struct Box {
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;  // x0 <= x1, y0 <= y1
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
};

// Bounding box of a polygon's outer ring (map units); throws std::invalid_argument when empty.
Box bounding_box(const Polygon& polygon);

class MapTransform {
 public:
  MapTransform() = default;
  // Fits `world` (metres) into `target` (canvas units), keeping the aspect ratio, centred.
  MapTransform(const Box& world, const Box& target);

  Point operator()(const Vec2& p) const { return {offset_x_ + p.x() * scale_, offset_y_ - p.y() * scale_}; }
  double scale() const { return scale_; }  // canvas units per metre

  // Every ring of the polygons (outer rings and holes), for Canvas::fill_polygon.
  std::vector<Path> rings(const MultiPolygon& polygons) const;
  std::vector<Path> rings(const Polygon& polygon) const;
  Path path(const std::vector<Vec2>& points) const;

 private:
  double scale_ = 1.0;
  double offset_x_ = 0.0;  // canvas x of map x = 0
  double offset_y_ = 0.0;  // canvas y of map y = 0
};

}  // namespace surecover::render
