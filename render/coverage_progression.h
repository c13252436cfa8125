// Purpose: how the certainly covered region of a saved plan grows, step by step: the exact
// union of the Theorem-1 regions of the steps executed so far, its area, and the nominal
// plan length so far. The one computation behind the animation and the report's viewer;
// after the last step its region is the run's ccr.wkt.
#pragma once

#include "planner/coverage/growing_union.h"
#include "planner/geometry/polygon.h"
#include "render/saved_plan.h"

#include <cstddef>
#include <vector>

namespace surecover::render {

// The coverage after the first `steps` steps of a plan.
struct CoverageSnapshot {
  std::size_t steps = 0;     // steps executed, 0 .. plan steps
  double area = 0.0;         // m^2 of `covered`
  double plan_length = 0.0;  // metres the nominal execution drove in those steps
  // The union of the regions of those steps (as the planner builds the CCR), as the pieces
  // of a grid of tiles: polygons that touch along tile lines, never overlap. Fill them as
  // one path (even-odd) or union them for one valid geometry. Empty when the progression
  // keeps areas only (its constructor's `with_region` false).
  MultiPolygon covered;
  // Union of the regions of the steps since the previous snapshot (the last advance_to):
  // covered = previous covered + added. May overlap the previous coverage.
  MultiPolygon added;
};

// Steps k_1 < ... < k_m = `steps`, about evenly spaced, at most `max_blocks` of them (each
// block at least one step); none for a plan without steps.
std::vector<std::size_t> block_boundaries(std::size_t steps, std::size_t max_blocks);

class CoverageProgression {
 public:
  // Prepares the regions of the plan's distinct steps (Theorem 1, `certainly_covered` with
  // radius rho minus the planner's margin and the plan's points_per_circle; on `threads`
  // threads, the result does not depend on it) and the nominal plan length after every
  // step (rays shot on the configuration space of W, as the planner measures it). Starts
  // at step 0 (nothing covered). Throws io::InputError naming plan.json when W is invalid.
  // Without `with_region` the snapshots' `covered` stays empty (their area is the same):
  // the report's viewer needs the area only.
  CoverageProgression(const SavedPlan& plan, int threads = 1, bool with_region = true);
  ~CoverageProgression();
  CoverageProgression(const CoverageProgression&) = delete;
  CoverageProgression& operator=(const CoverageProgression&) = delete;

  std::size_t steps() const { return region_of_step_.size(); }
  // Distinct step regions (steps repeating an earlier step add nothing new).
  std::size_t distinct_regions() const { return regions_.size(); }
  // plan_lengths()[k]: metres after k steps, k = 0 .. steps().
  const std::vector<double>& plan_lengths() const { return plan_lengths_; }
  double free_area() const { return free_area_; }

  // The Theorem-1 region of step k (0-based), as built for the union.
  const MultiPolygon& step_region(std::size_t k) const { return regions_.at(region_of_step_.at(k)); }
  // Whether step k is the first with its possible-state segments (later ones add nothing).
  bool first_occurrence(std::size_t k) const { return first_occurrence_.at(k); }

  // Executes steps up to `steps` (>= current().steps, <= steps(); throws
  // std::invalid_argument otherwise) and returns the new snapshot: one Clipper union of
  // the regions first crossed since the last call (`added`), and, in every tile they reach,
  // one of their pieces there with the tile's coverage so far.
  const CoverageSnapshot& advance_to(std::size_t steps);
  const CoverageSnapshot& current() const { return current_; }

 private:
  std::vector<MultiPolygon> regions_;  // distinct step regions, in order of first occurrence
  std::vector<std::pair<Vec2, Vec2>> region_bounds_;  // per distinct region: (lo, hi) of its outer ring
  std::vector<std::size_t> region_of_step_;  // per step: its index into regions_
  std::vector<bool> first_occurrence_;       // per step: the first with that region
  // The coverage so far, kept per tile of a kTiles x kTiles grid over W: a union costs
  // about (vertices x edges crossing a sweep line), so many small unions of the tiles a
  // block touches are far cheaper than one of the whole region (the open room at 1 degree:
  // 33,000 vertices).
  static constexpr int kTiles = 16;
  struct Tile {
    Vec2 lo{0, 0}, hi{0, 0};
    Ring ring;             // the tile, counter-clockwise
    GrowingUnion union_so_far;  // the coverage so far inside the tile (its area: m^2)
    MultiPolygon covered;  // union_so_far as polygons, kept with_region only
  };
  std::vector<Tile> tiles_;  // row by row: tile (i, j) is tiles_[j * kTiles + i]
  Vec2 tiles_lo_{0, 0}, tile_size_{1, 1};  // metres
  std::vector<double> plan_lengths_;
  double free_area_ = 0.0;
  int threads_ = 1;
  bool with_region_ = true;
  CoverageSnapshot current_;
};

}  // namespace surecover::render
