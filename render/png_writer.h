// Purpose: PNG encoding of raster rows with libpng, for backends without a PNG writer of
// their own (OSMesa; Cairo writes its own PNGs).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace surecover::render {

struct RasterRows {
  int width = 0;                      // pixels
  std::vector<const std::uint8_t*> rows;  // top row first; each `width` pixels
  int bytes_per_pixel = 3;            // 3: R, G, B; 4: R, G, B and one ignored byte
};

// An 8-bit RGB PNG (no alpha) of the rows, unfiltered, zlib compression `level` (0 none ..
// 9 best).
// Throws std::runtime_error when libpng fails.
std::string encode_png(const RasterRows& raster, int level);

}  // namespace surecover::render
