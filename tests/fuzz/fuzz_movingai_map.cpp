// Purpose: libFuzzer target for Moving AI grid maps: parsing (io::parse_movingai_map), then,
// for small grids, the free components and their traced boundaries, which grid_trace.h
// promises are valid polygons (Environment::from_polygon rejecting one is a finding), and
// the whole import as `surecover plan x.map --cell-size 0.5` does it (io::read_map: grid
// import, simplification, validation). Anything but io::InputError escaping is a finding.
#include "fuzz_support.h"
#include "io/grid_components.h"
#include "io/grid_trace.h"
#include "io/input_error.h"
#include "io/map_reader.h"
#include "io/movingai_map.h"
#include "planner/geometry/environment.h"

#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace surecover;
  const std::string s = fuzz::text(data, size);
  io::looks_like_movingai_map(s);
  io::OccupancyGrid grid;
  try {
    grid = io::parse_movingai_map(s, "fuzz.map", 0.5);
  } catch (const io::InputError&) {
    return 0;
  }
  if (static_cast<long>(grid.width) * grid.height > 64 * 64) return 0;
  try {
    io::MapReadOptions options;
    options.cell_size = 0.5;
    io::read_map(fuzz::scratch_file("map.map", data, size), options);
  } catch (const io::InputError&) {
  }
  const io::GridComponents components = io::label_components(grid);
  for (std::size_t id = 0; id < components.components.size(); ++id) {
    const Polygon p = io::trace_component(components, grid.width, grid.height, static_cast<int>(id));
    try {
      Environment::from_polygon(p);
    } catch (const GeometryError& e) {
      std::fprintf(stderr, "traced component %zu is not a valid polygon: %s\n", id, e.what());
      std::abort();
    }
  }
  return 0;
}
