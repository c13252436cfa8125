// Purpose: ray shooting against faces and arcs of dC by walking a uniform grid of cells;
// an R-tree over their boxes answers box queries.
#include "planner/cspace/ray_shooter.h"

#include "planner/geometry/boost_geometry.h"

#include <boost/geometry/index/rtree.hpp>
#include <boost/geometry/strategies/strategies.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <numbers>
#include <vector>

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

// A uniform grid of cells over the primitives' boxes (inflated by `margin`), each cell
// listing the primitives whose inflated box meets it (CSR). Rays walk it cell by cell in
// order of distance (Amanatides-Woo) and stop once no later cell can hold a closer hit:
// a ray tests the primitives near its path only, not every box the whole ray crosses.
struct RayGrid {
  Vec2 lo{0, 0};
  double cell = 1.0;  // metres
  long nx = 1, ny = 1;
  std::vector<std::uint32_t> begin;  // size nx * ny + 1
  std::vector<int> items;            // primitive codes (as IndexedBox::second)

  long column(double x) const { return std::clamp(static_cast<long>(std::floor((x - lo.x()) / cell)), 0L, nx - 1); }
  long row(double y) const { return std::clamp(static_cast<long>(std::floor((y - lo.y()) / cell)), 0L, ny - 1); }
};

struct RayShooter::Index {
  BoxTree tree;
  double reach = 0.0;  // longer than any chord of C
  std::vector<bgx::Box> boxes;  // exact box of each code, faces then arcs
  std::size_t faces = 0;
  RayGrid grid;
  double margin = 0.0;  // metres the grid's boxes are inflated by
};

namespace {

std::size_t slot_of(int code, std::size_t faces) {
  return code >= 0 ? static_cast<std::size_t>(code) : faces + static_cast<std::size_t>(-code - 1);
}

// Distance t along origin + t d (d unit) at which the ray leaves C through face f, with f's
// parameter s (0 at f.a, 1 at f.b) in [s_lo, s_hi]; nullopt when it does not (only outward
// crossings count: moving against the face's inward normal). t >= -tol, not clamped.
std::optional<double> face_exit(const Face& f, const Vec2& origin, const Vec2& d, double tol, double s_lo, double s_hi) {
  const Vec2 e = f.b - f.a;
  const double denom = cross(d, e);  // = -dot(d, left_normal(e))
  if (!(denom > 0.0)) return std::nullopt;
  const Vec2 w = f.a - origin;
  const double t = cross(w, e) / denom;
  const double s = cross(w, d) / denom;
  if (t < -tol || s < s_lo || s > s_hi) return std::nullopt;
  return t;
}

// Distance t at which the ray enters the circle of arc a (entering the disk around the
// reflex vertex is leaving C), moving towards its centre; nullopt when it does not.
// Whether the entry lies on the arc is left to the caller. t >= -tol, not clamped.
std::optional<double> arc_entry(const Arc& a, const Vec2& origin, const Vec2& d, double tol) {
  const Vec2 f = origin - a.centre;
  const double b = f.dot(d);
  const double c = f.squaredNorm() - a.radius * a.radius;
  const double disc = b * b - c;
  if (disc < 0.0) return std::nullopt;
  const double t = -b - std::sqrt(disc);  // entry point
  if (t < -tol || !(b < 0.0)) return std::nullopt;
  return t;
}

// Does the segment [a, a + len * d] (d unit) meet the closed box? Slab test.
bool segment_meets_box(const Vec2& a, const Vec2& d, double len, const bgx::Box& box) {
  double t0 = 0.0, t1 = len;
  const double lo[2] = {box.min_corner().x(), box.min_corner().y()};
  const double hi[2] = {box.max_corner().x(), box.max_corner().y()};
  for (int k = 0; k < 2; ++k) {
    const double o = a[k], v = d[k];
    if (v == 0.0) {
      if (o < lo[k] || o > hi[k]) return false;
      continue;
    }
    double ta = (lo[k] - o) / v, tb = (hi[k] - o) / v;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

RayGrid build_grid(const std::vector<bgx::Box>& boxes, const std::vector<int>& codes, double margin) {
  RayGrid g;
  if (boxes.empty()) {
    g.begin.assign(2, 0);
    return g;
  }
  Vec2 lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
  for (const bgx::Box& b : boxes) {
    lo = lo.cwiseMin(Vec2(b.min_corner().x(), b.min_corner().y()));
    hi = hi.cwiseMax(Vec2(b.max_corner().x(), b.max_corner().y()));
  }
  lo -= Vec2(margin, margin);
  hi += Vec2(margin, margin);
  const Vec2 extent = hi - lo;
  // About four cells per primitive, at most 1024 a side.
  const double cell = std::max(std::sqrt(extent.x() * extent.y() / (4.0 * static_cast<double>(boxes.size()))),
                               std::max(extent.x(), extent.y()) / 1024.0);
  g.lo = lo;
  g.cell = cell > 0.0 ? cell : 1.0;
  g.nx = std::max(1L, static_cast<long>(std::ceil(extent.x() / g.cell)));
  g.ny = std::max(1L, static_cast<long>(std::ceil(extent.y() / g.cell)));
  std::vector<std::uint32_t> count(static_cast<std::size_t>(g.nx * g.ny) + 1, 0);
  const auto for_cells = [&](const bgx::Box& b, auto&& fn) {
    const long c0 = g.column(b.min_corner().x() - margin), c1 = g.column(b.max_corner().x() + margin);
    const long r0 = g.row(b.min_corner().y() - margin), r1 = g.row(b.max_corner().y() + margin);
    for (long r = r0; r <= r1; ++r)
      for (long c = c0; c <= c1; ++c) fn(static_cast<std::size_t>(r * g.nx + c));
  };
  for (const bgx::Box& b : boxes) for_cells(b, [&](std::size_t k) { ++count[k + 1]; });
  for (std::size_t k = 1; k < count.size(); ++k) count[k] += count[k - 1];
  g.begin = count;
  g.items.resize(count.back());
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for_cells(boxes[i], [&](std::size_t k) { g.items[count[k]++] = codes[i]; });
  return g;
}

}  // namespace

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
  index_->faces = faces.size();
  const Environment& env = cspace.environment();
  // Hits are accepted up to `tol` behind the origin and 1e-9 of a face's length (or radian
  // of an arc) beyond its ends: boxes inflated by more than both keep every such hit in the
  // cells the walk visits and in the box its candidate test asks for.
  index_->margin = 16.0 * cspace.tolerance() + 1e-9 * env.scale();
  std::vector<int> codes;
  for (const IndexedBox& b : boxes) {
    index_->boxes.push_back(b.first);
    codes.push_back(b.second);
  }
  // An arc's own box (its ends and the axis extremes it sweeps), inflated, instead of its
  // circle's: a ray can only hit the arc inside it, and most rays near a rounded corner
  // pass its circle without touching the arc.
  for (std::size_t i = 0; i < arcs.size(); ++i) {
    const Arc& a = arcs[i];
    Vec2 lo = a.first().cwiseMin(a.last()), hi = a.first().cwiseMax(a.last());
    for (int k = 0; k < 4; ++k) {
      const double angle = k * std::numbers::pi / 2;
      if (!a.contains_angle(angle, 0.0)) continue;
      lo = lo.cwiseMin(a.point_at(angle));
      hi = hi.cwiseMax(a.point_at(angle));
    }
    const Vec2 m(index_->margin, index_->margin);
    index_->boxes[faces.size() + i] = bgx::Box(bgx::to_point(lo - m), bgx::to_point(hi + m));
  }
  index_->grid = build_grid(index_->boxes, codes, index_->margin);
  index_->tree = BoxTree(boxes.begin(), boxes.end());
  index_->reach = 4.0 * (env.max_corner() - env.min_corner()).norm() + 1.0;
}

RayShooter::~RayShooter() = default;
RayShooter::RayShooter(RayShooter&&) noexcept = default;
RayShooter& RayShooter::operator=(RayShooter&&) noexcept = default;

std::optional<RayHit> RayShooter::shoot(const Vec2& origin, double angle) const {
  return shoot(origin, direction(angle));
}

std::optional<RayHit> RayShooter::shoot(const Vec2& origin, const Vec2& d) const {
  const double reach = index_->reach;
  const double tol = cspace_->tolerance();
  const double param_slack = 1e-9;  // end points are shared: accept hits just beyond them
  const double tie = tol * 1e-3;    // hits closer than this are at the same place
  // The hit: the least distance; among hits within `tie` of it, a face before an arc and
  // then the lowest index (independent of the order primitives are visited in).
  std::optional<RayHit> best;
  double least = INFINITY;
  thread_local std::vector<std::pair<double, int>> hits;  // (distance, code)
  hits.clear();
  const auto test = [&](int code) {
    // A hit must pass both the primitive's own test and its box's (the primitives whose
    // box meets the ray's segment [origin, far]); both only filter, so for a face the
    // cheaper own test goes first: most faces near a ray fail it.
    const PrimitiveRef ref = decode(code);
    const auto meets_box = [&] {
      return segment_meets_box(origin, d, reach, index_->boxes[slot_of(code, index_->faces)]);
    };
    double t = 0.0;
    if (ref.is_face()) {
      const auto exit = face_exit(cspace_->faces()[static_cast<std::size_t>(ref.index)], origin, d, tol, -param_slack,
                                  1.0 + param_slack);
      if (!exit || !meets_box()) return;
      t = *exit;
    } else {
      if (!meets_box()) return;
      const Arc& a = cspace_->arcs()[static_cast<std::size_t>(ref.index)];
      const auto entry = arc_entry(a, origin, d, tol);
      if (!entry) return;
      t = *entry;
      if (std::max(t, 0.0) > least + tie) return;  // cannot be chosen: skip the angle test
      const Vec2 p = origin + std::max(t, 0.0) * d;
      if (!a.contains_angle(angle_of(p - a.centre), param_slack)) return;
    }
    t = std::max(t, 0.0);
    hits.emplace_back(t, code);
    least = std::min(least, t);
  };

  // Walk the grid from the origin (or where the ray enters the grid) along d.
  const RayGrid& g = index_->grid;
  const Vec2 hi = g.lo + Vec2(static_cast<double>(g.nx), static_cast<double>(g.ny)) * g.cell;
  double t_in = 0.0, t_out = reach;
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0.0) {
      if (origin[k] < g.lo[k] || origin[k] > hi[k]) return std::nullopt;
      continue;
    }
    double ta = (g.lo[k] - origin[k]) / d[k], tb = (hi[k] - origin[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t_in = std::max(t_in, ta);
    t_out = std::min(t_out, tb);
  }
  if (t_in > t_out) return std::nullopt;
  const Vec2 start = origin + t_in * d;
  long cx = g.column(start.x()), cy = g.row(start.y());
  const int sx = d.x() > 0.0 ? 1 : (d.x() < 0.0 ? -1 : 0);
  const int sy = d.y() > 0.0 ? 1 : (d.y() < 0.0 ? -1 : 0);
  const auto next_boundary = [&](long c, int step, double lo, double o, double v) -> double {
    if (step == 0) return INFINITY;
    const double edge = lo + static_cast<double>(c + (step > 0 ? 1 : 0)) * g.cell;
    return (edge - o) / v;
  };
  double t_x = next_boundary(cx, sx, g.lo.x(), origin.x(), d.x());
  double t_y = next_boundary(cy, sy, g.lo.y(), origin.y(), d.y());
  const double dt_x = sx == 0 ? INFINITY : g.cell / std::abs(d.x());
  const double dt_y = sy == 0 ? INFINITY : g.cell / std::abs(d.y());
  thread_local std::vector<std::uint32_t> seen;  // per primitive: the query that tested it
  thread_local std::uint32_t query = 0;
  const std::size_t n_codes = index_->boxes.size();
  if (seen.size() < n_codes || ++query == 0) {
    seen.assign(std::max(seen.size(), n_codes), 0);
    query = 1;
  }
  while (true) {
    const std::size_t cell = static_cast<std::size_t>(cy * g.nx + cx);
    for (std::uint32_t k = g.begin[cell]; k < g.begin[cell + 1]; ++k) {
      const int code = g.items[k];
      std::uint32_t& mark = seen[slot_of(code, index_->faces)];
      if (mark == query) continue;
      mark = query;
      test(code);
    }
    const double t_exit = std::min(t_x, t_y);
    if (least + tie < t_exit || t_exit >= t_out) break;  // no later cell holds a closer hit
    if (t_x < t_y) {
      cx += sx;
      t_x += dt_x;
    } else {
      cy += sy;
      t_y += dt_y;
    }
    if (cx < 0 || cy < 0 || cx >= g.nx || cy >= g.ny) break;
  }
  for (const auto& [t, code] : hits) {
    if (t > least + tie) continue;
    const PrimitiveRef ref = decode(code);
    if (!best || (ref.is_face() && !best->primitive.is_face()) ||
        (ref.is_face() == best->primitive.is_face() && ref.index < best->primitive.index))
      best = RayHit{origin + t * d, t, ref};
  }
  return best;
}

std::optional<Vec2> RayShooter::crossing(int primitive, const Vec2& origin, const Vec2& d, double end_margin) const {
  const double tol = cspace_->tolerance();
  double t = 0.0;
  if (!cspace_->is_arc(primitive)) {
    const auto exit = face_exit(cspace_->faces()[static_cast<std::size_t>(primitive)], origin, d, tol, end_margin,
                                1.0 - end_margin);
    if (!exit) return std::nullopt;
    t = *exit;
  } else {
    const Arc& a = cspace_->arc_of(primitive);
    const auto entry = arc_entry(a, origin, d, tol);
    if (!entry) return std::nullopt;
    t = *entry;
    // Within the arc, end_margin of its sweep from either end.
    double along = std::fmod(a.start - angle_of(origin + std::max(t, 0.0) * d - a.centre), 2.0 * std::numbers::pi);
    if (along < 0.0) along += 2.0 * std::numbers::pi;
    if (along < end_margin * a.sweep || along > (1.0 - end_margin) * a.sweep) return std::nullopt;
  }
  t = std::max(t, 0.0);
  return origin + t * d;  // as shoot's hit point
}

void RayShooter::primitives_near(const Vec2& lo, const Vec2& hi,
                                 std::vector<PrimitiveRef>& out) const {
  const bgx::Box box(bgx::to_point(lo), bgx::to_point(hi));
  thread_local std::vector<IndexedBox> candidates;
  candidates.clear();
  index_->tree.query(bgi::intersects(box), std::back_inserter(candidates));
  for (const IndexedBox& candidate : candidates) out.push_back(decode(candidate.second));
}

}  // namespace surecover
