// Purpose: exact construction of dC by offsetting every wall and trimming.
//
// Method: every point of dC is at distance exactly rho from dW. The candidates are W's
// edges offset inward by rho and, at reflex vertices, arcs of radius rho between the two
// edge normals. All candidates are split at their mutual intersections; a piece is kept
// when its midpoint is at distance >= rho (minus a tolerance) from every wall, i.e. when
// no other part of W comes closer. Kept pieces of one candidate that touch are merged, so a
// face is maximal. This handles passages that close, components that split and holes that
// merge without any special case.
#include "planner/cspace/configuration_space.h"

#include "planner/geometry/boost_geometry.h"

#include <boost/geometry/index/rtree.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

namespace surecover {
namespace {

namespace bgi = boost::geometry::index;
using IndexedBox = std::pair<bgx::Box, int>;
using BoxTree = bgi::rtree<IndexedBox, bgi::quadratic<16>>;

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// A candidate curve, parameterised by t in [0, 1].
struct Candidate {
  bool is_arc = false;
  Vec2 a = Vec2::Zero();  // segment end points (segments)
  Vec2 b = Vec2::Zero();
  Arc arc;            // arcs
  int wall_index = -1;
  std::vector<double> splits;  // parameters where other candidates cross

  Vec2 at(double t) const {
    if (!is_arc) return a + t * (b - a);
    return arc.point_at(arc.start - t * arc.sweep);
  }
  // Parameter of an angle on the arc's circle, or nullopt when outside [0, 1] (+- slack).
  std::optional<double> arc_param(double angle, double slack) const {
    double d = std::fmod(arc.start - angle, kTwoPi);
    if (d < 0) d += kTwoPi;
    double t = d / arc.sweep;
    if (t > 1.0 + slack) {  // may be just below 0, seen the other way round
      const double t2 = (d - kTwoPi) / arc.sweep;
      if (t2 >= -slack) t = t2; else return std::nullopt;
    }
    return std::clamp(t, 0.0, 1.0);
  }
  bgx::Box box() const {
    if (!is_arc) {
      return {bgx::Point(std::min(a.x(), b.x()), std::min(a.y(), b.y())),
              bgx::Point(std::max(a.x(), b.x()), std::max(a.y(), b.y()))};
    }
    const Vec2& c = arc.centre;
    const double r = arc.radius;
    return {bgx::Point(c.x() - r, c.y() - r), bgx::Point(c.x() + r, c.y() + r)};
  }
};

// Intersections of segments [a0,a1] and [b0,b1] as parameter pairs; collinear overlaps add
// their end points.
void intersect_segments(Candidate& s1, Candidate& s2, double slack) {
  const Vec2 r = s1.b - s1.a;
  const Vec2 s = s2.b - s2.a;
  const Vec2 w = s2.a - s1.a;
  const double denom = cross(r, s);
  const double scale = r.norm() * s.norm();
  if (std::abs(denom) > 1e-12 * scale) {
    const double t = cross(w, s) / denom;
    const double u = cross(w, r) / denom;
    if (t >= -slack && t <= 1 + slack && u >= -slack && u <= 1 + slack) {
      s1.splits.push_back(std::clamp(t, 0.0, 1.0));
      s2.splits.push_back(std::clamp(u, 0.0, 1.0));
    }
    return;
  }
  // Parallel: only collinear ones matter.
  if (std::abs(cross(w, r)) > 1e-12 * r.norm() * std::max(w.norm(), 1e-300)) return;
  const double rr = r.squaredNorm();
  const double ss = s.squaredNorm();
  const auto add = [slack](Candidate& c, double t) {
    if (t > slack && t < 1 - slack) c.splits.push_back(t);
  };
  add(s1, (s2.a - s1.a).dot(r) / rr);
  add(s1, (s2.b - s1.a).dot(r) / rr);
  add(s2, (s1.a - s2.a).dot(s) / ss);
  add(s2, (s1.b - s2.a).dot(s) / ss);
}

void intersect_segment_arc(Candidate& seg, Candidate& arc, double slack) {
  const Vec2 d = seg.b - seg.a;
  const Vec2 f = seg.a - arc.arc.centre;
  const double A = d.squaredNorm();
  const double B = 2.0 * f.dot(d);
  const double C = f.squaredNorm() - arc.arc.radius * arc.arc.radius;
  double disc = B * B - 4 * A * C;
  if (disc < -1e-12 * B * B) return;
  disc = std::sqrt(std::max(disc, 0.0));
  for (const double t : {(-B - disc) / (2 * A), (-B + disc) / (2 * A)}) {
    if (t < -slack || t > 1 + slack) continue;
    const Vec2 p = seg.a + t * d;
    const auto ta = arc.arc_param(angle_of(p - arc.arc.centre), slack);
    if (!ta) continue;
    seg.splits.push_back(std::clamp(t, 0.0, 1.0));
    arc.splits.push_back(*ta);
  }
}

void intersect_arcs(Candidate& c1, Candidate& c2, double slack, double tolerance) {
  const Vec2 d = c2.arc.centre - c1.arc.centre;
  const double dist = d.norm();
  const double r1 = c1.arc.radius;
  const double r2 = c2.arc.radius;
  if (dist <= tolerance) {  // same circle (touching holes share a vertex): overlap ends
    for (const auto& [from, to] : {std::pair{&c1, &c2}, std::pair{&c2, &c1}}) {
      for (const double end : {to->arc.start, to->arc.start - to->arc.sweep})
        if (auto t = from->arc_param(end, slack)) from->splits.push_back(*t);
    }
    return;
  }
  if (dist > r1 + r2 + tolerance || dist < std::abs(r1 - r2) - tolerance) return;
  const double a = (r1 * r1 - r2 * r2 + dist * dist) / (2 * dist);
  const double h = std::sqrt(std::max(r1 * r1 - a * a, 0.0));
  const Vec2 base = c1.arc.centre + a * d / dist;
  const Vec2 offset = h * left_normal(d) / dist;
  for (const Vec2& p : {Vec2(base + offset), Vec2(base - offset)}) {
    const auto t1 = c1.arc_param(angle_of(p - c1.arc.centre), slack);
    const auto t2 = c2.arc_param(angle_of(p - c2.arc.centre), slack);
    if (t1 && t2) {
      c1.splits.push_back(*t1);
      c2.splits.push_back(*t2);
    }
  }
}

// Smallest distance from x to any wall of W, looked up only among walls whose boxes are
// within `reach` of x; returns `reach` when none is closer.
double distance_to_walls(const Vec2& x, double reach, const std::vector<WallEdge>& walls,
                         const BoxTree& tree) {
  const bgx::Box query(bgx::Point(x.x() - reach, x.y() - reach),
                       bgx::Point(x.x() + reach, x.y() + reach));
  double best = reach;
  for (auto it = tree.qbegin(bgi::intersects(query)); it != tree.qend(); ++it) {
    const WallEdge& w = walls[static_cast<std::size_t>(it->second)];
    best = std::min(best, distance_to_segment(x, w.a, w.b));
  }
  return best;
}

// Green's theorem contribution  integral of (x dy - y dx)  along a primitive.
double green_face(const Vec2& a, const Vec2& b) { return cross(a, b); }
double green_arc(const Arc& arc) {
  const double a0 = arc.start;
  const double a1 = arc.start - arc.sweep;
  const double r = arc.radius;
  const Vec2& c = arc.centre;
  return c.x() * r * (std::sin(a1) - std::sin(a0)) - c.y() * r * (std::cos(a1) - std::cos(a0)) +
         r * r * (a1 - a0);
}

}  // namespace

bool Arc::contains_angle(double angle, double tolerance) const {
  double d = std::fmod(start - angle, kTwoPi);
  if (d < 0) d += kTwoPi;
  return d <= sweep + tolerance || d >= kTwoPi - tolerance;
}

double Arc::arc_length_at(double angle) const {
  double d = std::fmod(start - angle, kTwoPi);
  if (d < 0) d += kTwoPi;
  if (d > 0.5 * (sweep + kTwoPi)) d -= kTwoPi;  // just before first()
  return radius * d;
}

double ConfigurationSpace::primitive_length(int id) const {
  return is_arc(id) ? arc_of(id).length() : faces_[static_cast<std::size_t>(id)].length();
}

ConfigurationSpace ConfigurationSpace::build(const Environment& environment, double rho) {
  if (!(rho > 0.0) || !std::isfinite(rho)) throw GeometryError("robot radius must be > 0");
  ConfigurationSpace cs;
  cs.environment_ = &environment;
  cs.rho_ = rho;
  cs.tolerance_ = 1e-9 * std::max(environment.scale(), rho);
  const double tol = cs.tolerance_;
  const std::vector<WallEdge>& walls = environment.edges();

  // Candidates: offset edges, then arcs at reflex vertices.
  std::vector<Candidate> candidates;
  for (std::size_t i = 0; i < walls.size(); ++i) {
    const Vec2 d = walls[i].b - walls[i].a;
    const Vec2 n = left_normal(d).normalized();
    Candidate c;
    c.a = walls[i].a + rho * n;
    c.b = walls[i].b + rho * n;
    c.wall_index = static_cast<int>(i);
    candidates.push_back(c);
  }
  for (std::size_t i = 0; i < walls.size(); ++i) {
    // Rings are contiguous in edges(); the edge ending at walls[i].a is the previous one,
    // or the ring's last edge for the ring's first.
    std::size_t prev = i - 1;
    if (i == 0 || walls[i - 1].ring != walls[i].ring) {
      prev = i;
      while (prev + 1 < walls.size() && walls[prev + 1].ring == walls[i].ring) ++prev;
    }
    const Vec2 d_in = walls[prev].b - walls[prev].a;
    const Vec2 d_out = walls[i].b - walls[i].a;
    if (cross(d_in, d_out) >= 0.0) continue;  // left turn or straight: convex vertex
    Candidate c;
    c.is_arc = true;
    c.arc.centre = walls[i].a;
    c.arc.radius = rho;
    c.arc.start = angle_of(left_normal(d_in));
    const double end = angle_of(left_normal(d_out));
    double sweep = std::fmod(c.arc.start - end, kTwoPi);
    if (sweep < 0) sweep += kTwoPi;
    c.arc.sweep = sweep;
    c.arc.wall_vertex = static_cast<int>(i);
    c.wall_index = static_cast<int>(i);
    candidates.push_back(c);
  }

  // Mutual intersections, pruned by bounding boxes.
  BoxTree candidate_tree;
  {
    std::vector<IndexedBox> boxes;
    for (std::size_t i = 0; i < candidates.size(); ++i)
      boxes.emplace_back(candidates[i].box(), static_cast<int>(i));
    candidate_tree = BoxTree(boxes.begin(), boxes.end());
  }
  const double slack = 1e-12;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    bgx::Box box = candidates[i].box();
    boost::geometry::expand(box, bgx::Point(box.min_corner().x() - tol, box.min_corner().y() - tol));
    boost::geometry::expand(box, bgx::Point(box.max_corner().x() + tol, box.max_corner().y() + tol));
    for (auto it = candidate_tree.qbegin(bgi::intersects(box)); it != candidate_tree.qend(); ++it) {
      const auto j = static_cast<std::size_t>(it->second);
      if (j <= i) continue;
      Candidate& ci = candidates[i];
      Candidate& cj = candidates[j];
      if (!ci.is_arc && !cj.is_arc) intersect_segments(ci, cj, slack);
      else if (!ci.is_arc) intersect_segment_arc(ci, cj, slack);
      else if (!cj.is_arc) intersect_segment_arc(cj, ci, slack);
      else intersect_arcs(ci, cj, slack, tol);
    }
  }

  // Split, classify, merge.
  BoxTree wall_tree;
  {
    std::vector<IndexedBox> boxes;
    for (std::size_t i = 0; i < walls.size(); ++i) {
      const WallEdge& w = walls[i];
      boxes.emplace_back(bgx::Box(bgx::Point(std::min(w.a.x(), w.b.x()), std::min(w.a.y(), w.b.y())),
                                  bgx::Point(std::max(w.a.x(), w.b.x()), std::max(w.a.y(), w.b.y()))),
                         static_cast<int>(i));
    }
    wall_tree = BoxTree(boxes.begin(), boxes.end());
  }
  for (Candidate& c : candidates) {
    std::vector<double>& t = c.splits;
    t.push_back(0.0);
    t.push_back(1.0);
    std::sort(t.begin(), t.end());
    const double length = c.is_arc ? c.arc.radius * c.arc.sweep : (c.b - c.a).norm();
    const double min_step = length > 0 ? tol / length : 1.0;
    std::vector<std::pair<double, double>> kept;
    for (std::size_t k = 0; k + 1 < t.size(); ++k) {
      if (t[k + 1] - t[k] <= 1e-15) continue;
      const Vec2 mid = c.at(0.5 * (t[k] + t[k + 1]));
      if (distance_to_walls(mid, rho, walls, wall_tree) < rho - tol) continue;
      if (!kept.empty() && t[k] - kept.back().second <= min_step) kept.back().second = t[k + 1];
      else kept.emplace_back(t[k], t[k + 1]);
    }
    for (const auto& [t0, t1] : kept) {
      if (c.is_arc) {
        Arc arc = c.arc;
        arc.start = c.arc.start - t0 * c.arc.sweep;
        arc.sweep = (t1 - t0) * c.arc.sweep;
        cs.arcs_.push_back(arc);
      } else {
        cs.faces_.push_back({c.at(t0), c.at(t1), c.wall_index});
      }
    }
  }
  if (cs.faces_.empty() && cs.arcs_.empty()) {
    throw GeometryError("configuration space is empty: the map is narrower than the robot "
                        "(diameter " + std::to_string(2 * rho) + " m) everywhere");
  }

  // Vertices and boundary loops.
  struct Piece { Vec2 first, last; double green; };
  std::vector<Piece> pieces;
  for (const Face& f : cs.faces_) pieces.push_back({f.a, f.b, green_face(f.a, f.b)});
  for (const Arc& a : cs.arcs_) pieces.push_back({a.first(), a.last(), green_arc(a)});
  for (const Piece& p : pieces) {
    cs.vertices_.push_back(p.first);
    cs.vertices_.push_back(p.last);
  }
  // Link each piece's end to the piece starting nearest to it.
  std::vector<std::size_t> by_x(pieces.size());
  for (std::size_t i = 0; i < by_x.size(); ++i) by_x[i] = i;
  std::sort(by_x.begin(), by_x.end(),
            [&](std::size_t l, std::size_t r) { return pieces[l].first.x() < pieces[r].first.x(); });
  const double link_tol = 1e3 * tol;
  std::vector<long> next(pieces.size(), -1);
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const Vec2& end = pieces[i].last;
    auto lo = std::lower_bound(by_x.begin(), by_x.end(), end.x() - link_tol,
                               [&](std::size_t k, double x) { return pieces[k].first.x() < x; });
    double best = link_tol;
    for (auto it = lo; it != by_x.end() && pieces[*it].first.x() <= end.x() + link_tol; ++it) {
      const double d = (pieces[*it].first - end).norm();
      if (d <= best) { best = d; next[i] = static_cast<long>(*it); }
    }
  }
  std::vector<bool> seen(pieces.size(), false);
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    if (seen[i]) continue;
    double twice_area = 0.0;
    std::size_t k = i;
    bool closed = false;
    while (!seen[k]) {
      seen[k] = true;
      twice_area += pieces[k].green;
      if (next[k] < 0) break;
      k = static_cast<std::size_t>(next[k]);
      if (k == i) { closed = true; break; }
    }
    if (!closed) continue;
    if (twice_area > 0) ++cs.components_;
    else ++cs.holes_;
  }
  return cs;
}

double ConfigurationSpace::area() const {
  double twice = 0.0;
  for (const Face& f : faces_) twice += green_face(f.a, f.b);
  for (const Arc& a : arcs_) twice += green_arc(a);
  return 0.5 * twice;
}

double ConfigurationSpace::perimeter() const {
  double length = 0.0;
  for (const Face& f : faces_) length += f.length();
  for (const Arc& a : arcs_) length += a.radius * a.sweep;
  return length;
}

}  // namespace surecover
