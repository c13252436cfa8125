// Purpose: a raster frame as the video encoders take it: 8-bit sRGB, 3 bytes per pixel.
#pragma once

#include <cstdint>
#include <vector>

namespace surecover::render {

struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // rows top to bottom, pixels left to right, R G B each
};

}  // namespace surecover::render
