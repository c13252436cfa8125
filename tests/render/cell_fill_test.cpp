// Purpose: the grid decomposition of large fills (render/cell_fill.h) that the OSMesa
// backend relies on: cells wholly inside plus the even-odd area of the clipped pieces give
// back the polygon's area, on real and synthetic regions with holes, in any orientation.
#include "planner/geometry/polygon.h"
#include "render/cell_fill.h"
#include "render/map_transform.h"
#include "render/render_test_support.h"
#include "render/result_set.h"

#include <gtest/gtest.h>

#include <cmath>

namespace surecover::render {
namespace {

double signed_area(const Path& ring) {
  double a = 0.0;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) a += ring[j].x * ring[i].y - ring[i].x * ring[j].y;
  return a / 2.0;
}

// Area the decomposition fills: whole cells plus, per crossed cell, the pieces' area. The
// rings are simple with outer and holes of opposite orientation, so signed areas add up.
double decomposed_area(const CellFill& cells) {
  double inside = 0.0, pieces = 0.0;
  for (const Box& b : cells.inside) inside += b.width() * b.height();
  for (const Path& p : cells.pieces) pieces += signed_area(p);
  return inside + std::fabs(pieces);
}

TEST(CellFill, ClipRingKeepsThePartInsideTheBox) {
  const Path square{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  EXPECT_DOUBLE_EQ(std::fabs(signed_area(clip_ring(square, {2, 3, 5, 20}))), 3.0 * 7.0);
  EXPECT_TRUE(clip_ring(square, {20, 20, 30, 30}).empty());
  const Path l{{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 4}, {0, 4}};  // concave
  EXPECT_DOUBLE_EQ(std::fabs(signed_area(clip_ring(l, {0.5, 0.5, 3, 3}))), 2.5 * 0.5 + 0.5 * 2.0);
}

TEST(CellFill, UncrossedCellsAreWhollyInsideOrOutside) {
  // A 300 x 300 square with a 100 x 100 hole, on 32-unit cells.
  const std::vector<Path> rings = {{{10, 10}, {310, 10}, {310, 310}, {10, 310}},
                                   {{110, 110}, {110, 210}, {210, 210}, {210, 110}}};
  const CellFill cells = split_into_cells(rings, 32.0, {0, 0, 400, 400});
  EXPECT_NEAR(decomposed_area(cells), 300.0 * 300.0 - 100.0 * 100.0, 1e-6);
  EXPECT_FALSE(cells.inside.empty());
  EXPECT_FALSE(cells.crossed.empty());
  for (const Box& b : cells.inside) {
    EXPECT_GE(b.x0, 10.0);
    EXPECT_LE(b.x1, 310.0);
  }
}

TEST(CellFill, DecompositionKeepsTheAreaOfRealRegions) {
  testing::TempDir scratch;
  testing::write_synthetic_results(scratch.path());
  for (const std::filesystem::path& dir : {testing::smoke_results(), scratch.path()}) {
    const ResultSet set = read_result_dir(dir, false);
    for (const EnvironmentResult& env : set.environments)
      for (const RunResult& run : env.runs) {
        const MapTransform t(bounding_box(env.environment), {3, 3, 997, 997});
        const std::vector<Path> rings = t.rings(run.ccr);
        const double expected = area(run.ccr) * t.scale() * t.scale();
        for (const double cell : {16.0, 64.0, 1000.0}) {
          const CellFill cells = split_into_cells(rings, cell, {0, 0, 1000, 1000});
          EXPECT_NEAR(decomposed_area(cells) / expected, 1.0, 1e-9) << env.name << " " << run.folder << " cell " << cell;
        }
      }
  }
}

TEST(CellFill, BoundsClipTheFill) {
  const std::vector<Path> rings = {{{-50, -50}, {150, -50}, {150, 150}, {-50, 150}}};
  const CellFill cells = split_into_cells(rings, 32.0, {0, 0, 100, 100});
  double inside = 0.0;
  for (const Box& b : cells.inside) inside += b.width() * b.height();
  EXPECT_DOUBLE_EQ(inside, 100.0 * 100.0);  // nothing crossed within the bounds
  EXPECT_TRUE(cells.pieces.empty());
}

}  // namespace
}  // namespace surecover::render
