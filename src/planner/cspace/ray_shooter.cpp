// Purpose: ray shooting against faces and arcs of dC with an R-tree over their boxes.
#include "planner/cspace/ray_shooter.h"

#include "planner/geometry/boost_geometry.h"

#include <boost/geometry/index/rtree.hpp>
#include <boost/geometry/strategies/strategies.hpp>

#include <cmath>

namespace surecover {
namespace {

namespace bgi = boost::geometry::index;
using IndexedBox = std::pair<bgx::Box, int>;  // int: face index, or -(arc index) - 1
using BoxTree = bgi::rtree<IndexedBox, bgi::quadratic<16>>;

PrimitiveRef decode(int code) {
  if (code >= 0) return {PrimitiveRef::Kind::kFace, code};
  return {PrimitiveRef::Kind::kArc, -code - 1};
}

}  // namespace

struct RayShooter::Index {
  BoxTree tree;
  double reach = 0.0;  // longer than any chord of C
};

RayShooter::RayShooter(const ConfigurationSpace& cspace)
    : cspace_(&cspace), index_(std::make_unique<Index>()) {
  std::vector<IndexedBox> boxes;
  const auto& faces = cspace.faces();
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const Face& f = faces[i];
    boxes.emplace_back(bgx::Box(bgx::Point(std::min(f.a.x(), f.b.x()), std::min(f.a.y(), f.b.y())),
                                bgx::Point(std::max(f.a.x(), f.b.x()), std::max(f.a.y(), f.b.y()))),
                       static_cast<int>(i));
  }
  const auto& arcs = cspace.arcs();
  for (std::size_t i = 0; i < arcs.size(); ++i) {
    const Arc& a = arcs[i];
    boxes.emplace_back(bgx::Box(bgx::Point(a.centre.x() - a.radius, a.centre.y() - a.radius),
                                bgx::Point(a.centre.x() + a.radius, a.centre.y() + a.radius)),
                       -static_cast<int>(i) - 1);
  }
  index_->tree = BoxTree(boxes.begin(), boxes.end());
  const Environment& env = cspace.environment();
  index_->reach = 4.0 * (env.max_corner() - env.min_corner()).norm() + 1.0;
}

RayShooter::~RayShooter() = default;
RayShooter::RayShooter(RayShooter&&) noexcept = default;
RayShooter& RayShooter::operator=(RayShooter&&) noexcept = default;

std::optional<RayHit> RayShooter::shoot(const Vec2& origin, double angle) const {
  const Vec2 d = direction(angle);
  const Vec2 far = origin + index_->reach * d;
  const double tol = cspace_->tolerance();
  const double param_slack = 1e-9;  // end points are shared: accept hits just beyond them
  std::optional<RayHit> best;
  const auto consider = [&](double t, PrimitiveRef ref) {
    t = std::max(t, 0.0);
    if (!best || t < best->distance - tol * 1e-3 ||
        (t <= best->distance + tol * 1e-3 && ref.is_face() && !best->primitive.is_face())) {
      best = RayHit{origin + t * d, t, ref};
    }
  };
  const bgx::Segment ray(bgx::to_point(origin), bgx::to_point(far));
  for (auto it = index_->tree.qbegin(bgi::intersects(ray)); it != index_->tree.qend(); ++it) {
    const PrimitiveRef ref = decode(it->second);
    if (ref.is_face()) {
      const Face& f = cspace_->faces()[static_cast<std::size_t>(ref.index)];
      const Vec2 e = f.b - f.a;
      // Only outward crossings count: moving against the face's inward normal.
      const double denom = cross(d, e);  // = -dot(d, left_normal(e))
      if (!(denom > 0.0)) continue;
      const Vec2 w = f.a - origin;
      const double t = cross(w, e) / denom;
      const double s = cross(w, d) / denom;
      if (t < -tol || s < -param_slack || s > 1.0 + param_slack) continue;
      consider(t, ref);
    } else {
      const Arc& a = cspace_->arcs()[static_cast<std::size_t>(ref.index)];
      // Entering the disk around the reflex vertex is leaving C.
      const Vec2 f = origin - a.centre;
      const double b = f.dot(d);
      const double c = f.squaredNorm() - a.radius * a.radius;
      const double disc = b * b - c;
      if (disc < 0.0) continue;
      const double t = -b - std::sqrt(disc);  // entry point
      if (t < -tol || !(b < 0.0)) continue;   // must be moving towards the centre
      const Vec2 p = origin + std::max(t, 0.0) * d;
      if (!a.contains_angle(angle_of(p - a.centre), param_slack)) continue;
      consider(t, ref);
    }
  }
  return best;
}

void RayShooter::primitives_near(const Vec2& lo, const Vec2& hi,
                                 std::vector<PrimitiveRef>& out) const {
  const bgx::Box box(bgx::to_point(lo), bgx::to_point(hi));
  for (auto it = index_->tree.qbegin(bgi::intersects(box)); it != index_->tree.qend(); ++it)
    out.push_back(decode(it->second));
}

}  // namespace surecover
