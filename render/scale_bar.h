// Purpose: a scale bar in metres for map figures.
#pragma once

#include "render/canvas.h"
#include "render/font.h"

namespace surecover::render {

// Draws a bar of a round length (1, 2 or 5 x 10^k m) at most max_width units long, with end
// ticks and its length as a label to its right; the bar's left end at `left`, on the
// bar's centre line. px_per_metre: the map's scale. Returns the bar's length in metres.
double draw_scale_bar(Canvas& canvas, Point left, double px_per_metre, double max_width, double em);

}  // namespace surecover::render
