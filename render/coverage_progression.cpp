// Purpose: the coverage progression of a saved plan: distinct step regions built once,
// unions grown block by block, nominal plan lengths by ray shooting.
#include "render/coverage_progression.h"

#include "io/input_error.h"
#include "planner/coverage/certainly_covered.h"
#include "planner/coverage/region_union.h"
#include "planner/cspace/configuration_space.h"
#include "planner/cspace/ray_shooter.h"
#include "planner/geometry/convex_clip.h"
#include "planner/geometry/environment.h"
#include "planner/plan/planner.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <thread>

namespace surecover::render {
namespace {

// A step's possible-state segments, bit for bit, and whether they are sub-arcs: equal keys
// have equal regions.
using StepKey = std::array<double, 10>;

StepKey key_of(const SavedStep& s) {
  return {s.from_p.x(), s.from_p.y(), s.from_q.x(), s.from_q.y(), s.to_p.x(), s.to_p.y(), s.to_q.x(), s.to_q.y(),
          s.from_arc_centre ? 1.0 : 0.0, s.to_arc_centre ? 1.0 : 0.0};
}

// Bounding box (lo, hi) of a ring.
std::pair<Vec2, Vec2> bounds(const Ring& ring) {
  Vec2 lo = ring.front(), hi = ring.front();
  for (const Vec2& v : ring) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  return {lo, hi};
}

}  // namespace

std::vector<std::size_t> block_boundaries(std::size_t steps, std::size_t max_blocks) {
  std::vector<std::size_t> out;
  if (steps == 0 || max_blocks == 0) return out;
  const std::size_t blocks = std::min(steps, max_blocks);
  for (std::size_t b = 1; b <= blocks; ++b) out.push_back((b * steps + blocks - 1) / blocks);  // ceil(b n / m)
  return out;
}

CoverageProgression::CoverageProgression(const SavedPlan& plan, int threads, bool with_region)
    : threads_(std::max(1, threads)), with_region_(with_region) {
  const std::string origin = (plan.dir / "plan.json").string();
  std::unique_ptr<Environment> environment;
  try {
    environment = std::make_unique<Environment>(Environment::from_polygon(plan.environment));
  } catch (const GeometryError& e) {
    throw io::InputError(origin + ": field 'environment_wkt': " + e.what());
  }
  free_area_ = environment->area();

  // Distinct steps in order of first occurrence: the planner's CCR is the union of the
  // regions of its distinct crossed edges, in that order.
  std::map<StepKey, std::size_t> seen;
  std::vector<const SavedStep*> distinct;
  region_of_step_.reserve(plan.steps.size());
  first_occurrence_.reserve(plan.steps.size());
  for (const SavedStep& s : plan.steps) {
    const auto [it, inserted] = seen.emplace(key_of(s), distinct.size());
    region_of_step_.push_back(it->second);
    first_occurrence_.push_back(inserted);
    if (inserted) distinct.push_back(&s);
  }

  // Theorem-1 polygons with the planner's radius (planner.h: kRegionMarginPerSize; less a
  // sub-arc's sagitta, SavedStep::region_radius).
  const double margin = kRegionMarginPerSize * environment->scale();
  regions_.resize(distinct.size());
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t i = next++; i < distinct.size(); i = next++) {
      const SavedStep& s = *distinct[i];
      regions_[i] = certainly_covered(s.from_p, s.from_q, s.to_p, s.to_q, s.region_radius(plan.robot_radius) - margin,
                                      plan.points_per_circle);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads_; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  region_bounds_.reserve(regions_.size());
  for (const MultiPolygon& r : regions_)
    region_bounds_.push_back(r.empty() ? std::pair<Vec2, Vec2>{} : bounds(r.front().outer));

  // The tiles: W's bounding box, grown by rho (every region lies in W), cut kTiles x kTiles,
  // their unions all in the integer frame of that box.
  {
    const Vec2 lo = environment->min_corner() - Vec2(plan.robot_radius, plan.robot_radius);
    const Vec2 hi = environment->max_corner() + Vec2(plan.robot_radius, plan.robot_radius);
    const Vec2 size = (hi - lo) / kTiles;
    tiles_lo_ = lo;
    tile_size_ = size;
    for (int j = 0; j < kTiles; ++j)
      for (int i = 0; i < kTiles; ++i) {
        const Vec2 tile_lo = lo + Vec2(i * size.x(), j * size.y());
        Vec2 tile_hi = lo + Vec2((i + 1) * size.x(), (j + 1) * size.y());
        if (i + 1 == kTiles) tile_hi.x() = hi.x();
        if (j + 1 == kTiles) tile_hi.y() = hi.y();
        tiles_.push_back(Tile{.lo = tile_lo,
                              .hi = tile_hi,
                              .ring = {tile_lo, {tile_hi.x(), tile_lo.y()}, tile_hi, {tile_lo.x(), tile_hi.y()}},
                              .union_so_far = GrowingUnion(lo, hi),
                              .covered = {}});
      }
  }

  // The nominal execution: from the start, drive along each commanded heading to dC.
  plan_lengths_.assign(plan.steps.size() + 1, 0.0);
  try {
    const ConfigurationSpace cspace = ConfigurationSpace::build(*environment, plan.robot_radius);
    const RayShooter rays(cspace);
    Vec2 x = plan.start;
    bool stuck = false;  // a ray that hits nothing ends the nominal path (as in the planner)
    for (std::size_t k = 0; k < plan.steps.size(); ++k) {
      double driven = 0.0;
      if (!stuck) {
        const auto hit = rays.shoot(x, plan.steps[k].u_deg * std::numbers::pi / 180.0);
        if (hit) {
          driven = hit->distance;
          x = hit->point;
        } else {
          stuck = true;
        }
      }
      plan_lengths_[k + 1] = plan_lengths_[k] + driven;
    }
  } catch (const GeometryError& e) {
    throw io::InputError(origin + ": the robot of radius " + std::to_string(plan.robot_radius) +
                         " fits nowhere in W: " + e.what());
  }
}

CoverageProgression::~CoverageProgression() = default;

const CoverageSnapshot& CoverageProgression::advance_to(std::size_t steps) {
  if (steps < current_.steps || steps > region_of_step_.size())
    throw std::invalid_argument("CoverageProgression::advance_to: step " + std::to_string(steps) + " is not in [" +
                                std::to_string(current_.steps) + ", " + std::to_string(region_of_step_.size()) + "]");
  std::vector<std::size_t> fresh;  // regions first crossed since the last call, in order
  for (std::size_t k = current_.steps; k < steps; ++k)
    if (first_occurrence_[k]) fresh.push_back(region_of_step_[k]);
  current_.steps = steps;
  current_.plan_length = plan_lengths_[steps];
  current_.added.clear();
  if (fresh.empty()) return current_;
  std::vector<MultiPolygon> copies;
  copies.reserve(fresh.size());
  for (const std::size_t region : fresh) copies.push_back(regions_[region]);
  current_.added = union_all(copies, threads_);

  // Each tile's coverage grows by the pieces of the fresh regions inside it (the regions
  // are convex: one convex clip each), in the order of the fresh regions. Only the tiles
  // near a region's box are tested (one tile more on each side against rounding; the exact
  // test below decides). Tiles are independent: on threads, deterministic.
  std::vector<std::vector<Ring>> pieces(tiles_.size());
  const auto tile_index = [&](double v, double lo, double size) {
    return std::clamp(static_cast<long>(std::floor((v - lo) / size)), 0L, static_cast<long>(kTiles) - 1);
  };
  for (const std::size_t region : fresh) {
    const MultiPolygon& r = regions_[region];
    if (r.empty()) continue;
    const Ring& outer = r.front().outer;  // a Theorem-1 region: one convex polygon
    const auto& [lo, hi] = region_bounds_[region];
    const long i0 = std::max(0L, tile_index(lo.x(), tiles_lo_.x(), tile_size_.x()) - 1);
    const long i1 = std::min(static_cast<long>(kTiles) - 1, tile_index(hi.x(), tiles_lo_.x(), tile_size_.x()) + 1);
    const long j0 = std::max(0L, tile_index(lo.y(), tiles_lo_.y(), tile_size_.y()) - 1);
    const long j1 = std::min(static_cast<long>(kTiles) - 1, tile_index(hi.y(), tiles_lo_.y(), tile_size_.y()) + 1);
    for (long j = j0; j <= j1; ++j)
      for (long i = i0; i <= i1; ++i) {
        const auto t = static_cast<std::size_t>(j * kTiles + i);
        const Tile& tile = tiles_[t];
        if (hi.x() < tile.lo.x() || lo.x() > tile.hi.x() || hi.y() < tile.lo.y() || lo.y() > tile.hi.y()) continue;
        Ring piece = clip_convex(outer, tile.ring);
        if (!piece.empty()) pieces[t].push_back(std::move(piece));
      }
  }
  std::vector<std::size_t> touched;
  for (std::size_t t = 0; t < tiles_.size(); ++t)
    if (!pieces[t].empty()) touched.push_back(t);
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t i = next++; i < touched.size(); i = next++) {
      Tile& tile = tiles_[touched[i]];
      tile.union_so_far.add(pieces[touched[i]]);
      if (with_region_) tile.covered = tile.union_so_far.region();
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min<int>(threads_, static_cast<int>(touched.size())); ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  current_.covered.clear();
  current_.area = 0.0;
  for (const Tile& tile : tiles_) {
    if (with_region_) current_.covered.insert(current_.covered.end(), tile.covered.begin(), tile.covered.end());
    current_.area += tile.union_so_far.area();
  }
  return current_;
}

}  // namespace surecover::render
