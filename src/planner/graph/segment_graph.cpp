// Purpose: edge construction: candidate targets found by rays, then per candidate the
// analytic heading interval and the safe-action test at its middle. Parallel over source
// nodes, deterministic output.
#include "planner/graph/segment_graph.h"

#include "planner/graph/heading_interval.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <limits>
#include <numbers>
#include <optional>
#include <thread>

namespace surecover {
namespace {

// Margin (radians) kept between an extremal heading and the source face's direction.
constexpr double kHeadingMargin = 1e-6;

// Headings asked first in a face's targets are at most this many theta_max apart, under the
// 2 that lets two safe ones bracket those between (SafeActionsFrom).
constexpr double kAnchorSpacing = 1.9;

// Radians taken off 2 theta_max in the subtended-angle test (rounding of hit points).
constexpr double kSpreadSlack = 1e-6;

// The margin to give landing_actions around `from.inward`: from a sub-arc the headings must
// point away from the centre at both ends, half its angular span either side of the middle.
double heading_margin(const ConfigurationSpace& cs, const StateSegment& from) {
  if (from.face < 0 || !cs.is_arc(from.face)) return kHeadingMargin;
  const double radius = cs.arc_of(from.face).radius;
  return kHeadingMargin + std::asin(std::min(1.0, 0.5 * (from.q - from.p).norm() / radius));
}

// Does segment [a, b] subtend an angle of at least phi (given as cos, sin; phi in [0, pi))
// from x, counter-clockwise from a to b? With c = cross, d = dot of a - x and b - x, the
// angle is atan2(c, d) in (0, pi) for c > 0, and angle >= phi iff sin(angle - phi) >= 0.
bool subtends_at_least(const Vec2& x, const Vec2& a, const Vec2& b, double cos_phi, double sin_phi) {
  const Vec2 da = a - x;
  const Vec2 db = b - x;
  const double c = cross(da, db);
  return c > 0.0 && c * cos_phi - da.dot(db) * sin_phi >= 0.0;
}

}  // namespace

std::vector<int> nodes_holding(const std::vector<Node>& nodes, const ConfigurationSpace& cs, const StateSegment& at) {
  std::vector<int> out;
  if (at.face < 0) return out;
  const Face& face = cs.faces()[static_cast<std::size_t>(at.face)];
  const double s = face.unit().dot(at.p - face.a);
  for (std::size_t v = 0; v < nodes.size(); ++v) {
    const Node& n = nodes[v];
    if (n.face == at.face && s >= n.start - cs.tolerance() && s <= n.start + n.length + cs.tolerance())
      out.push_back(static_cast<int>(v));
  }
  return out;
}

std::size_t SegmentGraph::sources_built() const {
  return static_cast<std::size_t>(std::count(built_.begin(), built_.end(), char{1}));
}

std::span<const Edge> SegmentGraph::out_edges(int node) const {
  const auto n = static_cast<std::size_t>(node);
  return {edges_.data() + out_offsets_[n], out_offsets_[n + 1] - out_offsets_[n]};
}

StateSegment SegmentGraph::state_of(int node, const ConfigurationSpace& cspace) const {
  return surecover::state_of(nodes_[static_cast<std::size_t>(node)], cspace);
}

Vec2 middle_state(const Node& n, const ConfigurationSpace& cspace) {
  if (cspace.is_arc(n.face)) return cspace.arc_of(n.face).point_at_length(n.start + 0.5 * n.length);
  return 0.5 * (n.p + n.q);
}

StateSegment state_of(const Node& n, const ConfigurationSpace& cspace) {
  if (cspace.is_arc(n.face)) {
    const Arc& arc = cspace.arc_of(n.face);
    return {n.p, n.q, (middle_state(n, cspace) - arc.centre) / arc.radius, n.face};
  }
  return {n.p, n.q, cspace.faces()[static_cast<std::size_t>(n.face)].inward_normal(), n.face};
}

std::vector<Edge> SegmentGraph::edges_from(const RayShooter& rays, const StateSegment& from,
                                           std::int32_t source_id, double theta_max) const {
  std::vector<std::size_t> all(nodes_.size());
  for (std::size_t j = 0; j < all.size(); ++j) all[j] = j;
  return edges_to(rays, from, source_id, theta_max, all);
}

std::vector<Edge> SegmentGraph::edges_to(const RayShooter& rays, const StateSegment& from,
                                         std::int32_t source_id, double theta_max,
                                         std::span<const std::size_t> targets) const {
  std::vector<Edge> out;
  const ConfigurationSpace& cs = rays.cspace();
  const double tol = cs.tolerance();
  const double pad = candidate_pad(cs);
  const auto& faces = cs.faces();
  const double spread = std::max(0.0, 2.0 * theta_max - kSpreadSlack);
  const double cos_spread = std::cos(spread);
  const double sin_spread = std::sin(spread);
  const double inward_angle = angle_of(from.inward);
  const double margin = heading_margin(cs, from);
  const LandingActions landing(inward_angle, theta_max, margin);
  SafeActionsFrom actions(rays, from, theta_max);
  struct Test {
    std::size_t j;       // target node
    double u;            // heading, radians
    double rel;          // u relative to from.inward
    std::optional<Transition> next;
  };
  std::vector<Test> tests;
  std::vector<std::size_t> order;
  std::vector<char> anchor;
  std::size_t k = 0;
  while (k < targets.size()) {
    const std::size_t g = static_cast<std::size_t>(nodes_[targets[k]].face);
    std::size_t face_end = k;
    while (face_end < targets.size() && static_cast<std::size_t>(nodes_[targets[face_end]].face) == g) ++face_end;
    const std::span<const std::size_t> on_face = targets.subspan(k, face_end - k);
    k = face_end;
    if (static_cast<int>(g) == from.face) continue;
    const bool on_arc = cs.is_arc(static_cast<int>(g));
    Vec2 gdir = Vec2::Zero();
    if (!on_arc) {
      const Face& face = faces[g];
      // The target face must lie (partly) in front of the source, and the source behind
      // nothing of it: both start points strictly on the target's inner side.
      if (from.inward.dot(face.a - from.p) <= tol && from.inward.dot(face.b - from.p) <= tol &&
          from.inward.dot(face.a - from.q) <= tol && from.inward.dot(face.b - from.q) <= tol)
        continue;
      gdir = face.unit();
      if (cross(gdir, from.p - face.a) <= tol || cross(gdir, from.q - face.a) <= tol) continue;
      if (!landing(from.p, from.q, face.a, face.b)) continue;
    }
    // The targets' headings (the middles of their landing intervals), then the safe-action
    // test at each: headings up to 1.9 theta_max apart asked first, so that two safe ones
    // bracket those between (SafeActionsFrom); the edges in the targets' order.
    tests.clear();
    actions.forget();
    for (const std::size_t j : on_face) {
      const Node& target = nodes_[j];
      // On an arc the target is the chord: rays that cross it between the sub-arc's ends
      // crossed the sub-arc first (it bulges towards the source), so the chord's heading
      // interval is a safe choice.
      Vec2 along = gdir;
      if (on_arc) {
        const double chord = (target.q - target.p).norm();
        if (chord <= tol) continue;
        along = (target.q - target.p) / chord;
      }
      // Every ray from p and from q with a heading in [u - theta, u + theta] lands in the
      // target (the safe quadrilateral holds them), so the target, padded against rounding,
      // subtends at least 2 theta from both: a test without atan2 that most pairs fail.
      const Vec2 a = target.p - pad * along;
      const Vec2 b = target.q + pad * along;
      if (!subtends_at_least(from.p, a, b, cos_spread, sin_spread) ||
          !subtends_at_least(from.q, a, b, cos_spread, sin_spread))
        continue;
      const auto interval = landing(from.p, from.q, target.p, target.q);
      if (!interval) continue;
      tests.push_back({j, wrap_angle(interval->middle()), wrap_angle(interval->middle() - inward_angle), std::nullopt});
    }
    order.resize(tests.size());
    for (std::size_t t = 0; t < tests.size(); ++t) order[t] = t;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return tests[a].rel != tests[b].rel ? tests[a].rel < tests[b].rel : a < b;
    });
    // Anchors: the first and the last heading, and each time the next heading is out of
    // reach of the last anchor, the furthest one within reach (or that next one itself).
    anchor.assign(tests.size(), 0);
    if (!order.empty()) anchor[order.front()] = anchor[order.back()] = 1;
    for (std::size_t i = 1, last = 0; i < order.size(); ++i)
      while (tests[order[i]].rel - tests[order[last]].rel > kAnchorSpacing * theta_max) {
        last = i - 1 > last ? i - 1 : i;
        anchor[order[last]] = 1;
      }
    for (const bool anchors : {true, false})
      for (const std::size_t t : order)
        if (static_cast<bool>(anchor[t]) == anchors) tests[t].next = actions(tests[t].u);
    for (const Test& test : tests) {
      const std::size_t j = test.j;
      const Node& target = nodes_[j];
      const double u = test.u;
      const std::optional<Transition>& next = test.next;
      if (!next || next->face != static_cast<int>(g)) continue;
      // Landing inside the target, by arc length along its face or arc.
      double sp = 0.0;
      double sq = 0.0;
      if (on_arc) {
        const Arc& arc = cs.arc_of(target.face);
        sp = arc.arc_length_of(next->p);
        sq = arc.arc_length_of(next->q);
      } else {
        sp = gdir.dot(next->p - faces[g].a);
        sq = gdir.dot(next->q - faces[g].a);
      }
      if (sp < target.start - tol || sq > target.start + target.length + tol) continue;
      out.push_back({source_id, static_cast<std::int32_t>(j), u, next->p, next->q});
    }
  }
  return out;
}

double SegmentGraph::candidate_pad(const ConfigurationSpace& cspace) {
  // Around a ray's first hit, metres: covers the shooter's rounding and a primitive that
  // touches the swept quadrilateral within the safe-action tolerance (1e-9 x size).
  return 1e4 * cspace.tolerance();
}

template <typename Fn>
void SegmentGraph::for_each_node_meeting(std::size_t face, double lo, double hi, double pad, Fn&& fn) const {
  for (std::size_t r = face_runs_[face]; r < face_runs_[face + 1]; ++r) {
    const Run& run = runs_[r];
    const auto run_end = by_start_.begin() + static_cast<std::ptrdiff_t>(run.end);
    // Nodes of the run with start in [lo - max_length - pad, hi + pad], then by length.
    auto it = std::lower_bound(by_start_.begin() + static_cast<std::ptrdiff_t>(run.begin), run_end,
                               lo - run.max_length - pad,
                               [&](std::size_t j, double v) { return nodes_[j].start < v; });
    for (; it != run_end; ++it) {
      const Node& n = nodes_[*it];
      if (n.start > hi + pad) break;
      if (n.start + n.length + pad >= lo) fn(*it);
    }
  }
}

void SegmentGraph::add_nodes_meeting(std::size_t face, double lo, double hi, double pad,
                                     std::vector<std::uint64_t>& found) const {
  for_each_node_meeting(face, lo, hi, pad, [&](std::size_t j) { found[j >> 6] |= std::uint64_t{1} << (j & 63); });
}

std::vector<std::size_t> SegmentGraph::reachable_candidates(const RayShooter& rays, const StateSegment& from,
                                                            double theta_max) const {
  const ConfigurationSpace& cs = rays.cspace();
  const double pad = candidate_pad(cs);
  // A state of `from`: the chord's middle, or on a sub-arc the arc's middle.
  Vec2 middle = 0.5 * (from.p + from.q);
  if (from.face >= 0 && cs.is_arc(from.face)) {
    const Arc& arc = cs.arc_of(from.face);
    middle = arc.centre + arc.radius * from.inward;
  }
  const double base = angle_of(from.inward);
  // Bit j: node j is a candidate (cleared at every call).
  thread_local std::vector<std::uint64_t> found;
  found.assign((nodes_.size() + 63) / 64, 0);
  // Faces hit by consecutive rays, with the range of arc lengths hit on each: the nodes
  // meeting the range hold every hit point of those rays (and perhaps a few more).
  struct Window {
    std::size_t face;
    double lo, hi;
    int last_ray;
  };
  std::vector<Window> open;
  const auto flush_older_than = [&](int ray) {
    for (std::size_t w = 0; w < open.size();) {
      if (open[w].last_ray >= ray) {
        ++w;
        continue;
      }
      add_nodes_meeting(open[w].face, open[w].lo, open[w].hi, pad, found);
      open[w] = open.back();
      open.pop_back();
    }
  };
  // Headings base - pi/2 + theta/2 + i theta: every heading range [u - theta, u + theta]
  // into C holds one of them at least theta/2 inside its ends.
  for (int i = 0;; ++i) {
    const double relative = -std::numbers::pi / 2 + (i + 0.5) * theta_max;
    if (relative >= std::numbers::pi / 2) break;
    const auto hit = rays.shoot(middle, base + relative);
    if (hit) {
      const std::vector<int>& near = primitives_near_[static_cast<std::size_t>(cs.primitive_id(hit->primitive))];
      for (const int g : near) {
        if (g == from.face) continue;
        double s = 0.0;  // arc length of the hit point along primitive g
        if (cs.is_arc(g)) {
          const Arc& arc = cs.arc_of(g);
          if (std::abs((hit->point - arc.centre).norm() - arc.radius) > pad) continue;
          s = arc.arc_length_of(hit->point);
          if (s < -pad || s > arc.length() + pad) continue;
        } else {
          const Face& face = cs.faces()[static_cast<std::size_t>(g)];
          if (distance_to_segment(hit->point, face.a, face.b) > pad) continue;
          s = face.unit().dot(hit->point - face.a);
        }
        const auto w = std::find_if(open.begin(), open.end(),
                                    [&](const Window& x) { return x.face == static_cast<std::size_t>(g); });
        if (w != open.end()) {
          w->lo = std::min(w->lo, s);
          w->hi = std::max(w->hi, s);
          w->last_ray = i;
        } else {
          open.push_back({static_cast<std::size_t>(g), s, s, i});
        }
      }
    }
    flush_older_than(i);
  }
  flush_older_than(std::numeric_limits<int>::max());
  std::vector<std::size_t> candidates;  // in increasing order
  for (std::size_t w = 0; w < found.size(); ++w)
    for (std::uint64_t bits = found[w]; bits != 0; bits &= bits - 1)
      candidates.push_back(64 * w + static_cast<std::size_t>(std::countr_zero(bits)));
  return candidates;
}

void SegmentGraph::index_candidates(const RayShooter& rays) {
  const ConfigurationSpace& cs = rays.cspace();
  const double pad = candidate_pad(cs);
  const Vec2 pad2(pad, pad);
  // Arcs only when some node lies on one (the paper's graph has none).
  const bool arc_nodes = std::any_of(nodes_.begin(), nodes_.end(), [&](const Node& n) { return cs.is_arc(n.face); });
  std::vector<PrimitiveRef> near;
  const auto primitives_meeting = [&](const Vec2& lo, const Vec2& hi) {
    near.clear();
    rays.primitives_near(lo - pad2, hi + pad2, near);
    std::vector<int> ids;
    for (const PrimitiveRef& ref : near)
      if (ref.is_face() || arc_nodes) ids.push_back(cs.primitive_id(ref));
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    return ids;
  };
  primitives_near_.clear();
  for (const Face& f : cs.faces()) primitives_near_.push_back(primitives_meeting(f.a.cwiseMin(f.b), f.a.cwiseMax(f.b)));
  for (const Arc& a : cs.arcs()) {
    const Vec2 r(a.radius, a.radius);
    primitives_near_.push_back(primitives_meeting(a.centre - r, a.centre + r));
  }

  const std::size_t face_count = face_begin_.size() - 1;
  by_start_.clear();
  runs_.clear();
  face_runs_.assign(face_count + 1, 0);
  for (std::size_t f = 0; f < face_count; ++f) {
    std::vector<std::size_t> on_face;
    for (std::size_t j = face_begin_[f]; j < face_begin_[f + 1]; ++j) on_face.push_back(j);
    std::stable_sort(on_face.begin(), on_face.end(), [&](std::size_t a, std::size_t b) {
      return nodes_[a].layer != nodes_[b].layer ? nodes_[a].layer < nodes_[b].layer : nodes_[a].start < nodes_[b].start;
    });
    for (std::size_t i = 0; i < on_face.size();) {
      Run run;
      run.begin = by_start_.size();
      const int layer = nodes_[on_face[i]].layer;
      for (; i < on_face.size() && nodes_[on_face[i]].layer == layer; ++i) {
        const Node& n = nodes_[on_face[i]];
        run.max_length = std::max(run.max_length, n.length);
        by_start_.push_back(on_face[i]);
      }
      run.end = by_start_.size();
      runs_.push_back(run);
    }
    face_runs_[f + 1] = runs_.size();
  }
}

SegmentGraph SegmentGraph::build(const RayShooter& rays, std::vector<Node> nodes,
                                 const GraphOptions& options) {
  SegmentGraph graph;
  graph.nodes_ = std::move(nodes);
  const ConfigurationSpace& cs = rays.cspace();
  graph.face_count_ = cs.faces().size();
  const auto face_count = static_cast<std::size_t>(cs.primitive_count());
  graph.face_begin_.assign(face_count + 1, 0);
  for (const Node& n : graph.nodes_) ++graph.face_begin_[static_cast<std::size_t>(n.face) + 1];
  for (std::size_t f = 0; f < face_count; ++f) graph.face_begin_[f + 1] += graph.face_begin_[f];

  graph.index_candidates(rays);

  const std::size_t n_nodes = graph.nodes_.size();
  // Candidates by rays cost about pi / theta_max rays per node, testing every node costs
  // n_nodes cheap tests; measured break-even about 12 tests per ray (docs/PERFORMANCE.md).
  const bool by_rays = options.targets == TargetSearch::kRays ||
                       (options.targets == TargetSearch::kAuto &&
                        12.0 * std::numbers::pi / options.theta_max < static_cast<double>(n_nodes));
  std::vector<std::size_t> all;
  if (!by_rays)
    for (std::size_t j = 0; j < n_nodes; ++j) all.push_back(j);
  std::vector<std::vector<Edge>> per_node(n_nodes);
  // The out-edges of `sources`, on the threads (each source's alone: any order gives the same).
  const auto build_sources = [&](const std::vector<std::size_t>& sources) {
    std::atomic<std::size_t> next{0};
    const auto worker = [&] {
      for (std::size_t k = next++; k < sources.size(); k = next++) {
        const std::size_t i = sources[k];
        const StateSegment from = graph.state_of(static_cast<int>(i), cs);
        const auto id = static_cast<std::int32_t>(i);
        per_node[i] = by_rays ? graph.edges_to(rays, from, id, options.theta_max,
                                               graph.reachable_candidates(rays, from, options.theta_max))
                              : graph.edges_to(rays, from, id, options.theta_max, all);
      }
    };
    const int threads = std::min(std::max(1, options.threads), static_cast<int>(std::max<std::size_t>(1, sources.size())));
    if (threads == 1) {
      worker();
    } else {
      std::vector<std::thread> pool;
      for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
      for (auto& t : pool) t.join();
    }
  };
  if (!options.reach_from) {
    std::vector<std::size_t> sources;
    for (std::size_t i = 0; i < n_nodes; i += std::max<std::size_t>(1, options.source_stride)) sources.push_back(i);
    build_sources(sources);
    graph.built_.assign(n_nodes, 0);
    for (const std::size_t v : sources) graph.built_[v] = 1;
  } else {
    // Wave by wave from the start's nodes: each wave's out-edges, then the nodes that they
    // and the relaxations (the nodes holding a reached node, within ten times C's
    // tolerance: more than the router's relaxations ask, and a superset is safe) reach for
    // the first time.
    const double hold_tol = 10.0 * cs.tolerance();
    std::vector<char>& reached = graph.built_;
    reached.assign(n_nodes, 0);
    std::vector<std::size_t> wave;
    const auto reach = [&](std::size_t v) {
      if (!reached[v]) reached[v] = 1, wave.push_back(v);
    };
    std::vector<int> seeds = nodes_holding(graph.nodes_, cs, *options.reach_from);
    if (seeds.empty())
      for (const Edge& e : graph.edges_from(rays, *options.reach_from, -1, options.theta_max)) seeds.push_back(e.target);
    for (const int v : seeds) reach(static_cast<std::size_t>(v));
    while (!wave.empty()) {
      const std::vector<std::size_t> sources = std::move(wave);
      wave.clear();
      build_sources(sources);
      for (const std::size_t v : sources) {
        for (const Edge& e : per_node[v]) reach(static_cast<std::size_t>(e.target));
        const Node& n = graph.nodes_[v];
        graph.for_each_node_meeting(static_cast<std::size_t>(n.face), n.start + n.length, n.start, hold_tol, reach);
      }
    }
  }
  graph.out_offsets_.assign(n_nodes + 1, 0);
  std::size_t total = 0;
  for (std::size_t i = 0; i < n_nodes; ++i) total += per_node[i].size();
  graph.edges_.reserve(total);
  for (std::size_t i = 0; i < n_nodes; ++i) {
    graph.out_offsets_[i] = graph.edges_.size();
    graph.edges_.insert(graph.edges_.end(), per_node[i].begin(), per_node[i].end());
    std::vector<Edge>().swap(per_node[i]);
  }
  graph.out_offsets_[n_nodes] = graph.edges_.size();
  return graph;
}

}  // namespace surecover
