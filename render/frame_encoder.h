// Purpose: what the animation writes frames into: an encoder of one video file held in
// memory (MP4 through FFmpeg's libraries, GIF through giflib), so the file is written
// atomically once complete.
#pragma once

#include "render/rgb_image.h"

#include <string>

namespace surecover::render {

class FrameEncoder {
 public:
  virtual ~FrameEncoder() = default;
  // Appends one frame shown for 1 / fps seconds; every frame has the encoder's size.
  // Throws std::runtime_error when the library fails, std::invalid_argument for a frame of
  // another size.
  virtual void add_frame(const RgbImage& frame) = 0;
  // Ends the stream and returns the encoded file. Call once, after the last frame.
  virtual std::string finish() = 0;
  // The codec in words, e.g. "H.264 (libx264)".
  virtual std::string codec() const = 0;
};

}  // namespace surecover::render
