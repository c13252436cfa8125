// Purpose: polygon intersection by Clipper on integer coordinates.
#include "planner/geometry/polygon_intersection.h"

#include "planner/geometry/clipper_paths.h"

namespace surecover {

MultiPolygon intersect_polygons(const Polygon& a, const MultiPolygon& b) {
  if (a.outer.size() < 3) return {};
  Vec2 lo = a.outer.front(), hi = lo;
  const auto extend = [&](const Ring& r) {
    for (const Vec2& v : r) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  };
  extend(a.outer);
  for (const Polygon& p : b) extend(p.outer);
  const clipper::IntegerFrame frame = clipper::frame_for(lo, hi);
  const auto paths_of = [&](const Polygon& p, ClipperLib::Paths& out) {
    out.push_back(clipper::to_path(p.outer, false, frame));
    for (const Ring& h : p.holes) out.push_back(clipper::to_path(h, true, frame));
  };
  ClipperLib::Paths subject, clip;
  paths_of(a, subject);
  for (const Polygon& p : b) paths_of(p, clip);
  ClipperLib::PolyTree tree;
  clipper::execute_valid(ClipperLib::ctIntersection, [&](ClipperLib::Clipper& c) {
    c.AddPaths(subject, ClipperLib::ptSubject, true);
    c.AddPaths(clip, ClipperLib::ptClip, true);
  }, tree);
  MultiPolygon out;
  clipper::collect(tree, frame, out);
  return out;
}

}  // namespace surecover
