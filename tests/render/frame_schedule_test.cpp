// Purpose: animation frame schedules (render/frame_schedule.h): frame count from fps and
// duration, the start first, the last step last and then held, several frames a step for
// short plans and even blocks of steps for long ones.
#include "render/frame_schedule.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

namespace surecover::render {
namespace {

TEST(FrameSchedule, FramesFollowFpsAndDurationFromTheStartToTheLastStep) {
  const FrameSchedule s = frame_schedule(129208, 25, 60.0);
  ASSERT_EQ(s.frames(), 1500u);
  EXPECT_DOUBLE_EQ(s.duration_s(), 60.0);
  EXPECT_EQ(s.steps_done.front(), 0u);
  EXPECT_TRUE(std::is_sorted(s.steps_done.begin(), s.steps_done.end()));
  EXPECT_EQ(s.growth_frames, 1500u - 50u) << "a 2 s hold at the end";
  for (std::size_t f = s.growth_frames - 1; f < s.frames(); ++f) EXPECT_EQ(s.steps_done[f], 129208u);
  // Even blocks: 129208 steps over 1449 intervals, 89 or 90 steps a frame.
  EXPECT_EQ(s.largest_block(), 90u);
  for (std::size_t f = 1; f < s.growth_frames; ++f) EXPECT_GE(s.steps_done[f] - s.steps_done[f - 1], 89u);
}

TEST(FrameSchedule, ShortPlansShowEveryStepForSeveralFrames) {
  const FrameSchedule s = frame_schedule(4, 10, 5.0);
  ASSERT_EQ(s.frames(), 50u);
  EXPECT_EQ(s.growth_frames, 40u) << "hold: a fifth of a short clip";
  EXPECT_EQ(s.largest_block(), 1u);
  for (std::size_t k = 0; k <= 4; ++k)
    EXPECT_EQ(std::count(s.steps_done.begin(), s.steps_done.begin() + 40, k), 8) << "an equal share for step " << k;
}

TEST(FrameSchedule, EvenAPlanWithoutStepsGetsTwoFrames) {
  const FrameSchedule s = frame_schedule(0, 25, 0.01);
  ASSERT_EQ(s.frames(), 2u);
  EXPECT_EQ(s.steps_done, (std::vector<std::size_t>{0, 0}));
  EXPECT_EQ(s.largest_block(), 0u);
}

TEST(FrameSchedule, DefaultDurationIsAQuarterSecondAStepBetween10And60Seconds) {
  EXPECT_EQ(default_duration_s(3), 10.0);
  EXPECT_EQ(default_duration_s(100), 25.0);
  EXPECT_EQ(default_duration_s(129208), 60.0);
}

TEST(FrameSchedule, RejectsBadRates) {
  EXPECT_THROW(frame_schedule(10, 0, 10.0), std::invalid_argument);
  EXPECT_THROW(frame_schedule(10, -5, 10.0), std::invalid_argument);
  EXPECT_THROW(frame_schedule(10, 25, 0.0), std::invalid_argument);
  EXPECT_THROW(frame_schedule(10, 60, 1e6), std::invalid_argument);
}

}  // namespace
}  // namespace surecover::render
