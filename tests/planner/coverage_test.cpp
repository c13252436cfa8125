// Purpose: Theorem 1 regions against brute-force sampled trajectories, inscribed stadia,
// the coverage grid and the Theorem-2 envelope (planner/coverage/).
#include "planner/plan/edge_regions.h"
#include "planner/coverage/certainly_covered.h"
#include "planner/coverage/coverage_counts.h"
#include "planner/coverage/coverage_grid.h"
#include "planner/coverage/envelope.h"
#include "planner/coverage/growing_union.h"
#include "planner/coverage/region_union.h"
#include "planner/coverage/stadium.h"

#include "planner/geometry/boost_geometry.h"

#include "io/map_reader.h"
#include "support/claimed_plan.h"

#include <boost/geometry/algorithms/is_valid.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

namespace surecover {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
constexpr double kRho = 0.3;

bool inside(const Polygon& poly, const Vec2& x) {  // even-odd, test-local
  bool in = false;
  const auto ring_test = [&](const Ring& r) {
    for (std::size_t i = 0, j = r.size() - 1; i < r.size(); j = i++)
      if ((r[i].y() > x.y()) != (r[j].y() > x.y()) &&
          x.x() < (r[j].x() - r[i].x()) * (x.y() - r[i].y()) / (r[j].y() - r[i].y()) + r[i].x())
        in = !in;
  };
  ring_test(poly.outer);
  for (const Ring& h : poly.holes) ring_test(h);
  return in;
}

TEST(Stadium, IsInscribedInTheTrueStadium) {
  const Vec2 a(1, 2), b(4, 3);
  const Ring ring = inscribed_stadium(a, b, kRho, 64);
  for (const Vec2& v : ring) EXPECT_NEAR(distance_to_segment(v, a, b), kRho, 1e-12);
  const double exact = 2 * kRho * (b - a).norm() + std::numbers::pi * kRho * kRho;
  EXPECT_LT(signed_area(ring), exact);
  EXPECT_GT(signed_area(ring), 0.995 * exact);
  // A degenerate stadium is a disk.
  EXPECT_NEAR(signed_area(inscribed_stadium(a, a, kRho, 64)), 64 * 0.5 * kRho * kRho * std::sin(2 * std::numbers::pi / 64), 1e-12);
}

// A step straight up a room: trajectories start anywhere on [p, q] (y = 0.3) with any
// heading error, and end on the top face y = top.
struct StraightStep {
  double x0 = 4.0, x1 = 4.3, top = 4.7, theta = 1 * kDeg;
  Vec2 p() const { return {x0, 0.3}; }
  Vec2 q() const { return {x1, 0.3}; }
  double rise() const { return top - 0.3; }
  Vec2 p2() const { return {x1 + rise() * std::tan(theta), top}; }
  Vec2 q2() const { return {x0 - rise() * std::tan(theta), top}; }
  // Brute force: within rho of each of n x n sampled trajectories.
  bool covered_by_all(const Vec2& x, int n) const {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const double s = x0 + (x1 - x0) * i / (n - 1);
        const double e = -theta + 2 * theta * j / (n - 1);
        const Vec2 a(s, 0.3), b(s - rise() * std::tan(e), top);
        if (distance_to_segment(x, a, b) > kRho) return false;
      }
    return true;
  }
};

TEST(CertainlyCovered, MatchesBruteForceIntersectionOfTrajectories) {
  for (const StraightStep step : {StraightStep{}, StraightStep{4.0, 4.1, 2.0, 3 * kDeg},
                                  StraightStep{3.0, 3.0, 6.0, 0.5 * kDeg}}) {
    const MultiPolygon region = certainly_covered(step.p(), step.q(), step.p2(), step.q2(), kRho, 64);
    ASSERT_EQ(region.size(), 1u);
    // Sound: every sample point of the polygon is covered by every trajectory.
    int in = 0, brute = 0;
    const double h = 0.01;
    for (double y = 0.0; y <= step.top + 0.3; y += h)
      for (double x = step.x0 - 0.6; x <= step.x1 + 0.6; x += h) {
        const bool claimed = inside(region[0], {x, y});
        const bool truth = step.covered_by_all({x, y}, 9);
        if (claimed) {
          ++in;
          EXPECT_TRUE(truth) << "claims (" << x << ", " << y << ")";
        }
        brute += truth;
      }
    // Tight: the inscribed polygon loses little (brute force over 81 trajectories is a
    // slight over-estimate of the truth).
    EXPECT_GT(in, 0.97 * brute);
    EXPECT_LE(in, brute);
  }
}

TEST(CertainlyCovered, LabellingOfTheSegmentEndsDoesNotMatter) {
  const StraightStep s;
  const double a = area(certainly_covered(s.p(), s.q(), s.p2(), s.q2(), kRho, 64));
  const double swapped = area(certainly_covered(s.q(), s.p(), s.q2(), s.p2(), kRho, 64));
  EXPECT_NEAR(a, swapped, 1e-9 * a);
  EXPECT_GT(a, 0.0);
}

TEST(CertainlyCovered, TooMuchUncertaintyCoversNothing) {
  // Start spread 2 m: no point is within rho of both extremal trajectories.
  EXPECT_TRUE(certainly_covered({0, 0.3}, {2, 0.3}, {2.1, 4}, {-0.1, 4}, kRho, 64).empty());
}

TEST(StepRegion, RowsAgreeWithPointQueries) {
  const StraightStep s;
  const StepRegion r{s.p(), s.q(), s.p2(), s.q2(), kRho};
  for (double y = 0.0; y < 5.0; y += 0.037) {
    const auto row = r.row(y);
    for (double x = 3.0; x < 5.5; x += 0.011) {
      const bool in_row = row && x >= row->first && x <= row->second;
      EXPECT_EQ(in_row, r.contains({x, y})) << x << ", " << y;
    }
  }
}

TEST(CoverageGrid, CountsAndMarksSamplePoints) {
  const StraightStep s;
  const StepRegion r{s.p(), s.q(), s.p2(), s.q2(), kRho};
  CoverageGrid grid({0, 0}, {10, 5}, 0.01);
  const std::size_t all = grid.count_uncovered(r, ~std::size_t{0});
  const double polygon_area = area(certainly_covered(s.p(), s.q(), s.p2(), s.q2(), kRho, 256));
  EXPECT_NEAR(static_cast<double>(all) * 1e-4, polygon_area, 0.01 * polygon_area);
  const std::size_t early = grid.count_uncovered(r, 10);  // stops after the row reaching 10
  EXPECT_GE(early, 10u);
  EXPECT_LT(early, all);
  grid.mark(r);
  EXPECT_EQ(grid.covered(), all);
  EXPECT_EQ(grid.count_uncovered(r, ~std::size_t{0}), 0u);
}

TEST(CoverageGrid, MarkingAnotherGridIsTheUnionOfBoth) {
  // Two overlapping steps on two grids of the same samples: one marked with the other holds
  // what marking both steps on one grid holds, and counts, skips included, stay exact.
  const StepRegion a{{1, 0.3}, {1.2, 0.3}, {1, 1.0}, {1.2, 1.0}, kRho};
  const StepRegion b{{1.1, 0.35}, {1.3, 0.35}, {1.1, 1.05}, {1.3, 1.05}, kRho};
  const StepRegion probe{{0.9, 0.2}, {1.4, 0.2}, {0.9, 1.2}, {1.4, 1.2}, kRho};
  CoverageGrid both({0, 0}, {4, 4}, 0.01), first({0, 0}, {4, 4}, 0.01), second({0, 0}, {4, 4}, 0.01);
  both.mark(a);
  both.mark(b);
  first.mark(a);
  second.mark(b);
  first.mark(second);
  EXPECT_EQ(first.covered(), both.covered());
  EXPECT_GT(first.covered(), second.covered());
  EXPECT_EQ(first.count_uncovered(probe, ~std::size_t{0}), both.count_uncovered(probe, ~std::size_t{0}));
  EXPECT_EQ(first.count_uncovered(a, ~std::size_t{0}), 0u);
  EXPECT_EQ(first.count_uncovered(b, ~std::size_t{0}), 0u);
  CoverageGrid other({0, 0}, {4, 4}, 0.02);
  EXPECT_THROW(first.mark(other), std::invalid_argument);
}

MultiPolygon square(double x, double y, double side) {
  Polygon p;
  p.outer = {{x, y}, {x + side, y}, {x + side, y + side}, {x, y + side}};
  return {p};
}

bool valid(const MultiPolygon& m) { return boost::geometry::is_valid(bgx::to_boost(m)); }

TEST(RegionUnion, MergeTreeEqualsTheAreaOfDisjointAndOverlappingParts) {
  std::vector<MultiPolygon> parts;
  for (int i = 0; i < 37; ++i) parts.push_back(square(0.5 * i, 0, 1));  // overlapping by half along x
  EXPECT_NEAR(area(union_all(parts, 1)), 0.5 * 36 + 1, 1e-9);
  EXPECT_NEAR(area(union_all(parts, 2)), 0.5 * 36 + 1, 1e-9);
  EXPECT_EQ(union_all(parts, 1).size(), 1u);
  EXPECT_TRUE(union_all({}, 1).empty());
  // The Z-order sort inside union_all: reversed input, empty parts, the same area.
  std::vector<MultiPolygon> reversed(parts.rbegin(), parts.rend());
  reversed.insert(reversed.begin() + 5, MultiPolygon{});
  EXPECT_NEAR(area(union_all(reversed, 2)), 0.5 * 36 + 1, 1e-9);
  EXPECT_NEAR(area(union_all({parts[3]}, 1)), 1.0, 1e-12);  // one region: a single point of Z order
}

TEST(RegionUnion, NestedApartTouchingAndClockwiseRegions) {
  EXPECT_NEAR(area(union_all({square(0, 0, 4), square(1, 1, 1)}, 1)), 16.0, 1e-12);
  EXPECT_NEAR(area(union_all({square(1, 1, 1), square(0, 0, 4)}, 1)), 16.0, 1e-12);
  EXPECT_NEAR(area(union_all({square(0, 0, 1), square(0, 0, 1)}, 1)), 1.0, 1e-12);
  const MultiPolygon apart = union_all({square(0, 0, 1), square(5, 5, 2), MultiPolygon{}, square(0, 3, 1)}, 1);
  EXPECT_EQ(apart.size(), 3u);
  EXPECT_NEAR(area(apart), 6.0, 1e-12);
  const MultiPolygon side_by_side = union_all({square(0, 0, 1), square(1, 0, 1)}, 1);
  EXPECT_EQ(side_by_side.size(), 1u);
  EXPECT_NEAR(area(side_by_side), 2.0, 1e-12);
  Polygon l_shape;
  l_shape.outer = {{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}};
  EXPECT_NEAR(area(union_all({MultiPolygon{l_shape}, square(1.5, 1.5, 1)}, 1)), 5.0 + 1.0, 1e-12);
  // A clockwise input ring is a region all the same (the non-zero rule needs one orientation).
  MultiPolygon clockwise = square(0.5, 0, 1);
  std::reverse(clockwise[0].outer.begin(), clockwise[0].outer.end());
  EXPECT_NEAR(area(union_all({square(0, 0, 1), clockwise}, 1)), 1.5, 1e-12);
  // Degenerate input: a zero-area sliver and a collinear ring add nothing.
  Polygon sliver;
  sliver.outer = {{0, 0}, {2, 0}, {4, 0}};
  EXPECT_NEAR(area(union_all({square(0, 0, 1), MultiPolygon{sliver}}, 1)), 1.0, 1e-12);
  // Regions that all collapse to one point: no area, no union, no overflow of the scale.
  Polygon point;
  point.outer = {{3, 4}, {3, 4}, {3, 4}};
  EXPECT_TRUE(union_all({MultiPolygon{point}, MultiPolygon{point}}, 1).empty());
}

TEST(RegionUnion, OutputIsValidWhereRegionsTouchAtAPoint) {
  // Corners touching: two polygons or one, either way valid for Boost.Geometry (OGC).
  const MultiPolygon corners = union_all({square(0, 0, 1), square(1, 1, 1)}, 1);
  EXPECT_TRUE(valid(corners));
  EXPECT_NEAR(area(corners), 2.0, 1e-12);
  // A frame of four bars whose last corner only touches: a hole touching the outer ring.
  Polygon bottom, right, top, left;
  bottom.outer = {{0, 0}, {3, 0}, {3, 1}, {0, 1}};
  right.outer = {{2, 1}, {3, 1}, {3, 3}, {2, 3}};
  top.outer = {{1, 3}, {3, 3}, {3, 4}, {1, 4}};
  left.outer = {{0, 1}, {1, 1}, {1, 3}, {0, 3}};  // touches `top` at (1, 3) only
  const MultiPolygon frame = union_all({{bottom}, {right}, {top}, {left}}, 1);
  EXPECT_TRUE(valid(frame));
  EXPECT_NEAR(area(frame), 3 + 2 + 2 + 2, 1e-12);
  // A region with a hole keeps it; an island inside the hole stays a polygon of its own.
  Polygon ring = square(0, 0, 6)[0];
  Ring hole = square(1, 1, 4)[0].outer;
  std::reverse(hole.begin(), hole.end());
  ring.holes.push_back(hole);
  const MultiPolygon island = union_all({{ring}, square(2, 2, 2)}, 2);
  EXPECT_TRUE(valid(island));
  EXPECT_EQ(island.size(), 2u);
  EXPECT_NEAR(area(island), 36 - 16 + 4, 1e-12);
}

TEST(GrowingUnion, AreaAndRegionAreTheUnionOfEverythingAdded) {
  // Rings added in three growths, in the frame of [-1, 6]^2: overlapping and touching
  // squares, a clockwise ring, a frame closing a hole, and a ring already inside.
  GrowingUnion grown(Vec2(-1, -1), Vec2(6, 6));
  EXPECT_EQ(grown.area(), 0.0);
  EXPECT_TRUE(grown.region().empty());
  grown.add({});
  EXPECT_TRUE(grown.region().empty());
  const auto ring = [](double x, double y, double w, double h) {
    return Ring{{x, y}, {x + w, y}, {x + w, y + h}, {x, y + h}};
  };
  Ring clockwise = ring(0.5, 0, 1, 1);
  std::reverse(clockwise.begin(), clockwise.end());
  std::vector<std::vector<Ring>> growths = {
      {ring(0, 0, 1, 1), clockwise},                                // 1.5
      {ring(2, 0, 3, 1), ring(4, 1, 1, 3), ring(2, 3, 2, 1)},        // three bars of a frame
      {ring(2, 1, 1, 2), ring(0.2, 0.2, 0.3, 0.3), ring(5, 5, 1, 1)}  // its last bar, one inside, one touching nothing
  };
  std::vector<MultiPolygon> all;
  const double expected[] = {1.5, 1.5 + 3 + 3 + 2, 1.5 + 8 + 2 + 1};
  for (std::size_t g = 0; g < growths.size(); ++g) {
    grown.add(growths[g]);
    for (const Ring& r : growths[g]) all.push_back(MultiPolygon{Polygon{r, {}}});
    EXPECT_NEAR(grown.area(), expected[g], 1e-12) << "after growth " << g;
    const MultiPolygon region = grown.region();
    EXPECT_TRUE(valid(region)) << g;
    EXPECT_NEAR(area(region), grown.area(), 1e-12) << g;
    EXPECT_NEAR(area(union_all({region, union_all(all, 1)}, 1)), area(union_all(all, 1)), 1e-12) << g;
  }
  // The frame of bars encloses the 1 x 1 hole at (3, 1).
  const MultiPolygon region = grown.region();
  const std::size_t holes = std::count_if(region.begin(), region.end(), [](const Polygon& p) { return !p.holes.empty(); });
  EXPECT_EQ(holes, 1u);
}


TEST(RegionUnion, ManyConvexRegionsAgreeWithBoostAndClaimNothingOutside) {
  // 3,000 random convex polygons (inscribed stadia) over a 20 m square: the merge tree's
  // area equals the region-by-region Boost.Geometry union's (to 1e-7: Boost 1.74 rounds its
  // overlays to a coarser integer grid, off by ~8e-9 here), the result does not depend on
  // the thread count, and no sample point inside it lies farther than the integer grid's
  // rounding (1e-14 of the extent; bound 1e-12) outside every region.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coord(0.0, 20.0), step(-1.5, 1.5);
  std::vector<MultiPolygon> regions;
  for (int i = 0; i < 3000; ++i) {
    const Vec2 a(coord(rng), coord(rng));
    regions.push_back({Polygon{inscribed_stadium(a, a + Vec2(step(rng), step(rng)), 0.3, 16), {}}});
  }
  const MultiPolygon one = union_all(regions, 1);
  const MultiPolygon two = union_all(regions, 2);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t i = 0; i < one.size(); ++i) EXPECT_EQ(one[i].outer, two[i].outer);
  EXPECT_TRUE(valid(one));
  const std::vector<MultiPolygon> first(regions.begin(), regions.begin() + 600);
  EXPECT_NEAR(area(union_all(first, 1)), area(union_accumulated(first)), 1e-7 * area(union_accumulated(first)));
  const bgx::MultiPolygon result = bgx::to_boost(one);
  std::uniform_real_distribution<double> sample(-0.5, 20.5);
  int inside_result = 0;
  for (int k = 0; k < 20000; ++k) {
    const Vec2 x(sample(rng), sample(rng));
    if (!boost::geometry::within(bgx::to_point(x), result)) continue;
    ++inside_result;
    double nearest = INFINITY;
    bool in_some = false;
    for (const MultiPolygon& r : regions) {
      const bgx::MultiPolygon b = bgx::to_boost(r);
      if (boost::geometry::covered_by(bgx::to_point(x), b)) { in_some = true; break; }
      for (const Polygon& p : r)
        for (std::size_t i = 0, j = p.outer.size() - 1; i < p.outer.size(); j = i++)
          nearest = std::min(nearest, distance_to_segment(x, p.outer[j], p.outer[i]));
    }
    if (!in_some) {
      EXPECT_LT(nearest, 1e-12 * 21) << x.transpose();
    }
  }
  EXPECT_GT(inside_result, 1000);
}

TEST(CoverageGrid, SkippingCoveredRowsKeepsCountsExact) {
  // Two overlapping steps: after marking the first, the second's count must equal a
  // brute-force count of its samples outside the first (the skip of fully covered rows
  // must not change the count).
  const StepRegion a{{1, 0.3}, {1.2, 0.3}, {1, 1.0}, {1.2, 1.0}, kRho};
  const StepRegion b{{1.1, 0.35}, {1.3, 0.35}, {1.1, 1.05}, {1.3, 1.05}, kRho};
  CoverageGrid grid({0, 0}, {4, 4}, 0.01);
  grid.mark(a);
  std::size_t expected = 0;
  for (int r = 0; r < 400; ++r)
    for (int c = 0; c < 400; ++c) {
      const double y = (r + 0.5) * 0.01;
      const auto sa = a.row(y), sb = b.row(y);
      const double x = (c + 0.5) * 0.01;
      const bool in_b = sb && x >= sb->first && x <= sb->second;
      const bool in_a = sa && x >= sa->first && x <= sa->second;
      if (in_b && !in_a) ++expected;
    }
  EXPECT_GT(expected, 0u);
  EXPECT_EQ(grid.count_uncovered(b, ~std::size_t{0}), expected);
  grid.mark(b);
  EXPECT_EQ(grid.count_uncovered(a, ~std::size_t{0}), 0u);
  EXPECT_EQ(grid.count_uncovered(b, ~std::size_t{0}), 0u);
}

TEST(CoverageGrid, BandsAndSamplesOutsideWKeepCountsExact) {
  // A room with a hole; random long steps (diagonal, steep, flat) marked one by one. After
  // each mark, counts of other random steps equal a brute force over every sample: inside
  // the step's rows, inside W, not yet covered. This exercises the band skip (bands of 8
  // rows under a step's band extent) and the rows skipped beside walls.
  const Environment w = io::read_map(testing::repo_path("maps/small/room_with_hole.yaml")).environment;
  const double spacing = 0.02;
  CoverageGrid grid(w, spacing);
  const Vec2 lo = w.min_corner();
  const long cols = static_cast<long>(std::ceil((w.max_corner().x() - lo.x()) / spacing));
  const long rows = static_cast<long>(std::ceil((w.max_corner().y() - lo.y()) / spacing));
  std::vector<char> covered(static_cast<std::size_t>(cols * rows), 0);
  const auto sample = [&](long r, long c) -> Vec2 { return lo + Vec2((c + 0.5) * spacing, (r + 0.5) * spacing); };
  const auto brute = [&](const StepRegion& s, bool mark) {
    std::size_t n = 0;
    for (long r = 0; r < rows; ++r) {
      const auto span = s.row(sample(r, 0).y());
      if (!span) continue;
      for (long c = 0; c < cols; ++c) {
        const Vec2 x = sample(r, c);
        if (x.x() < span->first || x.x() > span->second) continue;
        char& cov = covered[static_cast<std::size_t>(r * cols + c)];
        if (mark) cov = 1;
        else if (!cov && inside(w.polygon(), x)) ++n;
      }
    }
    return n;
  };
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> px(lo.x(), w.max_corner().x()), py(lo.y(), w.max_corner().y());
  std::uniform_real_distribution<double> jitter(-0.15, 0.15);
  const auto random_step = [&] {
    const Vec2 p(px(rng), py(rng)), p2(px(rng), py(rng));
    const Vec2 q = p + Vec2(jitter(rng), jitter(rng)), q2 = p2 + Vec2(jitter(rng), jitter(rng));
    return StepRegion{p, q, p2, q2, kRho};
  };
  std::size_t nonzero = 0, zero = 0;
  for (int k = 0; k < 60; ++k) {
    for (int j = 0; j < 4; ++j) {
      const StepRegion query = random_step();
      const std::size_t expected = brute(query, false);
      EXPECT_EQ(grid.count_uncovered(query, ~std::size_t{0}), expected) << k << " " << j;
      EXPECT_EQ(grid.count_uncovered(grid.rows_of(query), ~std::size_t{0}), expected) << k << " " << j;
      ++(expected ? nonzero : zero);
    }
    const StepRegion step = random_step();
    grid.mark(step);
    brute(step, true);
    // covered() counts every sample marked inside W, each once (the marking loop's own
    // count: the samples outside W are set from the start, so they are never new).
    std::size_t marked_inside = 0;
    for (long r = 0; r < rows; ++r)
      for (long c = 0; c < cols; ++c)
        if (covered[static_cast<std::size_t>(r * cols + c)] && inside(w.polygon(), sample(r, c))) ++marked_inside;
    EXPECT_EQ(grid.covered(), marked_inside) << k;
  }
  EXPECT_GT(nonzero, 20u);
  EXPECT_GT(zero, 2u);  // late queries fall in covered space: the skips are exercised
}

TEST(CoverageGrid, RowsOfHoldExactlyTheSamplesOfEachRow) {
  // rows_of skips the blocks and bands its region misses (a long step far beyond what its
  // uncertainty lets it cover is a blob at its source end, and most rows of its bounding
  // box are empty). Every row must still hold exactly the samples whose centres lie in the
  // region's row there: brute force over the bounding box, sample by sample.
  const double spacing = 0.01;
  const CoverageGrid grid({0, 0}, {12, 12}, spacing);
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> v(0.5, 11.5), end(0.5, 1.5), small(-0.03, 0.03), wide(0.8, 1.6);
  std::size_t empty_rows = 0, sampled_rows = 0;
  for (int k = 0; k < 60; ++k) {
    // Half of them 10 m steps up or across from a point-like source to a landing about a
    // metre wide (the blob at the source), half random and narrow.
    const bool blob = k % 2 == 0;
    Vec2 p(v(rng), v(rng)), p2(v(rng), v(rng));
    if (blob) {
      p = Vec2(v(rng), end(rng)), p2 = Vec2(v(rng), 11.0 + end(rng) - 1.0);
      if (k % 4 == 0) std::swap(p.x(), p.y()), std::swap(p2.x(), p2.y());
    }
    const Vec2 q = p + Vec2(small(rng), small(rng));
    const Vec2 q2 = p2 + (blob ? Vec2(wide(rng), wide(rng)) : Vec2(small(rng), small(rng)));
    const StepRegion s{p, q, p2, q2, kRho};
    const CoverageGrid::SampleRows rows = grid.rows_of(s);
    const auto [lo, hi] = s.bounds();
    const long r0 = std::max(0L, static_cast<long>(std::floor(lo.y() / spacing)) - 1);
    const long r1 = std::min(grid.row_count() - 1, static_cast<long>(std::ceil(hi.y() / spacing)) + 1);
    for (long r = r0; r <= r1; ++r) {
      const double y = (static_cast<double>(r) + 0.5) * spacing;
      const auto span = s.row(y);
      long first = -1, last = -2;  // the samples of row r inside the span
      if (span)
        for (long c = 0; c < grid.column_count(); ++c) {
          const double x = (static_cast<double>(c) + 0.5) * spacing;
          if (x < span->first || x > span->second) continue;
          if (first < 0) first = c;
          last = c;
        }
      const long i = r - rows.first_row;
      const bool listed = i >= 0 && i < static_cast<long>(rows.c0.size()) && rows.c0[static_cast<std::size_t>(i)] <=
                                                                                  rows.c1[static_cast<std::size_t>(i)];
      if (first < 0) {
        EXPECT_FALSE(listed) << k << " row " << r;
        ++empty_rows;
        continue;
      }
      ++sampled_rows;
      ASSERT_TRUE(listed) << k << " row " << r;
      EXPECT_EQ(rows.c0[static_cast<std::size_t>(i)], first) << k << " row " << r;
      EXPECT_EQ(rows.c1[static_cast<std::size_t>(i)], last) << k << " row " << r;
    }
  }
  EXPECT_GT(sampled_rows, 1000u);
  EXPECT_GT(empty_rows, 5000u) << empty_rows;  // the skipped rows are exercised
}

TEST(CoverageCounts, SampleRowsCountWhatTheirRegionCounts) {
  // The reverse delete adds, counts and removes regions by the sample rows a CoverageGrid
  // over the same W and spacing worked out: the same samples as the region itself.
  const Environment w = io::read_map(testing::repo_path("maps/small/room_with_hole.yaml")).environment;
  const double spacing = 0.02;
  const CoverageGrid grid(w, spacing);
  CoverageCounts by_region(w, spacing), by_rows(w, spacing);
  EXPECT_TRUE(by_rows.same_samples(grid));
  EXPECT_FALSE(by_rows.same_samples(CoverageGrid(w, 2 * spacing)));
  EXPECT_TRUE(grid.same_samples(CoverageGrid(w, spacing)));
  EXPECT_FALSE(grid.same_samples(CoverageGrid(w.min_corner(), w.max_corner() + Vec2(1, 0), spacing)));
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> px(w.min_corner().x(), w.max_corner().x()), py(w.min_corner().y(), w.max_corner().y());
  std::vector<StepRegion> steps;
  for (int k = 0; k < 40; ++k) {
    const Vec2 p(px(rng), py(rng)), p2(px(rng), py(rng));
    steps.push_back({p, p + Vec2(0.1, 0.05), p2, p2 + Vec2(-0.05, 0.1), kRho});
    by_region.add(steps.back());
    by_rows.add(grid.rows_of(steps.back()));
  }
  EXPECT_EQ(by_rows.covered(), by_region.covered());
  std::size_t unique_total = 0;
  for (std::size_t k = 0; k < steps.size(); k += 2) {
    const std::size_t u = by_region.unique(steps[k]);
    EXPECT_EQ(by_rows.unique(grid.rows_of(steps[k])), u) << k;
    // Counted up to a limit: exact when within it, above it when not.
    for (const std::size_t limit : {std::size_t{0}, u / 2, u, u + 1}) {
      const std::size_t capped = by_rows.unique(grid.rows_of(steps[k]), limit);
      if (u <= limit) EXPECT_EQ(capped, u) << k << " limit " << limit;
      else EXPECT_GT(capped, limit) << k << " limit " << limit;
    }
    unique_total += u;
    by_region.remove(steps[k]);
    by_rows.remove(grid.rows_of(steps[k]));
    EXPECT_EQ(by_rows.covered(), by_region.covered()) << k;
  }
  EXPECT_GT(unique_total, 0u);
}

TEST(CoverageCounts, CountsSaturateAndSaturatedSamplesStayCovered) {
  // A count stops at 65535 (16 bits) and is never lowered from there: a sample under that
  // many regions stays covered, so what a drop loses is never overstated as coverage kept.
  const Environment w = io::read_map(testing::repo_path("maps/small/room_with_hole.yaml")).environment;
  const double spacing = 0.02;
  const CoverageGrid grid(w, spacing);
  CoverageCounts counts(w, spacing);
  const Vec2 p = w.min_corner() + Vec2(1.0, 1.0);
  // Point-to-point steps are stadia: the smaller one's axis lies on the larger one's.
  const Vec2 a = p + Vec2(1, 1), b = p + Vec2(0.2, 0.2), c = p + Vec2(0.4, 0.4);
  const CoverageGrid::SampleRows big = grid.rows_of({p, p, a, a, kRho});
  const CoverageGrid::SampleRows small = grid.rows_of({b, b, c, c, kRho});
  counts.add(big);
  const std::size_t all = counts.covered();
  ASSERT_GT(all, 100u);
  EXPECT_EQ(counts.unique(big), all);
  counts.add(small);
  EXPECT_EQ(counts.covered(), all);  // small lies in big
  EXPECT_EQ(counts.unique(small), 0u);
  counts.remove(big);
  EXPECT_EQ(counts.unique(small), counts.covered());
  counts.remove(small);
  EXPECT_EQ(counts.covered(), 0u);
  for (int k = 0; k < 65536; ++k) counts.add(small);  // one more than the counts hold
  const std::size_t under_small = counts.covered();
  EXPECT_GT(under_small, 10u);
  counts.add(big);
  EXPECT_EQ(counts.covered(), all);
  EXPECT_EQ(counts.unique(big), all - under_small);
  for (int k = 0; k < 70000; ++k) counts.remove(small);
  EXPECT_EQ(counts.covered(), all);  // saturated: never lowered
  counts.remove(big);
  EXPECT_EQ(counts.covered(), under_small);
}

TEST(StepRegion, BandExtentHoldsEveryRowOfTheBand) {
  // Random steps and bands (some wider than 2 rho, some beyond the region): every row of
  // the region inside the band lies within the band's extent.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> v(0.0, 5.0), j(-0.2, 0.2), band(0.0, 0.8);
  for (int k = 0; k < 300; ++k) {
    const Vec2 p(v(rng), v(rng)), p2(v(rng), v(rng));
    const StepRegion s{p, p + Vec2(j(rng), j(rng)), p2, p2 + Vec2(j(rng), j(rng)), kRho};
    const double y0 = v(rng) - 0.5, y1 = y0 + band(rng);
    const auto extent = s.band_extent(y0, y1);
    for (int i = 0; i <= 40; ++i) {
      const auto row = s.row(y0 + (y1 - y0) * i / 40);
      if (!row) continue;
      ASSERT_TRUE(extent) << k;
      // Exact where the extent is attained inside the band: equal up to rounding (the grid
      // widens it by a column).
      EXPECT_LE(extent->first, row->first + 1e-9) << k;
      EXPECT_GE(extent->second, row->second - 1e-9) << k;
    }
  }
}

// Random steps, degenerate ones among them: known states (p == q), axes exactly
// horizontal or vertical, a landing on the source's line, long thin steps.
std::vector<StepRegion> random_steps(unsigned seed, int count) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> v(0.0, 5.0), j(-0.2, 0.2);
  std::vector<StepRegion> steps;
  for (int k = 0; k < count; ++k) {
    Vec2 p(v(rng), v(rng)), p2(v(rng), v(rng));
    Vec2 dq(j(rng), j(rng)), dq2(j(rng), j(rng));
    switch (k % 6) {
      case 1: dq = Vec2(0, 0); break;                         // a known state
      case 2: p2.y() = p.y(), dq = Vec2(0.1, 0), dq2 = Vec2(0.1, 0); break;  // horizontal
      case 3: p2.x() = p.x(), dq = Vec2(0, 0.1), dq2 = Vec2(0, 0.1); break;  // vertical
      case 4: p2 = p + 12.0 * Vec2(1.0, 0.03), dq2 = dq; break;           // long and thin
      default: break;
    }
    steps.push_back({p, p + dq, p2, p2 + dq2, kRho});
  }
  return steps;
}

TEST(StepRegion, RowsOfRandomStepsAgreeWithPointQueries) {
  // Away from the boundary by more than rounding: a row's interval holds exactly the
  // points of the line in all four stadia (rows that cross both long sides of a stadium
  // skip its end disks; the short sides are never used).
  int checked = 0;
  for (const StepRegion& r : random_steps(17, 240)) {
    const auto [lo, hi] = r.bounds();
    for (double y = lo.y() - 0.05; y < hi.y() + 0.05; y += 0.031) {
      const auto row = r.row(y);
      for (double x = lo.x() - 0.05; x < hi.x() + 0.05; x += 0.029) {
        if (row && (std::abs(x - row->first) < 1e-9 || std::abs(x - row->second) < 1e-9)) continue;
        const bool in_row = row && x >= row->first && x <= row->second;
        ASSERT_EQ(in_row, r.contains({x, y})) << x << ", " << y;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 100000);
}

TEST(StepRegion, TheHalvesSupersetsHoldEveryPointOfTheRegion) {
  // The coverage grid skips a row (or a band) when the samples under the superset from two
  // of the four stadia are covered: that is safe only if every point of the region on the
  // row (in the band) lies in that superset. Checked against the point query (distances to
  // the four axes), which shares no code with the rows.
  std::mt19937 rng(19);
  std::uniform_real_distribution<double> v(-0.5, 5.5), band(0.0, 0.8);
  int inside = 0;
  for (const StepRegion& r : random_steps(23, 240)) {
    const auto [lo, hi] = r.bounds();
    for (int i = 0; i < 40; ++i) {
      const double y = v(rng), y1 = y + band(rng);
      const auto wide = r.row_superset(y);
      const auto wide_extent = r.band_extent_superset(y, y1);
      for (double x = lo.x() - 0.05; x < hi.x() + 0.05; x += 0.013) {
        if (r.contains({x, y})) {
          ++inside;
          ASSERT_TRUE(wide) << x << ", " << y;
          ASSERT_GE(x, wide->first - 1e-9) << y;
          ASSERT_LE(x, wide->second + 1e-9) << y;
        }
        for (const double t : {0.25, 0.5, 0.75, 1.0}) {
          const double yb = y + t * (y1 - y);
          if (!r.contains({x, yb})) continue;
          ASSERT_TRUE(wide_extent) << x << ", " << yb;
          ASSERT_GE(x, wide_extent->first - 1e-9) << yb;
          ASSERT_LE(x, wide_extent->second + 1e-9) << yb;
        }
      }
    }
  }
  EXPECT_GT(inside, 10000);
}

TEST(Envelope, ReachIsRhoTimesOnePlusCosecant) {
  EXPECT_NEAR(envelope_reach(0.3, 1 * kDeg), 0.3 * (1 + 1 / std::sin(1 * kDeg)), 1e-12);
  EXPECT_GT(envelope_reach(0.3, 1 * kDeg), 0.3 * (1 + 1 / std::tan(1 * kDeg)));
}

TEST(Envelope, ContainsExactlyThePointsWithinReachOfTheWalls) {
  const Environment env = io::read_map(testing::repo_path("maps/open.yaml")).environment;
  const double theta = 4.5 * kDeg;
  const double reach = envelope_reach(0.3, theta);
  const MultiPolygon envelope = coverage_envelope(env, 0.3, theta, 256);
  ASSERT_FALSE(envelope.empty());
  EXPECT_LT(area(envelope), env.area());
  int mismatches = 0, samples = 0;
  for (double y = 0.25; y < 25.5; y += 0.5)
    for (double x = 0.25; x < 30; x += 0.5) {
      if (!inside(env.polygon(), {x, y})) continue;
      double d = 1e9;
      for (const WallEdge& e : env.edges()) d = std::min(d, distance_to_segment({x, y}, e.a, e.b));
      bool in = false;
      for (const Polygon& p : envelope) in = in || inside(p, {x, y});
      if (std::abs(d - reach) > 0.01) mismatches += (in != (d <= reach));
      ++samples;
    }
  EXPECT_EQ(mismatches, 0) << "of " << samples;
  // A small map is entirely within reach at 1 degree.
  const Environment sq = io::read_map(testing::repo_path("maps/small/square.yaml")).environment;
  EXPECT_NEAR(area(coverage_envelope(sq, 0.3, 1 * kDeg, 256)), 16.0, 1e-9);
}

}  // namespace
}  // namespace surecover

namespace surecover {
namespace {

TEST(RegionUnion, AOneUnitTurnBackIsMergedAway) {
  // From a paper-batch CCR that Boost.Geometry refused ("spike"): along a nearly straight
  // boundary, one vertex a unit of the union's frame (1.4e-14 m here: the far triangle makes
  // the frame 21 m across) past its neighbour, then on in the old direction.
  Polygon wedge;
  wedge.outer = {{12.8786, 7.9306}, {12.8710, 7.9368}, {12.8670, 7.9396}, {12.8670 + 1.5e-14, 7.9396},
                 {12.8551, 7.9482}, {12.8460, 7.9500}, {12.8600, 7.9300}};
  Polygon far;
  far.outer = {{-8, -8}, {-7.9, -8}, {-7.9, -7.9}};
  const MultiPolygon u = union_all({MultiPolygon{wedge}, MultiPolygon{far}}, 1);
  ASSERT_EQ(u.size(), 2u);
  std::string reason;
  EXPECT_TRUE(boost::geometry::is_valid(bgx::to_boost(u), reason)) << reason;
  EXPECT_NEAR(area(u), area(MultiPolygon{wedge}) + 0.005, 1e-9);
}

TEST(ArcStepRadius, SubArcsLoseTheirLargerSagitta) {
  // A chord of 0.3 m on a circle of radius 0.3: sagitta 0.3 - sqrt(0.09 - 0.0225).
  const double sagitta = 0.3 - std::sqrt(0.09 - 0.0225);
  EXPECT_DOUBLE_EQ(arc_step_radius(0.3, 0.3, true, 0.1, false), 0.3 - sagitta);
  EXPECT_DOUBLE_EQ(arc_step_radius(0.3, 0.1, false, 0.3, true), 0.3 - sagitta);
  EXPECT_DOUBLE_EQ(arc_step_radius(0.3, 0.3, false, 0.3, false), 0.3);
  EXPECT_NEAR(arc_step_radius(0.3, 0.3, true, 0.06, true), 0.3 - sagitta, 1e-15);
  EXPECT_DOUBLE_EQ(arc_step_radius(0.3, 0.0, true, 0.0, true), 0.3);  // a point on an arc
  // A path between two sub-arc states stays within the larger sagitta of a chord path, so
  // the chords' region with the smaller radius is inside every such path's swept disk.
  EXPECT_DOUBLE_EQ(arc_step_radius(0.3, 0.6, true, 0.0, false), 0.0);  // a half circle
}

}  // namespace
}  // namespace surecover
