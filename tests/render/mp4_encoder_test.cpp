// Purpose: MP4 encoding (render/mp4_encoder.h): Debian 12's libavcodec has libx264, frames
// decode back (libavformat) with their count, size, rate and colours, and the same frames
// give the same bytes.
#include "render/mp4_encoder.h"
#include "video_decoding.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace surecover::render {
namespace {

// Frame i: a horizontal band of a colour that changes from frame to frame on white.
RgbImage frame(int width, int height, int i) {
  RgbImage f{width, height, std::vector<std::uint8_t>(static_cast<std::size_t>(width) * height * 3, 255)};
  for (int y = height / 4; y < height / 2; ++y)
    for (int x = 0; x < width; ++x) {
      std::uint8_t* p = &f.rgb[(static_cast<std::size_t>(y) * width + x) * 3];
      p[0] = static_cast<std::uint8_t>(20 * i), p[1] = 114, p[2] = 178;
    }
  return f;
}

std::string encode(int frames) {
  Mp4Encoder encoder(320, 240, 10);
  for (int i = 0; i < frames; ++i) encoder.add_frame(frame(320, 240, i));
  return encoder.finish();
}

TEST(Mp4Encoder, Debian12sLibavcodecHasLibx264) {
  EXPECT_TRUE(h264_available()) << "libx264 missing: install libavcodec59 from Debian 12 (ci/setup)";
  EXPECT_EQ(Mp4Encoder(320, 240, 10).codec(), "H.264 (libx264)");
}

TEST(Mp4Encoder, FramesDecodeBackWithTheirCountSizeRateAndColours) {
  testing::TempDir dir;
  const std::filesystem::path file = dir.write("clip.mp4", encode(12));
  const testing::DecodedVideo video = testing::decode_mp4(file);
  EXPECT_EQ(video.codec, "h264");
  EXPECT_EQ(video.width, 320);
  EXPECT_EQ(video.height, 240);
  EXPECT_DOUBLE_EQ(video.fps, 10.0);
  ASSERT_EQ(video.frames.size(), 12u) << "every frame, the last one too";
  for (int i = 0; i < 12; ++i) {
    const testing::Image& f = video.frames[static_cast<std::size_t>(i)];
    const unsigned char* band = f.at(160, 90);
    EXPECT_NEAR(band[0], 20 * i, 12) << i;
    EXPECT_NEAR(band[1], 114, 12) << i;
    EXPECT_NEAR(band[2], 178, 12) << i;
    const unsigned char* white = f.at(160, 200);
    EXPECT_GE(white[0], 240) << i;
  }
}

TEST(Mp4Encoder, SameFramesSameBytes) {
  const std::string a = encode(8), b = encode(8);
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, b);
}

TEST(Mp4Encoder, RejectsOddSizesAndFramesOfAnotherSize) {
  EXPECT_THROW(Mp4Encoder(321, 240, 10), std::invalid_argument);
  EXPECT_THROW(Mp4Encoder(320, 240, 0), std::invalid_argument);
  Mp4Encoder encoder(320, 240, 10);
  EXPECT_THROW(encoder.add_frame(frame(322, 240, 0)), std::invalid_argument);
}

}  // namespace
}  // namespace surecover::render
