// Purpose: dashed lines as plain polylines, so dashes look the same on every backend and
// the drawing interface needs no dash state.
#pragma once

#include "render/canvas.h"

#include <vector>

namespace surecover::render {

// Cuts a polyline (closed: back to its first point) into dashes `on` units long with gaps
// `off` units long, measured along the line from its first point and carried across its
// vertices. on > 0, off >= 0; off == 0 returns the line itself.
std::vector<Path> dash_polyline(const Path& points, double on, double off, bool closed);

}  // namespace surecover::render
