// Purpose: scale bar drawing.
#include "render/scale_bar.h"

#include "io/number_format.h"
#include "render/nice_numbers.h"
#include "render/palette.h"

namespace surecover::render {

double draw_scale_bar(Canvas& canvas, Point left, double px_per_metre, double max_width, double em) {
  const double metres = nice_length(max_width / px_per_metre);
  const double length = metres * px_per_metre;
  const double x0 = left.x, x1 = left.x + length, y = left.y;
  const double h = 0.22 * em;  // half the bar's thickness
  // Black bar with a white first half, as on maps: reads on any background.
  const Path bar{{x0, y - h}, {x1, y - h}, {x1, y + h}, {x0, y + h}};
  canvas.fill_polygon({bar}, kInk);
  const double inset = 0.06 * em;
  const double xm = (x0 + x1) / 2;
  canvas.fill_polygon({{{x0 + inset, y - h + inset}, {xm, y - h + inset}, {xm, y + h - inset}, {x0 + inset, y + h - inset}}},
                      kBackground);
  for (const double x : {x0, x1}) canvas.stroke_polyline({{x, y - 2.2 * h}, {x, y + 2.2 * h}}, 0.08 * em, kInk, false);
  canvas.draw_text({x1 + 0.5 * em, y + 0.33 * em}, io::format_double(metres) + " m", 0.9 * em, kInk, TextAlign::kLeft, 0.0);
  return metres;
}

}  // namespace surecover::render
