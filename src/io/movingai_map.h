// Purpose: Moving AI Lab grid maps (.map: type/height/width/map header, then rows) read into
// an occupancy grid.
#pragma once

#include "io/occupancy_grid.h"

#include <string>

namespace surecover::io {

// Header lines "type T", "height H", "width W" (height and width in either order), "map",
// then H rows of W characters (without the "type" line, as in maps written by hand for MAPF
// solvers, the header starts at "height" or "width"): '.' and 'G' are free, '@', 'O', 'T', 'S' and 'W' obstacles.
// The format has no scale: `cell_size` (metres, > 0) places it, with the origin at the
// lower-left corner and the first row at the top. Trailing blank lines and CR-LF line ends
// are accepted. Throws InputError "FILE:LINE[:COL]: problem" for bad headers, rows of the
// wrong length or number and unknown characters.
OccupancyGrid parse_movingai_map(const std::string& text, const std::string& origin, double cell_size);

// True when the first non-blank line starts with "type " (how a Moving AI file is recognised).
bool looks_like_movingai_map(const std::string& text);

}  // namespace surecover::io
