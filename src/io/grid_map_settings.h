// Purpose: the grid-map settings a user gives on the command line (--cell-size, --simplify,
// --component) or in a batch config (cell_size, simplify, component), checked and turned
// into the map reader's options. One rule for both, so a map imports the same either way.
#pragma once

#include "io/map_reader.h"

#include <optional>
#include <stdexcept>
#include <string>

namespace surecover::io {

struct GridMapSettings {
  std::optional<double> cell_size;     // metres per Moving AI cell (required for .map files)
  std::optional<double> simplify;      // metres; default io::default_simplify (grid_import.h)
  std::string component = "largest";   // "largest" or "containing:X,Y" (metres)
};

// Which setting a problem is about, so callers can name it their way (--cell-size, or
// environments[2].cell_size).
enum class GridSetting { kCellSize, kSimplify, kComponent };

// A problem with one setting: what() is the problem alone (e.g. "must be a positive number
// of metres, got -1"), `setting` says which, for the caller to name.
class GridSettingError : public std::invalid_argument {
 public:
  GridSettingError(GridSetting which, const std::string& message) : std::invalid_argument(message), setting(which) {}
  GridSetting setting;
};

// The reader's options for a robot of `radius` metres. Throws GridSettingError for a cell
// size that is not a positive finite number, a tolerance that is negative, not finite or not
// smaller than the radius, or a component that is neither form.
MapReadOptions map_read_options(const GridMapSettings& settings, double radius);

}  // namespace surecover::io
