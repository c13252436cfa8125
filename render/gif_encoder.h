// Purpose: animated GIF files through giflib: each frame's changed rectangle with its own
// 256-colour table (giflib's median-cut GifQuantizeBuffer, which keeps 5 bits a channel:
// colours come back within 7 of 255), looping forever.
#pragma once

#include "render/frame_encoder.h"

#include <memory>

namespace surecover::render {

class GifEncoder final : public FrameEncoder {
 public:
  // fps > 0. Frame i starts at round(100 i / fps) hundredths of a second (GIF's unit), so
  // the clip lasts frames / fps seconds to within 0.01 s. Throws std::invalid_argument for
  // bad sizes, std::runtime_error when giflib fails.
  GifEncoder(int width, int height, int fps);
  ~GifEncoder() override;
  GifEncoder(const GifEncoder&) = delete;
  GifEncoder& operator=(const GifEncoder&) = delete;

  void add_frame(const RgbImage& frame) override;
  std::string finish() override;
  std::string codec() const override { return "GIF (giflib, 256 colours per frame)"; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace surecover::render
