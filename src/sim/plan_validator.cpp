// Purpose: execute a claimed plan in the independent disk simulator under many disturbance sequences and check its claims.
#include "sim/plan_validator.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <random>
#include <stdexcept>
#include <utility>

namespace surecover::sim {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr std::size_t kMaxKeptViolations = 20;

// Rejection sampling drops a polygon after this many consecutive misses in its bounding box;
// only a polygon whose even-odd interior is almost empty (self-overlapping holes) gets there.
constexpr int kMaxConsecutiveMisses = 1'000'000;

// Tag mixed into the seed of the disturbance stream so that it differs from the sampling one.
constexpr std::uint64_t kDisturbanceStreamTag = 0xd1b54a32d192ed03ULL;

// Maps 64 random bits to a double uniform in [0, 1) with 53 random bits; unlike
// std::uniform_real_distribution the result is the same on every standard library.
double unit_interval(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

// SplitMix64 finaliser: turns related seeds into unrelated ones.
std::uint64_t mix_seed(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// Squared distance from x to the closed segment [a, b] (hot loop: no square root).
double squared_distance_to_segment(Point x, Point a, Point b) {
  const double ex = b.x - a.x;
  const double ey = b.y - a.y;
  const double length_sq = ex * ex + ey * ey;
  double s = 0.0;
  if (length_sq > 0.0) s = std::clamp(((x.x - a.x) * ex + (x.y - a.y) * ey) / length_sq, 0.0, 1.0);
  const double dx = x.x - (a.x + s * ex);
  const double dy = x.y - (a.y + s * ey);
  return dx * dx + dy * dy;
}

double distance_to_segment(Point x, Point a, Point b) { return std::sqrt(squared_distance_to_segment(x, a, b)); }

// Shoelace area of a ring, any orientation, open or closed; always >= 0.
double ring_area(const std::vector<Point>& ring) {
  double twice_area = 0.0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Point& a = ring[i];
    const Point& b = ring[(i + 1) % ring.size()];
    twice_area += a.x * b.y - b.x * a.y;
  }
  return std::abs(twice_area) / 2.0;
}

// Flips `inside` once per crossing of the ray from x towards +x with an edge of the ring.
void toggle_crossings(Point x, const std::vector<Point>& ring, bool& inside) {
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Point& a = ring[i];
    const Point& b = ring[(i + 1) % ring.size()];
    if ((a.y > x.y) != (b.y > x.y)) {
      const double crossing_x = a.x + (x.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (x.x < crossing_x) inside = !inside;
    }
  }
}

// Even-odd membership over the outer ring and all holes of one polygon.
bool inside_polygon(Point x, const RegionPolygon& polygon) {
  bool inside = false;
  toggle_crossings(x, polygon.outer, inside);
  for (const auto& hole : polygon.holes) toggle_crossings(x, hole, inside);
  return inside;
}

struct Box {
  double min_x = kInfinity;
  double min_y = kInfinity;
  double max_x = -kInfinity;
  double max_y = -kInfinity;
  void add(Point p) {
    min_x = std::min(min_x, p.x);
    min_y = std::min(min_y, p.y);
    max_x = std::max(max_x, p.x);
    max_y = std::max(max_y, p.y);
  }
};

// `count` points uniform in the union of the claimed polygons (assumed disjoint): a polygon is
// chosen with probability proportional to its area, then a point is rejection-sampled in its
// bounding box. Deterministic given the seed.
std::vector<Point> sample_region(const std::vector<RegionPolygon>& region, int count,
                                 std::uint64_t seed) {
  std::vector<double> weights;
  std::vector<Box> boxes;
  for (const RegionPolygon& polygon : region) {
    double area = ring_area(polygon.outer);
    for (const auto& hole : polygon.holes) area -= ring_area(hole);
    weights.push_back(std::max(area, 0.0));
    Box box;
    for (const Point& p : polygon.outer) box.add(p);
    boxes.push_back(box);
  }
  std::vector<Point> points;
  if (count <= 0) return points;
  points.reserve(static_cast<std::size_t>(count));
  std::mt19937_64 rng(seed);
  while (points.size() < static_cast<std::size_t>(count)) {
    std::vector<double> cumulative;
    double total = 0.0;
    for (double w : weights) cumulative.push_back(total += w);
    if (!(total > 0.0)) break;  // empty region (or every polygon dropped): no points
    const double pick = unit_interval(rng()) * total;
    std::size_t chosen = static_cast<std::size_t>(
        std::upper_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin());
    // pick can round up to total; fall back to the last polygon with positive weight.
    if (chosen == weights.size()) chosen = weights.size() - 1;
    while (weights[chosen] == 0.0) --chosen;
    const Box& box = boxes[chosen];
    bool accepted = false;
    for (int attempt = 0; attempt < kMaxConsecutiveMisses && !accepted; ++attempt) {
      const Point candidate{box.min_x + unit_interval(rng()) * (box.max_x - box.min_x),
                            box.min_y + unit_interval(rng()) * (box.max_y - box.min_y)};
      if (inside_polygon(candidate, region[chosen])) {
        points.push_back(candidate);
        accepted = true;
      }
    }
    if (!accepted) weights[chosen] = 0.0;
  }
  return points;
}

// A uniform grid over a fixed point set, for finding the points near a segment quickly.
class PointGrid {
 public:
  explicit PointGrid(const std::vector<Point>& points) {
    if (points.empty()) return;
    for (const Point& p : points) box_.add(p);
    const double width = box_.max_x - box_.min_x;
    const double height = box_.max_y - box_.min_y;
    // About one point per cell, at most kMaxCellsPerAxis cells along either axis.
    const double per_point = std::sqrt(width * height / static_cast<double>(points.size()));
    cell_ = std::max({per_point, std::max(width, height) / kMaxCellsPerAxis, 1e-9});
    columns_ = static_cast<int>(width / cell_) + 1;
    rows_ = static_cast<int>(height / cell_) + 1;
    std::vector<int> cell_of(points.size());
    cell_start_.assign(static_cast<std::size_t>(columns_) * rows_ + 1, 0);
    for (std::size_t i = 0; i < points.size(); ++i) {
      cell_of[i] = row_of(points[i].y) * columns_ + column_of(points[i].x);
      ++cell_start_[static_cast<std::size_t>(cell_of[i]) + 1];
    }
    for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
    order_.resize(points.size());
    std::vector<int> next(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < points.size(); ++i) {
      order_[static_cast<std::size_t>(next[static_cast<std::size_t>(cell_of[i])]++)] =
          static_cast<int>(i);
    }
  }

  // Calls visit(index) for every point within `reach` of segment ab (and possibly others).
  template <class Visit>
  void visit_near_segment(Point a, Point b, double reach, Visit&& visit) const {
    if (order_.empty()) return;
    const int c0 = column_of(std::min(a.x, b.x) - reach);
    const int c1 = column_of(std::max(a.x, b.x) + reach);
    const int r0 = row_of(std::min(a.y, b.y) - reach);
    const int r1 = row_of(std::max(a.y, b.y) + reach);
    const double cell_half_diagonal = cell_ * std::sqrt(0.5);
    for (int row = r0; row <= r1; ++row) {
      for (int column = c0; column <= c1; ++column) {
        const Point centre{box_.min_x + (column + 0.5) * cell_, box_.min_y + (row + 0.5) * cell_};
        if (distance_to_segment(centre, a, b) > reach + cell_half_diagonal) continue;
        const std::size_t cell = static_cast<std::size_t>(row) * columns_ + column;
        for (int k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
          visit(order_[static_cast<std::size_t>(k)]);
        }
      }
    }
  }

 private:
  static constexpr double kMaxCellsPerAxis = 1024.0;

  int column_of(double x) const {
    return std::clamp(static_cast<int>(std::floor((x - box_.min_x) / cell_)), 0, columns_ - 1);
  }
  int row_of(double y) const {
    return std::clamp(static_cast<int>(std::floor((y - box_.min_y) / cell_)), 0, rows_ - 1);
  }

  Box box_;
  double cell_ = 1.0;
  int columns_ = 0;
  int rows_ = 0;
  std::vector<int> cell_start_;  // points of cell c are order_[cell_start_[c] .. cell_start_[c+1])
  std::vector<int> order_;
};

// Keeps the worst violations (largest amount first, earliest first among equals) and counts all.
class ViolationLog {
 public:
  void add(Violation violation) {
    ++count_;
    ++by_kind_[violation.kind];
    kept_.push_back({std::move(violation), sequence_++});
    if (kept_.size() >= 4 * kMaxKeptViolations) prune();
  }
  int count() const { return count_; }
  const std::map<std::string, int>& by_kind() const { return by_kind_; }
  std::vector<Violation> worst() {
    prune();
    std::vector<Violation> result;
    for (auto& entry : kept_) result.push_back(entry.violation);
    return result;
  }

 private:
  struct Entry {
    Violation violation;
    long long sequence;
  };
  void prune() {
    const auto worse = [](const Entry& l, const Entry& r) {
      if (l.violation.amount != r.violation.amount) return l.violation.amount > r.violation.amount;
      return l.sequence < r.sequence;
    };
    const std::size_t keep = std::min(kept_.size(), kMaxKeptViolations);
    std::partial_sort(kept_.begin(), kept_.begin() + static_cast<std::ptrdiff_t>(keep), kept_.end(),
                      worse);
    kept_.resize(keep);
  }
  std::vector<Entry> kept_;
  long long sequence_ = 0;
  int count_ = 0;
  std::map<std::string, int> by_kind_;
};

struct TrialPolicy {
  Disturbance kind;
  int phase = 0;  // kAlternating: 0 starts with +theta_max, 1 with -theta_max
};

// The trials, in the order they run: each extreme policy once, both alternating phases, then
// the random policies `random_trials` times each.
std::vector<TrialPolicy> trial_policies(int random_trials) {
  std::vector<TrialPolicy> policies = {{Disturbance::kPlusExtreme, 0},
                                       {Disturbance::kMinusExtreme, 0},
                                       {Disturbance::kAlternating, 0},
                                       {Disturbance::kAlternating, 1}};
  for (int i = 0; i < random_trials; ++i) policies.push_back({Disturbance::kRandomExtreme, 0});
  for (int i = 0; i < random_trials; ++i) policies.push_back({Disturbance::kUniform, 0});
  return policies;
}

// Disturbance theta (radians) of step `step` under `policy`, drawing from `rng` if random.
double disturbance(const TrialPolicy& policy, int step, double theta_max, std::mt19937_64& rng) {
  switch (policy.kind) {
    case Disturbance::kPlusExtreme:
      return theta_max;
    case Disturbance::kMinusExtreme:
      return -theta_max;
    case Disturbance::kAlternating:
      return (step + policy.phase) % 2 == 0 ? theta_max : -theta_max;
    case Disturbance::kRandomExtreme:
      return (rng() >> 63) != 0 ? theta_max : -theta_max;
    case Disturbance::kUniform:
      return theta_max * (2.0 * unit_interval(rng()) - 1.0);
  }
  throw std::logic_error("disturbance: unknown policy");
}

// Checks every region point against the trial's path (start, x1, x2, ...): a point farther than
// radius + tolerance from the polyline is a coverage violation.
void check_coverage(const std::vector<Point>& path, const std::vector<Point>& points,
                    const PointGrid& grid, double radius, double tolerance, int trial,
                    ValidationReport& report, ViolationLog& log) {
  if (points.empty()) return;
  const double reach = radius + tolerance;
  const std::size_t segments = path.size() > 1 ? path.size() - 1 : 1;
  const auto segment = [&path](std::size_t i) {
    return std::pair<Point, Point>{path[i], path[std::min(i + 1, path.size() - 1)]};
  };
  // Exact nearest distance for every point within `reach` of some segment; the others stay
  // at infinity (or at a distance > reach) and get an exact full scan below.
  std::vector<double> nearest(points.size(), kInfinity);  // squared distances first
  for (std::size_t i = 0; i < segments; ++i) {
    const auto [a, b] = segment(i);
    // Copies: clang 14 cannot capture structured bindings in a lambda (a C++20 addition).
    grid.visit_near_segment(a, b, reach, [&, from = a, to = b](int index) {
      double& best = nearest[static_cast<std::size_t>(index)];
      best = std::min(best, squared_distance_to_segment(points[static_cast<std::size_t>(index)], from, to));
    });
  }
  for (std::size_t k = 0; k < points.size(); ++k) {
    nearest[k] = std::sqrt(nearest[k]);
    if (nearest[k] > reach) {
      for (std::size_t i = 0; i < segments; ++i) {
        const auto [a, b] = segment(i);
        nearest[k] = std::min(nearest[k], distance_to_segment(points[k], a, b));
      }
    }
    report.worst_coverage_gap = std::max(report.worst_coverage_gap, nearest[k] - radius);
    if (nearest[k] > reach) {
      log.add(Violation{"coverage", trial, -1, points[k], nearest[k] - reach});
    }
  }
  report.points_checked += static_cast<int>(points.size());
}

// Records how far `position` is from the predicted segment and a violation if beyond tolerance.
// Distance from x to the shorter arc from p to q of the circle about `centre` of `radius`.
double distance_to_arc(Point x, Point p, Point q, Point centre, double radius) {
  const double ex = q.x - p.x;
  const double ey = q.y - p.y;
  const double chord = std::hypot(ex, ey);
  const double dx = x.x - centre.x;
  const double dy = x.y - centre.y;
  const double r = std::hypot(dx, dy);
  const double to_ends = std::min(std::hypot(x.x - p.x, x.y - p.y), std::hypot(x.x - q.x, x.y - q.y));
  if (chord == 0.0 || r == 0.0) return to_ends;
  // The shorter arc holds the directions from the centre between those to p and to q: x's
  // direction is there when its projection from the centre crosses the chord.
  const double px = p.x - centre.x, py = p.y - centre.y, qx = q.x - centre.x, qy = q.y - centre.y;
  const double c_pq = px * qy - py * qx;
  const double c_px = px * dy - py * dx;
  const double c_xq = dx * qy - dy * qx;
  const bool between = (c_pq >= 0.0) ? (c_px >= 0.0 && c_xq >= 0.0) : (c_px <= 0.0 && c_xq <= 0.0);
  const bool same_side = px * dx + py * dy > 0.0 || qx * dx + qy * dy > 0.0;
  if (between && same_side) return std::abs(r - radius);
  return to_ends;
}

void check_position(Point position, const Segment& predicted, double radius, double tolerance, int trial,
                    int step, ValidationReport& report, ViolationLog& log) {
  const double error = predicted.arc_centre
                           ? distance_to_arc(position, predicted.p, predicted.q, *predicted.arc_centre, radius)
                           : distance_to_segment(position, predicted.p, predicted.q);
  report.worst_position_error = std::max(report.worst_position_error, error);
  if (error > tolerance) log.add(Violation{"position", trial, step, position, error - tolerance});
}

// Region points must lie in W and within the Theorem-2 reach rho (1 + 1/sin theta_max) of
// its boundary (NOTES.md): a point farther than that cannot be certainly covered by any plan.
void check_region_bounds(const ClaimedPlan& plan, const std::vector<Point>& points,
                         double tolerance, ViolationLog& log) {
  if (plan.world.rings.empty() || !(plan.theta_max > 0.0)) return;
  RegionPolygon world;
  world.outer = plan.world.rings[0];
  world.holes.assign(plan.world.rings.begin() + 1, plan.world.rings.end());
  const double reach = plan.radius * (1.0 + 1.0 / std::sin(plan.theta_max));
  for (const Point& x : points) {
    double wall = kInfinity;
    for (const auto& ring : plan.world.rings)
      for (std::size_t i = 0; i < ring.size(); ++i)
        wall = std::min(wall, distance_to_segment(x, ring[i], ring[(i + 1) % ring.size()]));
    if (!inside_polygon(x, world) && wall > tolerance) log.add(Violation{"outside_world", -1, -1, x, wall});
    if (wall > reach + tolerance) log.add(Violation{"beyond_envelope", -1, -1, x, wall - reach});
  }
}

}  // namespace

ValidationReport validate_plan(const ClaimedPlan& plan, const ValidationOptions& options) {
  ValidationReport report;
  ViolationLog log;
  const std::vector<Point> points = sample_region(plan.region, options.region_points, options.seed);
  const PointGrid grid(points);
  std::mt19937_64 disturbance_rng(mix_seed(options.seed ^ kDisturbanceStreamTag));
  report.worst_coverage_gap = points.empty() ? 0.0 : -kInfinity;

  const std::vector<TrialPolicy> policies = trial_policies(std::max(options.random_trials, 0));
  const ContactIndex contacts(plan.world, plan.radius);
  std::vector<Point> path;
  for (std::size_t trial_index = 0; trial_index < policies.size(); ++trial_index) {
    const int trial = static_cast<int>(trial_index);
    path.assign(1, plan.start);
    for (std::size_t k = 0; k < plan.steps.size(); ++k) {
      const PlanStep& step = plan.steps[k];
      const int step_index = static_cast<int>(k);
      const double theta = disturbance(policies[trial_index], step_index, plan.theta_max, disturbance_rng);
      check_position(path.back(), step.from, plan.radius, options.position_tolerance, trial, step_index, report, log);
      Point next;
      try {
        next = contacts.drive_until_contact(path.back(), step.heading + theta);
      } catch (const std::runtime_error& error) {
        throw std::runtime_error("validate_plan: trial " + std::to_string(trial) + " step " +
                                 std::to_string(step_index) + ": " + error.what());
      }
      check_position(next, step.to, plan.radius, options.position_tolerance, trial, step_index, report, log);
      path.push_back(next);
      ++report.steps_simulated;
    }
    check_coverage(path, points, grid, plan.radius, options.coverage_tolerance, trial, report, log);
    ++report.trials;
  }
  if (options.check_region_bounds) check_region_bounds(plan, points, options.coverage_tolerance, log);
  report.violation_count = log.count();
  report.violations_by_kind = log.by_kind();
  report.violations = log.worst();
  return report;
}

}  // namespace surecover::sim
