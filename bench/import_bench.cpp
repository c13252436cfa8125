// Purpose: Google Benchmark of map import: a 1000 x 1000 occupancy grid (5 cm cells: a
// 50 x 50 m floor with rooms, doors, round pillars, a diagonal wall and sensor specks)
// to a validated W, with and without the one-sided simplification. Target: under 1 s.
#include "io/grid_import.h"
#include "planner/geometry/environment.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>

namespace {

using surecover::io::OccupancyGrid;

OccupancyGrid floor_plan() {
  OccupancyGrid g;
  g.width = g.height = 1000;
  g.cell_size = 0.05;
  g.free.assign(1000 * 1000, 1);
  const auto wall = [&](int c0, int r0, int c1, int r1) {  // inclusive box of obstacle cells
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c)
        if (c >= 0 && r >= 0 && c < 1000 && r < 1000) g.free[static_cast<std::size_t>(r) * 1000 + c] = 0;
  };
  wall(0, 0, 999, 4);
  wall(0, 995, 999, 999);
  wall(0, 0, 4, 999);
  wall(995, 0, 999, 999);
  // A 4 x 4 grid of rooms: partitions 4 cells thick with 30-cell (1.5 m) doors.
  for (int k = 1; k < 4; ++k) {
    const int x = k * 250;
    for (int y = 0; y < 1000; y += 250) {
      wall(x - 2, y, x + 1, y + 100);
      wall(x - 2, y + 130, x + 1, y + 249);
      wall(y, x - 2, y + 100, x + 1);
      wall(y + 130, x - 2, y + 249, x + 1);
    }
  }
  // Round pillars (radius 8 cells) in every room, and a diagonal wall in one.
  for (int cx = 60; cx < 1000; cx += 125)
    for (int cy = 60; cy < 1000; cy += 125)
      for (int r = cy - 8; r <= cy + 8; ++r)
        for (int c = cx - 8; c <= cx + 8; ++c)
          if ((c - cx) * (c - cx) + (r - cy) * (r - cy) <= 64) wall(c, r, c, r);
  for (int i = 0; i < 150; ++i) wall(520 + i, 520 + i, 523 + i, 520 + i);
  // Sensor specks: isolated obstacle cells (kept as holes) and noise along the walls.
  std::uint32_t state = 7;
  for (int i = 0; i < 1500; ++i) {
    state = state * 1664525u + 1013904223u;
    const int c = static_cast<int>(state % 1000);
    state = state * 1664525u + 1013904223u;
    const int r = static_cast<int>(state % 1000);
    wall(c, r, c, r);
  }
  return g;
}

void BM_ImportGrid(benchmark::State& state) {
  const OccupancyGrid grid = floor_plan();
  surecover::io::GridImportOptions options;
  options.simplify = static_cast<double>(state.range(0)) / 100.0;  // cm -> m
  std::size_t vertices = 0;
  for (auto _ : state) {
    const surecover::io::GridImport imported = surecover::io::import_grid(grid, options);
    const surecover::Environment env = surecover::Environment::from_polygon(imported.polygon);
    vertices = env.edges().size();
    benchmark::DoNotOptimize(env.area());
  }
  state.counters["vertices"] = static_cast<double>(vertices);
}
BENCHMARK(BM_ImportGrid)->Arg(0)->Arg(5)->Arg(10)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
