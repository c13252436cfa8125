// Purpose: the animation of one saved run (`surecover animate`, the batch's
// output.animations): its frames drawn off-screen with Cairo from the coverage
// progression, encoded as MP4 (H.264) or GIF, written atomically.
#pragma once

#include "render/map_transform.h"

#include <cstddef>
#include <filesystem>
#include <string>

namespace surecover::render {

enum class AnimationFormat { kMp4, kGif };

// The format an output file's extension names (.mp4 or .gif, any case). Throws
// io::InputError naming the file for any other.
AnimationFormat animation_format(const std::filesystem::path& file);
std::string extension(AnimationFormat format);  // "mp4", "gif"

struct AnimationOptions {
  int fps = 0;              // frames per second, 1 .. 60 (GIF: 1 .. 50); 0: 25 for MP4, 10 for GIF
  double duration_s = 0.0;  // clip length in seconds, (0, 3600]; 0: default_duration_s(steps)
  int width_px = 0;         // frame width, even, 200 .. 3840; 0: 1280 for MP4, 720 for GIF
  int threads = 1;          // for building the step regions (the result does not depend on it)
};

// The options with their defaults filled in for `format` and a plan of `steps` steps.
// Throws std::invalid_argument naming the setting ("fps", "duration", "width") and the
// accepted range when one is out of range.
AnimationOptions resolved_options(const AnimationOptions& options, AnimationFormat format, std::size_t steps);

struct AnimationReport {
  std::filesystem::path file;
  std::string codec;            // e.g. "H.264 (libx264)"
  std::size_t frames = 0;
  int width = 0, height = 0;    // pixels
  int fps = 0;
  double duration_s = 0.0;      // frames / fps
  std::size_t steps = 0;        // of the plan
  std::size_t largest_block = 0;  // most steps one frame advances
  std::size_t bytes = 0;
  Box map_box;                  // where the map lies in each frame (pixels)
  double pixels_per_metre = 0.0;
  double prepare_s = 0.0;       // reading plan.json, step regions, nominal lengths
  double frames_s = 0.0;        // unions, drawing and encoding
};

// Reads RUN_DIR/plan.json, draws every frame and writes `output` (its extension chooses
// the format) atomically: a reader sees no file or the whole clip. Checks the output's
// extension and the options before reading anything. Throws io::InputError naming the
// file for a missing or malformed plan.json, an unknown extension or an unwritable
// output, std::invalid_argument for options out of range.
AnimationReport animate_run(const std::filesystem::path& run_dir, const std::filesystem::path& output,
                            const AnimationOptions& options);

}  // namespace surecover::render
