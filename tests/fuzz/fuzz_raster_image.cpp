// Purpose: libFuzzer target for the images of ROS maps (io::read_raster_image: PGM/PPM/PBM/PAM
// through libnetpbm, PNG through libpng), read from a scratch file as the reader takes a
// path. Anything but io::InputError escaping is a finding, and so is an image whose pixel
// arrays do not match its size.
#include "fuzz_support.h"
#include "io/input_error.h"
#include "io/raster_image.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace surecover;
  try {
    const io::RasterImage image = io::read_raster_image(fuzz::scratch_file("image", data, size));
    const std::size_t pixels = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
    if (image.width <= 0 || image.height <= 0 || image.colour.size() != pixels ||
        (image.has_alpha && image.alpha.size() != pixels))
      std::abort();
  } catch (const io::InputError&) {
  }
  return 0;
}
