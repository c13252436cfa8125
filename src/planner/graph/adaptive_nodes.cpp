// Purpose: face, corner, gap and landing segments of the adaptive graph.
#include "planner/graph/adaptive_nodes.h"

#include "planner/graph/segment_graph.h"
#include "planner/motion/safe_action.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <thread>
#include <tuple>

namespace surecover {
namespace {

// Layer tags of the adaptive nodes (Node::layer), after the placed layers' indices.
constexpr int kFaceLayer = 1000;
constexpr int kCornerLayer = 2000;
constexpr int kGapLayer = 2500;
constexpr int kLandingLayer = 3000;

Node node_on(const Face& face, int index, double s0, double s1, int layer) {
  Node n;
  n.p = face.a + s0 * face.unit();
  n.q = s1 >= face.length() ? face.b : Vec2(face.a + s1 * face.unit());
  n.face = index;
  n.layer = layer;
  n.start = s0;
  n.length = (n.q - n.p).norm();
  return n;
}

// The sub-arc [s0, s1] (arc lengths from the arc's first point) of arc primitive `id`.
Node node_on_arc(const Arc& arc, int id, double s0, double s1, int layer) {
  Node n;
  n.p = arc.point_at_length(s0);
  n.q = s1 >= arc.length() ? arc.last() : arc.point_at_length(s1);
  n.face = id;
  n.layer = layer;
  n.start = s0;
  n.length = std::min(s1, arc.length()) - s0;
  return n;
}

// Node `s0`..`s1` on primitive `id`, a face or an arc.
Node node_on_primitive(const ConfigurationSpace& cs, int id, double s0, double s1, int layer) {
  if (cs.is_arc(id)) return node_on_arc(cs.arc_of(id), id, s0, s1, layer);
  return node_on(cs.faces()[static_cast<std::size_t>(id)], id, s0, s1, layer);
}

// Canonical rounding of landing images: lengths in levels growing by kLevelRatio from the
// shortest segment, end points rounded outwards to 1 / kUnitsPerLevel of the level.
constexpr double kLevelRatio = 1.25;
constexpr double kUnitsPerLevel = 8.0;

constexpr double kUnheld = std::numeric_limits<double>::infinity();

// A landing fan's headings are theta/2 apart; every kFanStride-th is asked first (1.5 theta
// apart: less than the 2 theta that lets two safe ones bracket those between).
constexpr std::size_t kFanStride = 3;

struct Candidate {
  int face;
  double s0, s1;   // the image, arc lengths along the face (metres)
  double score;    // snuggest holder's length / image length (infinity: none holds it)
  int level;
  long i0, i1;     // canonical ends, in units of the level
  auto key() const { return std::tie(face, level, i0, i1); }
};

// The nodes of each face as (start, end) sorted by start, for "who holds [s0, s1]".
class FaceIndex {
 public:
  explicit FaceIndex(std::size_t faces) : by_face_(faces) {}
  FaceIndex(std::size_t faces, const std::vector<Node>& nodes) : by_face_(faces) {
    for (const Node& n : nodes)
      by_face_[static_cast<std::size_t>(n.face)].push_back({n.start, n.start + n.length});
    for (auto& v : by_face_) std::sort(v.begin(), v.end());
  }
  // Adds [s0, s1] on `face` (arc lengths, metres), keeping the order.
  void add(int face, double s0, double s1) {
    auto& v = by_face_[static_cast<std::size_t>(face)];
    v.insert(std::upper_bound(v.begin(), v.end(), std::pair{s0, s1}), std::pair{s0, s1});
  }
  // Length of the shortest node holding [s0, s1] (within tol), or infinity.
  double snuggest(int face, double s0, double s1, double tol) const {
    const auto& v = by_face_[static_cast<std::size_t>(face)];
    double best = std::numeric_limits<double>::infinity();
    auto it = std::upper_bound(v.begin(), v.end(), std::pair{s0 + tol, std::numeric_limits<double>::infinity()});
    while (it != v.begin()) {
      --it;
      if (s1 - it->first > best) break;  // every node further left is longer than `best`
      if (it->second >= s1 - tol) best = std::min(best, it->second - it->first);
    }
    return best;
  }

 private:
  std::vector<std::vector<std::pair<double, double>>> by_face_;
};

}  // namespace

bool is_landing_node(const Node& node) { return node.layer >= kLandingLayer; }
bool is_gap_node(const Node& node) { return node.layer == kGapLayer; }
bool is_initial_node(const Node& node) { return !is_landing_node(node) && !is_gap_node(node); }

std::vector<Node> face_segments(const ConfigurationSpace& cspace, double shorter_than, double min_segment) {
  std::vector<Node> out;
  const auto& faces = cspace.faces();
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const double lf = faces[f].length();
    if (lf >= shorter_than || lf < min_segment) continue;
    // The whole face, then halves and quarters (each spaced half its length).
    for (int k = 0; k < 3; ++k) {
      const double l = lf / static_cast<double>(1 << k);
      if (l < min_segment) break;
      const int count = 2 * (1 << k) - 1;
      for (int i = 0; i < count; ++i) {
        const double s0 = 0.5 * l * i;
        out.push_back(node_on(faces[f], static_cast<int>(f), s0, i == count - 1 ? lf : s0 + l, kFaceLayer + k));
      }
    }
  }
  return out;
}

std::vector<Node> corner_segments(const ConfigurationSpace& cspace, double min_segment) {
  std::vector<Node> out;
  const auto& faces = cspace.faces();
  const double link = 1e3 * cspace.tolerance();
  // Faces meeting end to start: the corner of C where the robot is wedged between two walls.
  std::vector<std::size_t> by_x(faces.size());
  for (std::size_t i = 0; i < by_x.size(); ++i) by_x[i] = i;
  std::sort(by_x.begin(), by_x.end(), [&](std::size_t a, std::size_t b) { return faces[a].a.x() < faces[b].a.x(); });
  std::vector<bool> corner_at_end(faces.size(), false), corner_at_start(faces.size(), false);
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const Vec2& end = faces[i].b;
    auto it = std::lower_bound(by_x.begin(), by_x.end(), end.x() - link,
                               [&](std::size_t k, double x) { return faces[k].a.x() < x; });
    for (; it != by_x.end() && faces[*it].a.x() <= end.x() + link; ++it) {
      if (*it == i || (faces[*it].a - end).norm() > link) continue;
      // A corner the robot is pushed into: the next face turns towards C's interior.
      if (cross(faces[i].unit(), faces[*it].unit()) > 1e-9) {
        corner_at_end[i] = true;
        corner_at_start[*it] = true;
      }
    }
  }
  const double lengths[] = {min_segment, 2.5 * min_segment, 5.0 * min_segment};
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const double lf = faces[f].length();
    for (int k = 0; k < 3; ++k) {
      const double l = lengths[k];
      if (l > lf) break;
      if (corner_at_start[f]) out.push_back(node_on(faces[f], static_cast<int>(f), 0.0, l, kCornerLayer + k));
      if (corner_at_end[f] && l < lf) out.push_back(node_on(faces[f], static_cast<int>(f), lf - l, lf, kCornerLayer + k));
    }
  }
  return out;
}

namespace {

// An opening of C: the segment a -> b between the closest points of its two sides, nothing
// of dC across it. A side on an arc needs rays crossing near it to keep clear of the circle.
struct Opening {
  Vec2 a;
  Vec2 b;
  bool arc_a = true;
  bool arc_b = true;
  double width() const { return (b - a).norm(); }
};

// Whether nothing of dC lies across a -> b: from its middle, the rays towards a and b leave
// C at a and b.
bool is_open(const RayShooter& rays, const Vec2& a, const Vec2& b) {
  const Vec2 m = 0.5 * (a + b);
  const double half = 0.5 * (b - a).norm();
  const double tol = 1e-6 + 10.0 * rays.cspace().tolerance();
  for (const Vec2& end : {a, b}) {
    const std::optional<RayHit> hit = rays.shoot(m, Vec2((end - m) / half));
    if (!hit || std::abs(hit->distance - half) > tol) return false;
  }
  return true;
}

// The openings of C at most `max_width` wide, narrowest first: between two arcs along the
// line of their centres, and between an arc and a face at the foot of the centre.
std::vector<Opening> openings(const RayShooter& rays, double max_width) {
  const ConfigurationSpace& cs = rays.cspace();
  const double tol = cs.tolerance();
  const auto& arcs = cs.arcs();
  std::vector<Opening> out;
  std::vector<PrimitiveRef> near;
  for (std::size_t i = 0; i < arcs.size(); ++i) {
    const Vec2 c = arcs[i].centre;
    const double r = arcs[i].radius;
    const double reach = r + max_width;
    near.clear();
    rays.primitives_near(c - Vec2(reach, reach), c + Vec2(reach, reach), near);
    for (const PrimitiveRef& ref : near) {
      if (ref.is_face()) {
        const Face& f = cs.faces()[static_cast<std::size_t>(ref.index)];
        const double t = f.unit().dot(c - f.a);
        if (t <= 0.0 || t >= f.length()) continue;  // the foot lies inside the face
        const double width = f.inward_normal().dot(c - f.a) - r;
        if (width <= 10.0 * tol || width > max_width) continue;
        const Vec2 a = c - r * f.inward_normal(), foot = f.a + t * f.unit();
        if (is_open(rays, a, foot)) out.push_back({a, foot, true, false});
      } else if (static_cast<std::size_t>(ref.index) > i) {
        const Arc& o = arcs[static_cast<std::size_t>(ref.index)];
        const Vec2 d = o.centre - c;
        const double width = d.norm() - r - o.radius;
        if (width <= 10.0 * tol || width > max_width) continue;
        const Vec2 u = d / d.norm();
        const Vec2 a = c + r * u, b = o.centre - o.radius * u;
        if (is_open(rays, a, b)) out.push_back({a, b, true, true});
      }
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const Opening& x, const Opening& y) { return x.width() < y.width(); });
  return out;
}

// Narrows [lo, hi] to the t where c0 + c1 t lies in [vmin, vmax] (empty: lo > hi).
void keep_where(double c0, double c1, double vmin, double vmax, double& lo, double& hi) {
  if (std::abs(c1) < 1e-12) {
    if (c0 < vmin || c0 > vmax) hi = lo - 1.0;
    return;
  }
  double t0 = (vmin - c0) / c1, t1 = (vmax - c0) / c1;
  if (t0 > t1) std::swap(t0, t1);
  lo = std::max(lo, t0);
  hi = std::min(hi, t1);
}

}  // namespace

std::vector<Node> gap_segments(const RayShooter& rays, const std::vector<Node>& nodes, double theta_max,
                               double min_segment, double max_width) {
  const ConfigurationSpace& cs = rays.cspace();
  const double tol = cs.tolerance();
  const double rho = cs.robot_radius();
  const FaceIndex index(static_cast<std::size_t>(cs.primitive_count()), nodes);
  FaceIndex taken(static_cast<std::size_t>(cs.primitive_count()));
  constexpr double kSnug = 1.5;
  constexpr double kClear = 1e-3;  // metres: how far inside the opening the extremal rays cross
  const double offsets[] = {0.0, 15.0, -15.0, 30.0, -30.0, 45.0, -45.0};
  std::vector<Node> out;
  std::vector<PrimitiveRef> near;
  for (const Opening& o : openings(rays, max_width)) {
    const double w = o.width();
    const Vec2 e = (o.b - o.a) / w;
    const Vec2 n = left_normal(e);
    const Vec2 m = 0.5 * (o.a + o.b);
    // Beyond this distance the cone is wider than the opening.
    const double range = 0.5 * w / std::tan(theta_max) + 1.0;
    near.clear();
    rays.primitives_near(m - Vec2(range, range), m + Vec2(range, range), near);
    for (const double side : {1.0, -1.0})
      for (const double offset_deg : offsets) {
        const double u = angle_of(-side * n) + offset_deg * std::numbers::pi / 180.0;
        const Vec2 rays_of[2] = {direction(u - theta_max), direction(u + theta_max)};
        for (const PrimitiveRef& ref : near) {
          if (!ref.is_face()) continue;
          const Face& f = cs.faces()[static_cast<std::size_t>(ref.index)];
          const Vec2 fu = f.unit();
          double lo = 0.0, hi = f.length();
          const Vec2 r0 = o.a - f.a;
          for (const Vec2& d : rays_of) {
            const double denominator = cross(d, e);
            if (f.inward_normal().dot(d) < 1e-3 || std::abs(denominator) < 1e-9) {
              hi = lo - 1.0;
              break;
            }
            // The ray from f.a + t fu along d meets the opening's line at distance lambda(t),
            // at mu(t) metres from a: both linear in t.
            const double cos_beta = std::abs(d.dot(n));
            const auto clear = [&](bool arc) { return arc ? rho * (1.0 / cos_beta - 1.0) + kClear : kClear; };
            keep_where(cross(r0, e) / denominator, -cross(fu, e) / denominator, 1e-6,
                       std::numeric_limits<double>::infinity(), lo, hi);  // ahead of the face, at any distance
            keep_where(cross(r0, d) / denominator, -cross(fu, d) / denominator, clear(o.arc_a), w - clear(o.arc_b), lo, hi);
          }
          if (hi - lo < min_segment) continue;
          // The central ray from the middle reaches the opening before it meets dC.
          const Vec2 centre = direction(u);
          const Vec2 x = f.a + 0.5 * (lo + hi) * fu;
          const double to_line = cross(o.a - x, e) / cross(centre, e);
          const std::optional<RayHit> hit = rays.shoot(x, centre);
          if (!hit || hit->distance < to_line - tol) continue;
          if (index.snuggest(ref.index, lo, hi, tol) <= kSnug * (hi - lo)) continue;
          if (taken.snuggest(ref.index, lo, hi, tol) <= kSnug * (hi - lo)) continue;
          taken.add(ref.index, lo, hi);
          out.push_back(node_on(f, ref.index, lo, hi, kGapLayer));
        }
      }
  }
  return out;
}

std::vector<Node> landing_segments(const RayShooter& rays, const std::vector<Node>& nodes,
                                   std::size_t sources_begin, const LandingSettings& s) {
  const ConfigurationSpace& cs = rays.cspace();
  const auto& faces = cs.faces();
  const double tol = cs.tolerance();
  const double theta = s.theta_max;
  const FaceIndex index(static_cast<std::size_t>(cs.primitive_count()), nodes);

  // Images of every safe action from each source, headings theta/2 apart into C.
  std::vector<std::vector<Candidate>> per_source(nodes.size() - sources_begin);
  std::atomic<std::size_t> next{sources_begin};
  const double step = 0.5 * theta;
  const double margin = 1e-6;
  const double lo = -std::numbers::pi / 2 + theta + margin;
  const double hi = std::numbers::pi / 2 - theta - margin;
  const auto work = [&] {
    for (std::size_t i = next++; i < nodes.size(); i = next++) {
      const StateSegment from = state_of(nodes[i], cs);
      const double base = angle_of(from.inward);
      std::vector<Candidate>& out = per_source[i - sources_begin];
      // The fan's headings, every third asked first: two safe neighbours 1.5 theta apart
      // on one face bracket the two between them (SafeActionsFrom: no ray for those).
      std::vector<double> fan;
      for (double rel = lo + 0.5 * step; rel < hi; rel += step) fan.push_back(rel);
      SafeActionsFrom actions(rays, from, theta);
      std::vector<std::optional<Transition>> landed(fan.size());
      for (const bool anchors : {true, false})
        for (std::size_t k = 0; k < fan.size(); ++k)
          if ((k % kFanStride == 0 || k + 1 == fan.size()) == anchors) landed[k] = actions(base + fan[k]);
      for (const std::optional<Transition>& t : landed) {
        if (!t) continue;
        const bool on_arc = cs.is_arc(t->face);
        if (on_arc && s.max_new_on_arcs == 0) continue;
        const double g_length = cs.primitive_length(t->face);
        double s0 = 0.0;
        double s1 = 0.0;
        if (on_arc) {
          const Arc& arc = cs.arc_of(t->face);
          s0 = std::max(0.0, arc.arc_length_of(t->p));
          s1 = std::min(g_length, arc.arc_length_of(t->q));
        } else {
          const Face& g = faces[static_cast<std::size_t>(t->face)];
          s0 = std::max(0.0, g.unit().dot(t->p - g.a));
          s1 = std::min(g_length, g.unit().dot(t->q - g.a));
        }
        if (s1 - s0 < s.min_segment) {  // widen to the shortest segment, inside the primitive
          const double half = 0.5 * std::min(s.min_segment, g_length);
          const double mid = std::clamp(0.5 * (s0 + s1), half, g_length - half);
          s0 = std::max(0.0, mid - half);
          s1 = std::min(g_length, mid + half);
        }
        const double length = s1 - s0;
        // On an arc no node may hold it yet: ranked against the whole arc instead.
        const double holder = std::min(index.snuggest(t->face, s0, s1, tol), on_arc ? g_length : kUnheld);
        if (holder <= s.snug * length) continue;
        Candidate c;
        c.face = t->face;
        c.level = static_cast<int>(std::ceil(std::log(length / s.min_segment) / std::log(kLevelRatio) - 1e-9));
        const double unit = s.min_segment * std::pow(kLevelRatio, c.level) / kUnitsPerLevel;
        c.i0 = static_cast<long>(std::floor((s0 - 10 * tol) / unit));
        c.i1 = static_cast<long>(std::ceil((s1 + 10 * tol) / unit));
        c.s0 = std::max(0.0, static_cast<double>(c.i0) * unit);
        c.s1 = std::min(g_length, static_cast<double>(c.i1) * unit);
        c.score = holder / length;
        // Neighbouring headings often land in one canonical segment: only its best score
        // matters below, so a run of them is kept as one.
        if (!out.empty() && out.back().key() == c.key()) {
          out.back().score = std::max(out.back().score, c.score);
          continue;
        }
        out.push_back(c);
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < s.threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();

  // One per canonical segment (the best score; candidates with one key differ in score
  // only), in key order: grouped by primitive first (counting), then each group sorted.
  std::vector<std::size_t> begins(static_cast<std::size_t>(cs.primitive_count()) + 1, 0);
  for (const auto& v : per_source)
    for (const Candidate& c : v) ++begins[static_cast<std::size_t>(c.face) + 1];
  for (std::size_t f = 1; f < begins.size(); ++f) begins[f] += begins[f - 1];
  std::vector<Candidate> all(begins.back());
  {
    std::vector<std::size_t> at(begins.begin(), begins.end() - 1);
    for (const auto& v : per_source)
      for (const Candidate& c : v) all[at[static_cast<std::size_t>(c.face)]++] = c;
  }
  const auto by_key = [](const Candidate& a, const Candidate& b) {
    if (a.key() != b.key()) return a.key() < b.key();
    return a.score > b.score;
  };
  for (std::size_t f = 0; f + 1 < begins.size(); ++f)
    std::sort(all.begin() + static_cast<std::ptrdiff_t>(begins[f]), all.begin() + static_cast<std::ptrdiff_t>(begins[f + 1]),
              by_key);
  all.erase(std::unique(all.begin(), all.end(), [](const Candidate& a, const Candidate& b) { return a.key() == b.key(); }),
            all.end());
  // Faces and arcs each up to their own limit, faces first; within each, highest score
  // first and then by key (a total order). A candidate that a node taken before it in this
  // round holds snugly is skipped, as it would be for a node already in the graph: dense
  // fans give many nearly equal images of one place, which took the budget from other places
  // (room_32_32_4, rooms joined by doors: at 2 degrees 0.647 -> 0.908 of W).
  std::vector<Node> out;
  const auto by_score = [](const Candidate& a, const Candidate& b) {
    return a.score != b.score ? a.score > b.score : a.key() < b.key();
  };
  const auto arcs_begin =
      std::stable_partition(all.begin(), all.end(), [&](const Candidate& c) { return !cs.is_arc(c.face); });
  FaceIndex taken(static_cast<std::size_t>(cs.primitive_count()));
  for (const auto& [first, last, limit] : {std::tuple{all.begin(), arcs_begin, s.max_new},
                                           std::tuple{arcs_begin, all.end(), s.max_new_on_arcs}}) {
    std::sort(first, last, by_score);
    std::size_t count = 0;
    for (auto c = first; c != last && count < limit; ++c) {
      if (taken.snuggest(c->face, c->s0, c->s1, tol) <= s.snug * (c->s1 - c->s0)) continue;
      taken.add(c->face, c->s0, c->s1);
      out.push_back(node_on_primitive(cs, c->face, c->s0, c->s1, kLandingLayer + c->level));
      ++count;
    }
  }
  return out;
}

}  // namespace surecover
