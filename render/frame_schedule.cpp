// Purpose: frame schedules of animations.
#include "render/frame_schedule.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace surecover::render {

std::size_t FrameSchedule::largest_block() const {
  std::size_t block = 0;
  for (std::size_t f = 1; f < steps_done.size(); ++f) block = std::max(block, steps_done[f] - steps_done[f - 1]);
  return block;
}

double default_duration_s(std::size_t steps) { return std::clamp(0.25 * static_cast<double>(steps), 10.0, 60.0); }

FrameSchedule frame_schedule(std::size_t steps, int fps, double duration_s) {
  if (fps < 1) throw std::invalid_argument("fps must be at least 1");
  if (!(duration_s > 0) || !std::isfinite(duration_s)) throw std::invalid_argument("the duration must be positive");
  const double raw_frames = std::round(duration_s * fps);
  if (raw_frames > 216000) throw std::invalid_argument("the clip would have more than 216,000 frames");
  const std::size_t frames = std::max<std::size_t>(2, static_cast<std::size_t>(raw_frames));
  const std::size_t hold = std::min<std::size_t>(static_cast<std::size_t>(std::lround(std::min(2.0, duration_s / 5.0) * fps)),
                                                 frames - 2);
  FrameSchedule s;
  s.fps = fps;
  s.growth_frames = frames - hold;
  s.steps_done.reserve(frames);
  const std::size_t g = s.growth_frames;
  if (g >= steps + 1) {
    // Frames enough for every step: each of the steps + 1 states gets an equal share.
    for (std::size_t f = 0; f < g; ++f) s.steps_done.push_back(f * (steps + 1) / g);
  } else {
    // Blocks of steps, evenly spaced from the start to the last step.
    const double last = static_cast<double>(g - 1);
    for (std::size_t f = 0; f < g; ++f)
      s.steps_done.push_back(static_cast<std::size_t>(std::llround(static_cast<double>(f) * static_cast<double>(steps) / last)));
  }
  s.steps_done.back() = steps;
  s.steps_done.resize(frames, steps);
  return s;
}

}  // namespace surecover::render
