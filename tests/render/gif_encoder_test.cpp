// Purpose: GIF encoding (render/gif_encoder.h): frames decode back (giflib) with their
// count, size, colours (to giflib's 5 bits a channel) and delays adding up to the clip's length; unchanged frames stay
// frames; the clip loops; the same frames give the same bytes.
#include "render/gif_encoder.h"
#include "video_decoding.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <numeric>
#include <stdexcept>

namespace surecover::render {
namespace {

// A grey frame with a blue square that moves right one step per frame (frames 3 and 4
// are equal).
RgbImage frame(int i) {
  const int width = 200, height = 120, at = 10 + 15 * (i == 4 ? 3 : i);
  RgbImage f{width, height, std::vector<std::uint8_t>(static_cast<std::size_t>(width) * height * 3, 221)};
  for (int y = 40; y < 80; ++y)
    for (int x = at; x < at + 40; ++x) {
      std::uint8_t* p = &f.rgb[(static_cast<std::size_t>(y) * width + x) * 3];
      p[0] = 0, p[1] = 114, p[2] = 178;
    }
  return f;
}

std::string encode(int fps) {
  GifEncoder encoder(200, 120, fps);
  for (int i = 0; i < 6; ++i) encoder.add_frame(frame(i));
  return encoder.finish();
}

TEST(GifEncoder, FramesDecodeBackExactlyWithTheirDelays) {
  testing::TempDir dir;
  const testing::DecodedVideo video = testing::decode_gif(dir.write("clip.gif", encode(3)));
  EXPECT_EQ(video.width, 200);
  EXPECT_EQ(video.height, 120);
  EXPECT_TRUE(video.loops);
  ASSERT_EQ(video.frames.size(), 6u) << "an unchanged frame is still a frame";
  for (int i = 0; i < 6; ++i) {
    const testing::Image& decoded = video.frames[static_cast<std::size_t>(i)];
    const RgbImage original = frame(i);
    ASSERT_EQ(decoded.rgb.size(), original.rgb.size());
    // giflib's quantiser keeps 5 bits a channel: flat colours come back within 7.
    int worst = 0;
    for (std::size_t k = 0; k < decoded.rgb.size(); ++k) worst = std::max(worst, std::abs(decoded.rgb[k] - original.rgb[k]));
    EXPECT_LE(worst, 7) << "frame " << i;
  }
  // 3 fps: frames start at 0, 33, 67, 100, 133, 167 hundredths; the clip lasts 2 s.
  EXPECT_EQ(video.delays_cs, (std::vector<int>{33, 34, 33, 33, 34, 33}));
  EXPECT_EQ(std::accumulate(video.delays_cs.begin(), video.delays_cs.end(), 0), 200);
}

TEST(GifEncoder, SameFramesSameBytes) { EXPECT_EQ(encode(10), encode(10)); }

TEST(GifEncoder, RejectsBadRatesAndFramesOfAnotherSize) {
  EXPECT_THROW(GifEncoder(200, 120, 0), std::invalid_argument);
  EXPECT_THROW(GifEncoder(200, 120, 51), std::invalid_argument);
  GifEncoder encoder(200, 120, 10);
  EXPECT_THROW(encoder.add_frame(RgbImage{10, 10, std::vector<std::uint8_t>(300, 0)}), std::invalid_argument);
}

}  // namespace
}  // namespace surecover::render
