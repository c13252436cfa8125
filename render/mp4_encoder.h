// Purpose: MP4 files through FFmpeg's libraries (libavcodec, libavformat, libswscale):
// H.264 by libx264 when libavcodec has it (Debian 12's does), else MPEG-4 Part 2, which
// every libavcodec has; the codec used is reported, never chosen silently.
#pragma once

#include "render/frame_encoder.h"

#include <memory>

namespace surecover::render {

// Whether this libavcodec has the libx264 H.264 encoder.
bool h264_available();

class Mp4Encoder final : public FrameEncoder {
 public:
  // width, height: even (4:2:0 chroma), fps > 0. Output is deterministic: fixed encoder
  // settings and thread count, bit-exact flags, no creation time. Throws
  // std::invalid_argument for bad sizes, std::runtime_error when FFmpeg fails.
  Mp4Encoder(int width, int height, int fps);
  ~Mp4Encoder() override;
  Mp4Encoder(const Mp4Encoder&) = delete;
  Mp4Encoder& operator=(const Mp4Encoder&) = delete;

  void add_frame(const RgbImage& frame) override;
  std::string finish() override;
  std::string codec() const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace surecover::render
