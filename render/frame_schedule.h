// Purpose: which moment of a plan each frame of its animation shows: the clip walks from
// the start (nothing covered) to the last step in evenly spaced steps (several frames a
// step for short plans, blocks of steps for long ones), then holds the final coverage.
#pragma once

#include <cstddef>
#include <vector>

namespace surecover::render {

struct FrameSchedule {
  int fps = 25;
  // steps_done[f]: steps executed in frame f. Non-decreasing; the first is 0, and every
  // frame from `growth_frames` on shows the finished plan (all steps).
  std::vector<std::size_t> steps_done;
  std::size_t growth_frames = 0;  // frames before the final hold

  std::size_t frames() const { return steps_done.size(); }
  double duration_s() const { return static_cast<double>(frames()) / fps; }
  // Most steps one frame advances (1 or less: step by step).
  std::size_t largest_block() const;
};

// Default clip length for a plan of `steps` steps: 0.25 s a step, at least 10 s and at
// most 60 s (a long plan is shown in blocks of steps so that it stays under a minute).
double default_duration_s(std::size_t steps);

// A clip of round(duration_s x fps) frames (at least 2): the last min(2 s, duration / 5)
// hold the finished plan. Of the G growth frames, when G > steps each state (0 .. steps
// done) is shown by an equal share, frame f showing floor(f (steps + 1) / G) steps; else
// frame f shows round(f x steps / (G - 1)) steps (blocks of steps). Throws std::invalid_argument for
// fps < 1 or a duration that gives more than 216,000 frames (an hour at 60 fps).
FrameSchedule frame_schedule(std::size_t steps, int fps, double duration_s);

}  // namespace surecover::render
