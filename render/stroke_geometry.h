// Purpose: a stroked polyline as triangles (for backends that only fill: OSMesa), matching
// Cairo's round joins and round caps.
#pragma once

#include "render/canvas.h"

#include <vector>

namespace surecover::render {

// Triangles (three points each, any orientation, overlapping) whose union is the stroke of
// `points` with `width` units, round joins and caps: one rectangle per segment and one
// disc per vertex. Paint their union once (e.g. with a stencil) to honour alpha.
std::vector<Point> stroke_triangles(const Path& points, double width, bool closed);

}  // namespace surecover::render
