// Purpose: the animation of a saved run (render/animate_run.h) and `surecover animate` as a
// subprocess: frame count and size follow the settings, decoding gives the frames back,
// the first frame shows nothing covered and the last the run's CCR (pixel area within 1 %
// of the polygon's), the same run gives the same bytes, and bad input (no plan.json, fps
// <= 0, an unknown extension) is one error line, exit 2, with nothing written.
#include "io/input_error.h"
#include "io/wkt.h"
#include "render/animate_run.h"
#include "render/palette.h"
#include "render/playback_style.h"
#include "video_decoding.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace surecover::render {
namespace {

namespace fs = std::filesystem;

const fs::path& run() {
  static const fs::path dir = testing::smoke_results() / "runs/two_rooms/theta_1.0";
  return dir;
}

double ccr_area() { return area(io::multipolygon_from_wkt(testing::slurp(run() / "ccr.wkt"))); }

// Pixel area of the coverage colour in a frame's map. Lossy video blurs colours: pixels
// within `tolerance` of the grey-to-blue line count by their share of blue.
double covered_pixels(const testing::Image& frame, const AnimationReport& r, double tolerance) {
  return testing::painted_area(frame, r.map_box.x0, r.map_box.y0, r.map_box.x1, r.map_box.y1, kUncovered, kCoveredSoFar,
                               tolerance);
}

void expect_first_empty_last_ccr(const testing::DecodedVideo& video, const AnimationReport& r, double tolerance) {
  ASSERT_FALSE(video.frames.empty());
  const double scale2 = r.pixels_per_metre * r.pixels_per_metre;
  EXPECT_LT(covered_pixels(video.frames.front(), r, tolerance), 2e-3 * 18.24 * scale2) << "the first frame covers nothing";
  const double expected = ccr_area() * scale2;
  EXPECT_NEAR(covered_pixels(video.frames.back(), r, tolerance), expected, 0.01 * expected) << "the last frame is the CCR";
  // Some frame between shows it partial (a tour may reach most of its CCR early, so no
  // particular frame is; the robot's disk and lossy coding move counts by a few percent).
  bool partial = false;
  for (const testing::Image& frame : video.frames) {
    const double covered = covered_pixels(frame, r, tolerance);
    partial = partial || (covered > 0.05 * expected && covered < 0.95 * expected);
  }
  EXPECT_TRUE(partial) << "some frame shows the coverage partial";
}

TEST(AnimateRun, Mp4HasTheFramesOfTheSettingsAndEndsOnTheCcr) {
  testing::TempDir dir;
  AnimationOptions options;
  options.fps = 12;
  options.duration_s = 3.0;
  options.width_px = 640;
  const AnimationReport r = animate_run(run(), dir / "clip.mp4", options);
  EXPECT_EQ(r.frames, 36u);
  EXPECT_EQ(r.width, 640);
  EXPECT_EQ(r.height % 2, 0);
  EXPECT_EQ(r.fps, 12);
  EXPECT_DOUBLE_EQ(r.duration_s, 3.0);
  EXPECT_EQ(r.codec, "H.264 (libx264)");
  EXPECT_EQ(r.bytes, fs::file_size(dir / "clip.mp4"));
  // More steps than frames: frames advance by blocks of steps, together all of them.
  ASSERT_GT(r.steps, 2 * r.frames);
  EXPECT_GE(r.largest_block, r.steps / r.frames) << r.steps << " steps in " << r.frames << " frames: blocks of steps";
  const testing::DecodedVideo video = testing::decode_mp4(dir / "clip.mp4");
  EXPECT_EQ(video.codec, "h264");
  EXPECT_EQ(video.width, r.width);
  EXPECT_EQ(video.height, r.height);
  EXPECT_DOUBLE_EQ(video.fps, 12.0);
  EXPECT_EQ(video.frames.size(), 36u);
  expect_first_empty_last_ccr(video, r, 40.0);
  EXPECT_EQ(dir.entries(), std::set<std::string>{"clip.mp4"}) << "no temporary file left";
}

TEST(AnimateRun, GifHasTheFramesOfTheSettingsAndEndsOnTheCcr) {
  testing::TempDir dir;
  AnimationOptions options;
  options.fps = 10;
  options.duration_s = 2.5;
  options.width_px = 500;
  const AnimationReport r = animate_run(run(), dir / "clip.GIF", options);  // extension in any case
  EXPECT_EQ(r.frames, 25u);
  const testing::DecodedVideo video = testing::decode_gif(dir / "clip.GIF");
  EXPECT_EQ(video.width, 500);
  EXPECT_EQ(video.height, r.height);
  ASSERT_EQ(video.frames.size(), 25u);
  int total = 0;
  for (const int d : video.delays_cs) total += d;
  EXPECT_EQ(total, 250) << "2.5 s";
  expect_first_empty_last_ccr(video, r, 24.0);
}

TEST(AnimateRun, SameRunSameFrames) {
  // The region threads do not change the pictures: the GIFs (lossless frames) are the same
  // byte for byte. The MP4s decode to the same pictures within H.264's loss; their bytes
  // are not compared: Debian 12's libx264 (core 164), single-threaded, encoded identical
  // YUV frames of this run into two different streams in about a third of the runs
  // (measured 2026-12-25; not traced further).
  testing::TempDir dir;
  AnimationOptions options;
  options.fps = 5;
  options.duration_s = 2.0;
  options.width_px = 320;
  options.threads = 1;
  animate_run(run(), dir / "a.mp4", options);
  animate_run(run(), dir / "a.gif", options);
  options.threads = 2;  // the threads build the regions; the pictures do not depend on them
  animate_run(run(), dir / "b.mp4", options);
  animate_run(run(), dir / "b.gif", options);
  EXPECT_EQ(testing::slurp(dir / "a.gif"), testing::slurp(dir / "b.gif"));
  const testing::DecodedVideo a = testing::decode_mp4(dir / "a.mp4"), b = testing::decode_mp4(dir / "b.mp4");
  ASSERT_EQ(a.frames.size(), b.frames.size());
  ASSERT_FALSE(a.frames.empty());
  for (std::size_t f = 0; f < a.frames.size(); ++f) {
    ASSERT_EQ(a.frames[f].rgb.size(), b.frames[f].rgb.size()) << f;
    double diff = 0.0;
    for (std::size_t i = 0; i < a.frames[f].rgb.size(); ++i) diff += std::abs(a.frames[f].rgb[i] - b.frames[f].rgb[i]);
    EXPECT_LT(diff / static_cast<double>(a.frames[f].rgb.size()), 1.0) << "frame " << f;
  }
}

TEST(AnimateRun, DefaultsFollowTheFormatAndThePlan) {
  const AnimationOptions mp4 = resolved_options({}, AnimationFormat::kMp4, 129208);
  EXPECT_EQ(mp4.fps, 25);
  EXPECT_EQ(mp4.width_px, 1280);
  EXPECT_EQ(mp4.duration_s, 60.0) << "a long plan stays within a minute";
  const AnimationOptions gif = resolved_options({}, AnimationFormat::kGif, 20);
  EXPECT_EQ(gif.fps, 10);
  EXPECT_EQ(gif.width_px, 720);
  EXPECT_EQ(gif.duration_s, 10.0);
  AnimationOptions bad;
  bad.fps = 51;
  EXPECT_THROW(resolved_options(bad, AnimationFormat::kGif, 10), std::invalid_argument);
  bad = {};
  bad.width_px = 641;
  EXPECT_THROW(resolved_options(bad, AnimationFormat::kMp4, 10), std::invalid_argument);
  bad = {};
  bad.duration_s = -1;
  EXPECT_THROW(resolved_options(bad, AnimationFormat::kMp4, 10), std::invalid_argument);
}

TEST(AnimateRun, BadInputThrowsAndWritesNothing) {
  testing::TempDir dir;
  EXPECT_THROW(animate_run(dir.path(), dir / "clip.mp4", {}), io::InputError) << "no plan.json";
  EXPECT_THROW(animate_run(run(), dir / "clip.avi", {}), io::InputError);
  AnimationOptions fps;
  fps.fps = -2;
  EXPECT_THROW(animate_run(run(), dir / "clip.mp4", fps), std::invalid_argument);
  EXPECT_TRUE(dir.entries().empty());
}

// `surecover animate` as the user runs it.
class AnimateCommand : public ::testing::Test {
 protected:
  testing::Outcome animate(const std::vector<std::string>& args) {
    std::vector<std::string> all = {"animate"};
    all.insert(all.end(), args.begin(), args.end());
    return testing::run_surecover(all, scratch_);
  }
  void expect_one_line_error(const testing::Outcome& o, const std::string& names) {
    EXPECT_EQ(o.exit_code, 2) << o.err;
    EXPECT_TRUE(o.out.empty()) << o.out;
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
    EXPECT_NE(o.err.find(names), std::string::npos) << o.err;
  }
  testing::TempDir scratch_;
  testing::TempDir out_;
};

TEST_F(AnimateCommand, WritesTheClipAndSaysWhat) {
  const auto o = animate({run().string(), "-o", (out_ / "talk.mp4").string(), "--fps", "10", "--duration", "2", "--width", "400"});
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_TRUE(o.err.empty()) << o.err;
  EXPECT_NE(o.out.find("20 frames 400x"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("H.264 (libx264)"), std::string::npos) << o.out;
  EXPECT_EQ(testing::decode_mp4(out_ / "talk.mp4").frames.size(), 20u);
}

TEST_F(AnimateCommand, RunFolderWithoutPlanJson) {
  const auto o = animate({out_.path().string(), "-o", (out_ / "x.mp4").string()});
  expect_one_line_error(o, (out_.path() / "plan.json").string());
  EXPECT_TRUE(out_.entries().empty());
}

TEST_F(AnimateCommand, ZeroOrNegativeFps) {
  for (const char* fps : {"0", "-3"}) {
    const auto o = animate({run().string(), "-o", (out_ / "x.mp4").string(), "--fps", fps});
    expect_one_line_error(o, "--fps");
  }
  expect_one_line_error(animate({run().string(), "-o", (out_ / "x.gif").string(), "--fps", "60"}), "--fps");
  EXPECT_TRUE(out_.entries().empty());
}

TEST_F(AnimateCommand, UnknownExtension) {
  const auto o = animate({run().string(), "-o", (out_ / "clip.avi").string()});
  expect_one_line_error(o, (out_ / "clip.avi").string());
  EXPECT_NE(o.err.find(".mp4 or .gif"), std::string::npos) << o.err;
  EXPECT_TRUE(out_.entries().empty());
}

TEST_F(AnimateCommand, OtherBadOptions) {
  expect_one_line_error(animate({run().string(), "-o", (out_ / "x.mp4").string(), "--width", "641"}), "--width");
  expect_one_line_error(animate({run().string(), "-o", (out_ / "x.mp4").string(), "--duration", "0"}), "--duration");
  expect_one_line_error(animate({run().string(), "-o", (out_ / "missing/x.mp4").string(), "--duration", "0.5",
                                 "--width", "200"}),
                        (out_ / "missing/x.mp4").string());
  EXPECT_TRUE(out_.entries().empty());
}

}  // namespace
}  // namespace surecover::render
