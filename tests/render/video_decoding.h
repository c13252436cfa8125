// Purpose: test helper: video files decoded back into RGB frames, MP4 with libavformat and
// libavcodec (converted by libswscale), GIF with giflib (frames composited as a viewer
// shows them), to check what the animation wrote.
#pragma once

#include "render/render_test_support.h"

#include <filesystem>
#include <string>
#include <vector>

namespace surecover::testing {

struct DecodedVideo {
  std::string codec;            // libavcodec's decoder name ("h264"), or "gif"
  int width = 0, height = 0;
  double fps = 0.0;             // MP4: the stream's average frame rate
  std::vector<Image> frames;    // in display order
  std::vector<int> delays_cs;   // GIF: each frame's delay in hundredths of a second
  bool loops = false;           // GIF: has the NETSCAPE2.0 loop extension
};

// Throws std::runtime_error when the file cannot be opened or decoded.
DecodedVideo decode_mp4(const std::filesystem::path& file);
DecodedVideo decode_gif(const std::filesystem::path& file);

}  // namespace surecover::testing
