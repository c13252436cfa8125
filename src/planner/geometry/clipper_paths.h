// Purpose: private bridge between the planner's plain polygons and Clipper's integer paths.
// Include only from the planner's .cpp files: Clipper is a private dependency.
#pragma once

#include "planner/geometry/polygon.h"

#include <clipper.hpp>

#include <functional>

namespace surecover::clipper {

// Integer coordinates up to 1e15 (Clipper's full range, 128-bit products: as fast here as
// its 2^30 range, and 1e6 times finer). One unit is about 1e-15 of the extent.
constexpr double kIntegerRange = 1.0e15;

// The map from plane coordinates to Clipper's integers: v -> round((v - origin) * scale).
// `scale` is a power of two, so the multiplication is exact and the only error is the
// rounding, at most half a unit per coordinate.
struct IntegerFrame {
  Vec2 origin{0.0, 0.0};
  double scale = 1.0;

  ClipperLib::IntPoint to_int(const Vec2& v) const {
    return {static_cast<ClipperLib::cInt>(std::llround((v.x() - origin.x()) * scale)),
            static_cast<ClipperLib::cInt>(std::llround((v.y() - origin.y()) * scale))};
  }
  Vec2 to_plane(const ClipperLib::IntPoint& p) const {
    return {origin.x() + static_cast<double>(p.X) / scale, origin.y() + static_cast<double>(p.Y) / scale};
  }
};

// The frame centred on the box [lo, hi] whose integers span kIntegerRange over its larger
// half side (a floor keeps the scale finite for a box that collapses to a point).
IntegerFrame frame_for(const Vec2& lo, const Vec2& hi);

// One ring as a path with the orientation the non-zero rule needs: outer rings counter-
// clockwise (positive), holes clockwise, whatever the input's orientation.
ClipperLib::Path to_path(const Ring& ring, bool hole, const IntegerFrame& frame);
// Back to plane coordinates, without vertices within two units of the last one kept.
Ring to_ring(const ClipperLib::Path& path, const IntegerFrame& frame);

// True when some ring of the tree visits one point twice (valid for Clipper, not for
// OGC/Boost.Geometry).
bool touches_itself(const ClipperLib::PolyNode& node);

// Runs `type` (non-zero fill) on the paths `add_paths` gives a Clipper into `tree`; only
// when a ring of that result touches itself, again in Clipper's strictly simple mode (it
// is quadratic in a ring's length, so not asked for by default).
void execute_valid(ClipperLib::ClipType type, const std::function<void(ClipperLib::Clipper&)>& add_paths,
                   ClipperLib::PolyTree& tree);

// Outer rings of the tree with their holes, islands inside holes as polygons of their own;
// outer rings counter-clockwise, holes clockwise.
void collect(const ClipperLib::PolyNode& node, const IntegerFrame& frame, MultiPolygon& out);

}  // namespace surecover::clipper
