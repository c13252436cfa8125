// Purpose: checking grid-map settings (grid_map_settings.h).
#include "io/grid_map_settings.h"

#include "io/number_format.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace surecover::io {

MapReadOptions map_read_options(const GridMapSettings& settings, double radius) {
  const auto fail = [](GridSetting s, const std::string& message) { throw GridSettingError(s, message); };
  MapReadOptions options;
  if (settings.cell_size) {
    if (!(*settings.cell_size > 0.0) || !std::isfinite(*settings.cell_size))
      fail(GridSetting::kCellSize, "must be a positive number of metres, got " + format_double(*settings.cell_size));
    options.cell_size = settings.cell_size;
  }
  if (settings.simplify) {  // else the default for the grid's cells (io::default_simplify)
    const double simplify = *settings.simplify;
    if (!(simplify >= 0.0) || !std::isfinite(simplify))
      fail(GridSetting::kSimplify, "must be a non-negative number of metres, got " + format_double(simplify));
    if (simplify >= radius)
      fail(GridSetting::kSimplify, "must be smaller than the robot radius (" + format_double(radius) +
                                              " m), got " + format_double(simplify));
    options.grid.simplify = simplify;
  }
  options.grid.robot_radius = radius;
  const std::string prefix = "containing:";
  if (settings.component.rfind(prefix, 0) == 0) {
    std::istringstream in(settings.component.substr(prefix.size()));
    double x = 0, y = 0;
    char comma = 0;
    if (!(in >> x >> comma >> y) || comma != ',' || !(in >> std::ws).eof() || !std::isfinite(x) || !std::isfinite(y))
      fail(GridSetting::kComponent, "expected containing:X,Y in metres, got '" + settings.component + "'");
    options.grid.containing = Vec2(x, y);
  } else if (settings.component != "largest") {
    fail(GridSetting::kComponent, "expected largest or containing:X,Y, got '" + settings.component + "'");
  }
  return options;
}

}  // namespace surecover::io
