// Purpose: splits a large even-odd fill into grid cells, so a rasteriser that fills by
// stencil parity (OSMesa) touches each pixel about once: cells wholly inside the shape are
// painted directly, cells wholly outside are skipped, and only cells the outline crosses
// go through the stencil, with the rings clipped to those cells.
#pragma once

#include "render/canvas.h"
#include "render/map_transform.h"

#include <vector>

namespace surecover::render {

struct CellFill {
  std::vector<Box> inside;     // rectangles wholly inside the shape (runs of cells)
  std::vector<Box> crossed;    // cells the outline passes through
  std::vector<Path> pieces;    // the rings clipped to the crossed cells: their even-odd fill
                               // within each crossed cell is the shape's
};

// The part of the even-odd fill of `rings` within `bounds`, on a grid of `cell`-unit
// squares anchored at (0, 0). Cell borders lie on multiples of `cell`: choose an integer,
// so that no pixel sample falls on them.
CellFill split_into_cells(const std::vector<Path>& rings, double cell, const Box& bounds);

// Sutherland-Hodgman clip of a ring to an axis-aligned rectangle. Within the rectangle the
// result has the winding numbers of the ring (hence its even-odd fill); outside, none.
// Points on the rectangle's sides are exact (the side's coordinate itself).
Path clip_ring(const Path& ring, const Box& box);

}  // namespace surecover::render
