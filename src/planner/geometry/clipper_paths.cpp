// Purpose: plain rings to Clipper's integer paths and back.
#include "planner/geometry/clipper_paths.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace surecover::clipper {

IntegerFrame frame_for(const Vec2& lo, const Vec2& hi) {
  IntegerFrame f;
  f.origin = 0.5 * (lo + hi);
  const double floor = 1e-9 * std::max({1.0, std::abs(f.origin.x()), std::abs(f.origin.y())});
  const double half = std::max({0.5 * (hi.x() - lo.x()), 0.5 * (hi.y() - lo.y()), floor});
  f.scale = std::exp2(std::floor(std::log2(kIntegerRange / half)));
  return f;
}

ClipperLib::Path to_path(const Ring& ring, bool hole, const IntegerFrame& frame) {
  ClipperLib::Path path;
  path.reserve(ring.size());
  for (const Vec2& v : ring) path.push_back(frame.to_int(v));
  if ((signed_area(ring) < 0.0) != hole) std::reverse(path.begin(), path.end());
  return path;
}

Ring to_ring(const ClipperLib::Path& path, const IntegerFrame& frame) {
  // Vertices within kMergeUnits of the last one kept are dropped: Clipper may turn a ring
  // back by a unit or two (a few 1e-15 m), a spike that Boost.Geometry's validity check
  // refuses. The region moves by as much, far below the planner's margin (planner.h).
  constexpr ClipperLib::cInt kMergeUnits = 2;
  const auto near = [](const ClipperLib::IntPoint& a, const ClipperLib::IntPoint& b) {
    return std::abs(a.X - b.X) <= kMergeUnits && std::abs(a.Y - b.Y) <= kMergeUnits;
  };
  std::vector<ClipperLib::IntPoint> kept;
  kept.reserve(path.size());
  for (const ClipperLib::IntPoint& p : path)
    if (kept.empty() || !near(kept.back(), p)) kept.push_back(p);
  while (kept.size() > 1 && near(kept.back(), kept.front())) kept.pop_back();
  Ring ring;
  ring.reserve(kept.size());
  for (const ClipperLib::IntPoint& p : kept) ring.push_back(frame.to_plane(p));
  return ring;
}

bool touches_itself(const ClipperLib::PolyNode& node) {
  for (const ClipperLib::PolyNode* child : node.Childs) {
    ClipperLib::Path sorted = child->Contour;
    std::sort(sorted.begin(), sorted.end(), [](const ClipperLib::IntPoint& a, const ClipperLib::IntPoint& b) {
      return a.X != b.X ? a.X < b.X : a.Y < b.Y;
    });
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) return true;
    if (touches_itself(*child)) return true;
  }
  return false;
}

void execute_valid(ClipperLib::ClipType type, const std::function<void(ClipperLib::Clipper&)>& add_paths,
                   ClipperLib::PolyTree& tree) {
  for (const bool strictly_simple : {false, true}) {
    ClipperLib::Clipper clipper;
    add_paths(clipper);
    clipper.StrictlySimple(strictly_simple);
    clipper.Execute(type, tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
    if (!touches_itself(tree)) return;
  }
}

void collect(const ClipperLib::PolyNode& node, const IntegerFrame& frame, MultiPolygon& out) {
  for (const ClipperLib::PolyNode* outer : node.Childs) {
    Polygon polygon;
    polygon.outer = to_ring(outer->Contour, frame);
    if (polygon.outer.size() < 3) continue;  // a speck a few units across (and all inside it)
    if (signed_area(polygon.outer) < 0.0) std::reverse(polygon.outer.begin(), polygon.outer.end());
    for (const ClipperLib::PolyNode* hole : outer->Childs) {
      Ring ring = to_ring(hole->Contour, frame);
      if (ring.size() >= 3) {
        if (signed_area(ring) > 0.0) std::reverse(ring.begin(), ring.end());
        polygon.holes.push_back(std::move(ring));
      }
      collect(*hole, frame, out);
    }
    out.push_back(std::move(polygon));
  }
}

}  // namespace surecover::clipper
