// Purpose: an sRGB colour with straight (not premultiplied) alpha, as every backend takes it.
#pragma once

#include <cstdint>

namespace surecover::render {

// Channels in [0, 1], sRGB-encoded as stored in an 8-bit image; backends blend in that
// encoding (no linear-light conversion), so every backend gives the same pixels.
struct Colour {
  double r = 0.0;
  double g = 0.0;
  double b = 0.0;
  double a = 1.0;

  // 0xRRGGBB -> opaque colour.
  static constexpr Colour hex(std::uint32_t rgb, double alpha = 1.0) {
    return {((rgb >> 16) & 0xFF) / 255.0, ((rgb >> 8) & 0xFF) / 255.0, (rgb & 0xFF) / 255.0, alpha};
  }
  constexpr Colour with_alpha(double alpha) const { return {r, g, b, alpha}; }
};

}  // namespace surecover::render
