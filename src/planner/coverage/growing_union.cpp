// Purpose: GrowingUnion: Clipper unions in one integer frame, the region kept as paths.
#include "planner/coverage/growing_union.h"

#include "planner/geometry/clipper_paths.h"

namespace surecover {

struct GrowingUnion::Impl {
  clipper::IntegerFrame frame;
  ClipperLib::Paths paths;  // the union so far: outer paths counter-clockwise, holes clockwise
};

GrowingUnion::GrowingUnion(const Vec2& lo, const Vec2& hi) : impl_(std::make_unique<Impl>()) {
  impl_->frame = clipper::frame_for(lo, hi);
}

GrowingUnion::~GrowingUnion() = default;
GrowingUnion::GrowingUnion(GrowingUnion&&) noexcept = default;
GrowingUnion& GrowingUnion::operator=(GrowingUnion&&) noexcept = default;

void GrowingUnion::add(const std::vector<Ring>& rings) {
  if (rings.empty()) return;
  ClipperLib::Clipper c;
  c.AddPaths(impl_->paths, ClipperLib::ptSubject, true);
  for (const Ring& r : rings) c.AddPath(clipper::to_path(r, false, impl_->frame), ClipperLib::ptSubject, true);
  impl_->paths.clear();
  c.Execute(ClipperLib::ctUnion, impl_->paths, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  double units = 0.0;
  for (const ClipperLib::Path& p : impl_->paths) units += ClipperLib::Area(p);
  area_ = units / (impl_->frame.scale * impl_->frame.scale);
}

MultiPolygon GrowingUnion::region() const {
  MultiPolygon out;
  if (impl_->paths.empty()) return out;
  ClipperLib::PolyTree tree;
  clipper::execute_valid(ClipperLib::ctUnion, [&](ClipperLib::Clipper& c) {
    c.AddPaths(impl_->paths, ClipperLib::ptSubject, true);
  }, tree);
  clipper::collect(tree, impl_->frame, out);
  return out;
}

}  // namespace surecover
