// Purpose: the safe-action test of Section IV with exact segment and arc predicates.
#include "planner/motion/safe_action.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace surecover {
namespace {

// Half-planes of a convex counter-clockwise polygon shrunk by `margin`: n.x >= c.
struct HalfPlane {
  Vec2 n;
  double c;
  bool contains(const Vec2& x) const { return n.dot(x) >= c; }
};

// At most four: region_is_clear takes 3 or 4 corners.
struct HalfPlanes {
  std::array<HalfPlane, 4> planes;
  std::size_t count = 0;
  const HalfPlane* begin() const { return planes.data(); }
  const HalfPlane* end() const { return planes.data() + count; }
  std::size_t size() const { return count; }
  const HalfPlane& operator[](std::size_t i) const { return planes[i]; }
};

HalfPlanes shrunk_half_planes(const Vec2* corners, int count, double margin) {
  HalfPlanes planes;
  for (int i = 0; i < count; ++i) {
    const Vec2& a = corners[i];
    const Vec2& b = corners[(i + 1) % count];
    const Vec2 e = b - a;
    const double len = e.norm();
    if (len <= margin) continue;  // a degenerate side (p == q) bounds nothing
    const Vec2 n = left_normal(e) / len;
    planes.planes[planes.count++] = {n, n.dot(a) + margin};
  }
  return planes;
}

bool inside(const HalfPlanes& planes, const Vec2& x) {
  return std::all_of(planes.begin(), planes.end(), [&](const HalfPlane& h) { return h.contains(x); });
}

// Cyrus-Beck: does segment [a, b] meet the intersection of the half-planes?
bool segment_meets(const HalfPlanes& planes, const Vec2& a, const Vec2& b) {
  double t0 = 0.0;
  double t1 = 1.0;
  const Vec2 d = b - a;
  for (const HalfPlane& h : planes) {
    const double num = h.c - h.n.dot(a);  // need n.(a + t d) >= c
    const double den = h.n.dot(d);
    if (den == 0.0) {
      if (num > 0.0) return false;
      continue;
    }
    const double t = num / den;
    if (den > 0.0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  return true;
}

constexpr double kMinSine = 1e-9;

// Two safe actions bracket another only when their headings are less than 2 theta_max
// apart by this share (rounding of headings never opens a gap between their ranges).
constexpr double kBracketShare = 1.0 - 1e-9;
// A bracketed landing's rays must meet the face (or arc) at least this share of its length
// from its ends: there another primitive meets it, which a shot might report instead.
constexpr double kEndMargin = 1e-6;

// Does the arc meet the intersection of the half-planes (a convex polygon)? Either an end
// point is inside, or the arc crosses one of the polygon's sides.
bool arc_meets(const HalfPlanes& planes, const Arc& arc) {
  if (inside(planes, arc.first()) || inside(planes, arc.last())) return true;
  // Intersect the circle with each boundary line, keep points inside all other planes.
  for (std::size_t i = 0; i < planes.size(); ++i) {
    const HalfPlane& h = planes[i];
    const double dist = h.n.dot(arc.centre) - h.c;  // signed distance of the centre
    if (std::abs(dist) > arc.radius) continue;
    const double half = std::sqrt(arc.radius * arc.radius - dist * dist);
    const Vec2 foot = arc.centre - dist * h.n;
    const Vec2 along = left_normal(h.n);
    for (const double s : {-half, half}) {
      const Vec2 x = foot + s * along;
      if (!arc.contains_angle(angle_of(x - arc.centre), 0.0)) continue;
      bool ok = true;
      for (std::size_t j = 0; j < planes.size() && ok; ++j)
        if (j != i && !planes[j].contains(x)) ok = false;
      if (ok) return true;
    }
  }
  return false;
}

}  // namespace

bool region_is_clear(const RayShooter& rays, const Vec2* corners, int count, double margin,
                     int skip_a, int skip_b) {
  if (count < 3 || count > 4) throw std::invalid_argument("region_is_clear: 3 or 4 corners");
  const HalfPlanes planes = shrunk_half_planes(corners, count, margin);
  if (planes.size() < 3) return true;  // degenerate polygon: no interior to meet
  Vec2 lo = corners[0];
  Vec2 hi = corners[0];
  for (int i = 1; i < count; ++i) {
    lo = lo.cwiseMin(corners[i]);
    hi = hi.cwiseMax(corners[i]);
  }
  thread_local std::vector<PrimitiveRef> near;
  near.clear();
  rays.primitives_near(lo, hi, near);
  const ConfigurationSpace& cs = rays.cspace();
  for (const PrimitiveRef& ref : near) {
    const int id = cs.primitive_id(ref);
    if (id == skip_a || id == skip_b) continue;
    if (ref.is_face()) {
      const Face& f = cs.faces()[static_cast<std::size_t>(ref.index)];
      if (segment_meets(planes, f.a, f.b)) return false;
    } else if (arc_meets(planes, cs.arcs()[static_cast<std::size_t>(ref.index)])) {
      return false;
    }
  }
  return true;
}

namespace {

// Both extremal headings (and so all between) point strictly into C from `from`.
bool points_into_c(const ConfigurationSpace& cs, const StateSegment& from, const Vec2& lo_direction,
                   const Vec2& hi_direction) {
  if (from.face >= 0 && cs.is_arc(from.face)) {
    // Away from the centre at both ends of the sub-arc (so at every point between).
    const Arc& arc = cs.arc_of(from.face);
    for (const Vec2& x : {from.p, from.q}) {
      const Vec2 radial = (x - arc.centre) / arc.radius;
      if (lo_direction.dot(radial) <= kMinSine || hi_direction.dot(radial) <= kMinSine) return false;
    }
    return true;
  }
  return lo_direction.dot(from.inward) > kMinSine && hi_direction.dot(from.inward) > kMinSine;
}

// The checks after both rays hit primitive `face` at p2 (from q, lo_direction) and q2
// (from p, hi_direction): order along it, the start points on its inner side, a convex
// quadrilateral and, when `clear` is asked for, nothing of dC inside it.
std::optional<Transition> landing_if_safe(const RayShooter& rays, const StateSegment& from, const Vec2& lo_direction,
                                          const Vec2& hi_direction, int face, const Vec2& p2, const Vec2& q2,
                                          bool clear) {
  const ConfigurationSpace& cs = rays.cspace();
  const double tol = cs.tolerance();
  if (!cs.is_arc(face)) {
    const Face& g = cs.faces()[static_cast<std::size_t>(face)];
    const Vec2 gdir = g.unit();
    // Ordering along the landing face (p' first) and both start points on its inner side.
    if (gdir.dot(q2 - p2) < -tol) return std::nullopt;
    if (cross(gdir, from.p - g.a) < -tol || cross(gdir, from.q - g.a) < -tol) return std::nullopt;
  } else {
    // p' before q' along the arc (clockwise about its centre), and the sub-arc facing both
    // extremal headings: every ray of the step enters the circle on it.
    const Arc& arc = cs.arc_of(face);
    if (arc.arc_length_of(q2) < arc.arc_length_of(p2) - tol)
      return std::nullopt;
    for (const Vec2& x : {p2, q2}) {
      const Vec2 radial = (x - arc.centre) / arc.radius;
      if (lo_direction.dot(radial) >= -kMinSine || hi_direction.dot(radial) >= -kMinSine) return std::nullopt;
    }
  }

  // Quadrilateral p, q', p', q is counter-clockwise for a proper step; check convexity.
  const std::array<Vec2, 4> quad = {from.p, from.q, p2, q2};  // CCW order: p, q, p', q'
  for (int i = 0; i < 4; ++i) {
    const Vec2& a = quad[static_cast<std::size_t>(i)];
    const Vec2& b = quad[static_cast<std::size_t>((i + 1) % 4)];
    const Vec2& c = quad[static_cast<std::size_t>((i + 2) % 4)];
    if (cross(b - a, c - b) < -tol * std::max(1.0, (b - a).norm() + (c - b).norm()))
      return std::nullopt;
  }
  if (clear && !region_is_clear(rays, quad.data(), 4, tol, from.face, face)) return std::nullopt;
  return Transition{p2, q2, face};
}

}  // namespace

std::optional<Transition> next_possible_states(const RayShooter& rays, const StateSegment& from,
                                               double u, double theta_max) {
  const ConfigurationSpace& cs = rays.cspace();
  const Vec2 lo_direction = direction(u - theta_max);
  const Vec2 hi_direction = direction(u + theta_max);
  if (!points_into_c(cs, from, lo_direction, hi_direction)) return std::nullopt;
  // The second ray only when the first lands on a primitive it could share (most unsafe
  // actions toward an occluded target end here, at one ray instead of two).
  const auto hit_p = rays.shoot(from.q, lo_direction);
  if (!hit_p) return std::nullopt;
  const int face = cs.primitive_id(hit_p->primitive);
  if (face == from.face) return std::nullopt;
  const auto hit_q = rays.shoot(from.p, hi_direction);
  if (!hit_q || !(hit_p->primitive == hit_q->primitive)) return std::nullopt;
  return landing_if_safe(rays, from, lo_direction, hi_direction, face, hit_p->point, hit_q->point, true);
}

SafeActionsFrom::SafeActionsFrom(const RayShooter& rays, const StateSegment& from, double theta_max)
    : rays_(&rays), from_(from), theta_max_(theta_max), base_(angle_of(from.inward)) {}

std::optional<Transition> SafeActionsFrom::operator()(double u) {
  const ConfigurationSpace& cs = rays_->cspace();
  const double rel = wrap_angle(u - base_);
  // The known safe actions next to rel on either side: when both land on one primitive and
  // their heading ranges leave no gap between them, every execution of u is one of theirs
  // (so u is safe, and lands on that primitive between its extremal rays: no ray is shot).
  // Any known action between two such lands there too, so the nearest two suffice.
  const auto right = std::lower_bound(known_.begin(), known_.end(), rel, [](const Known& k, double r) { return k.rel < r; });
  if (right != known_.end() && right != known_.begin()) {
    const Known& hi = *right;
    const Known& lo = *(right - 1);
    if (lo.face == hi.face && hi.rel - lo.rel <= kBracketShare * 2.0 * theta_max_) {
      const Vec2 lo_direction = direction(u - theta_max_);
      const Vec2 hi_direction = direction(u + theta_max_);
      if (!points_into_c(cs, from_, lo_direction, hi_direction)) return ++bracketed_, std::nullopt;
      const auto p2 = rays_->crossing(lo.face, from_.q, lo_direction, kEndMargin);
      const auto q2 = rays_->crossing(lo.face, from_.p, hi_direction, kEndMargin);
      if (p2 && q2) {
        ++bracketed_;
        return landing_if_safe(*rays_, from_, lo_direction, hi_direction, lo.face, *p2, *q2, false);
      }
    }
  }
  ++tested_;
  auto t = next_possible_states(*rays_, from_, u, theta_max_);
  if (t) known_.insert(right, Known{t->face, rel});
  return t;
}

}  // namespace surecover
