// Purpose: figure sizing helpers.
#include "render/figure.h"

#include <cmath>
#include <stdexcept>

namespace surecover::render {

FigureSize physical_size(double width_in, double dpi, double font_pt) {
  if (!(width_in > 0.0) || !(dpi > 0.0) || !std::isfinite(width_in * dpi))
    throw std::invalid_argument("figure size: width and dpi must be positive");
  FigureSize size;
  size.width_px = static_cast<int>(std::lround(width_in * dpi));
  size.dpi = dpi;
  size.font_pt = font_pt;
  return size;
}

}  // namespace surecover::render
