// Purpose: polygon offsetting by Clipper's ClipperOffset on integer coordinates.
#include "planner/geometry/polygon_offset.h"

#include "planner/geometry/clipper_paths.h"

#include <algorithm>
#include <cmath>

namespace surecover {

MultiPolygon offset_polygon(const Polygon& polygon, double distance, double chord_error) {
  if (polygon.outer.size() < 3) return {};
  Vec2 lo = polygon.outer.front(), hi = lo;
  for (const Vec2& v : polygon.outer) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  const Vec2 margin(std::max(0.0, distance), std::max(0.0, distance));
  const clipper::IntegerFrame frame = clipper::frame_for(lo - margin, hi + margin);
  ClipperLib::Paths paths;
  paths.push_back(clipper::to_path(polygon.outer, false, frame));
  for (const Ring& h : polygon.holes) paths.push_back(clipper::to_path(h, true, frame));
  ClipperLib::ClipperOffset offset(/*miter limit, unused by round joins*/ 2.0, chord_error * frame.scale);
  offset.AddPaths(paths, ClipperLib::jtRound, ClipperLib::etClosedPolygon);
  ClipperLib::PolyTree tree;
  offset.Execute(tree, distance * frame.scale);
  if (clipper::touches_itself(tree)) {  // rings touching themselves are invalid for Boost
    ClipperLib::Paths touching;
    ClipperLib::PolyTreeToPaths(tree, touching);
    clipper::execute_valid(ClipperLib::ctUnion, [&](ClipperLib::Clipper& c) { c.AddPaths(touching, ClipperLib::ptSubject, true); }, tree);
  }
  MultiPolygon out;
  clipper::collect(tree, frame, out);
  return out;
}

}  // namespace surecover
