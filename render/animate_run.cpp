// Purpose: drawing and encoding the animation of a saved run.
#include "render/animate_run.h"

#include "io/atomic_file.h"
#include "io/input_error.h"
#include "render/cairo_canvas.h"
#include "render/coverage_progression.h"
#include "render/font.h"
#include "render/frame_schedule.h"
#include "render/gif_encoder.h"
#include "render/mp4_encoder.h"
#include "render/plan_frame.h"
#include "render/saved_plan.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace surecover::render {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

}  // namespace

AnimationFormat animation_format(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".mp4") return AnimationFormat::kMp4;
  if (ext == ".gif") return AnimationFormat::kGif;
  throw io::InputError(file.string() + ": unknown animation format '" + (ext.empty() ? std::string("(no extension)") : ext) +
                       "' (expected .mp4 or .gif)");
}

std::string extension(AnimationFormat format) { return format == AnimationFormat::kMp4 ? "mp4" : "gif"; }

AnimationOptions resolved_options(const AnimationOptions& options, AnimationFormat format, std::size_t steps) {
  AnimationOptions o = options;
  const bool gif = format == AnimationFormat::kGif;
  const int max_fps = gif ? 50 : 60;
  if (o.fps == 0) o.fps = gif ? 10 : 25;
  if (o.fps < 1 || o.fps > max_fps)
    throw std::invalid_argument("fps: must be 1 .. " + std::to_string(max_fps) + (gif ? " for GIF" : "") + ", got " +
                                std::to_string(options.fps));
  if (o.duration_s == 0.0) o.duration_s = default_duration_s(steps);
  if (!(o.duration_s > 0.0) || !(o.duration_s <= 3600.0))
    throw std::invalid_argument("duration: must be more than 0 and at most 3600 seconds");
  if (o.width_px == 0) o.width_px = gif ? 720 : 1280;
  if (o.width_px < 200 || o.width_px > 3840 || o.width_px % 2 != 0)
    throw std::invalid_argument("width: must be an even number of pixels, 200 .. 3840, got " + std::to_string(options.width_px));
  o.threads = std::max(1, o.threads);
  return o;
}

AnimationReport animate_run(const std::filesystem::path& run_dir, const std::filesystem::path& output,
                            const AnimationOptions& options) {
  const AnimationFormat format = animation_format(output);
  resolved_options(options, format, 0);  // range checks before any reading
  std::error_code ec;
  if (const std::filesystem::path folder = output.parent_path(); !folder.empty() && !std::filesystem::is_directory(folder, ec))
    throw io::InputError(output.string() + ": cannot be written: " + folder.string() + " is not a directory");
  const auto t0 = Clock::now();
  const SavedPlan plan = read_saved_plan(run_dir);
  const AnimationOptions o = resolved_options(options, format, plan.steps.size());
  const FrameSchedule schedule = frame_schedule(plan.steps.size(), o.fps, o.duration_s);
  CoverageProgression progression(plan, o.threads);
  const PlanFrameLayout layout(plan, o.width_px);
  AnimationReport report;
  report.prepare_s = seconds_since(t0);

  const auto t1 = Clock::now();
  std::unique_ptr<FrameEncoder> encoder;
  if (format == AnimationFormat::kMp4) encoder = std::make_unique<Mp4Encoder>(layout.width(), layout.height(), o.fps);
  else encoder = std::make_unique<GifEncoder>(layout.width(), layout.height(), o.fps);
  const Font& font = Font::standard();
  RgbImage image;
  for (std::size_t f = 0; f < schedule.frames(); ++f) {
    const std::size_t done = schedule.steps_done[f];
    const bool finished = f >= schedule.growth_frames;
    // A frame showing what the previous one showed is not drawn again.
    const bool same = f > 0 && done == schedule.steps_done[f - 1] && finished == (f - 1 >= schedule.growth_frames);
    if (!same) {
      const CoverageSnapshot& now = progression.advance_to(done);
      PlanFrameState state;
      state.steps_done = done;
      state.covered = &now.covered;
      state.covered_area = now.area;
      state.plan_length = now.plan_length;
      state.finished = finished;
      if (done > 0) {
        state.step = &plan.steps[done - 1];
        state.step_region = &progression.step_region(done - 1);
      }
      CairoCanvas canvas(CairoTarget::kPng, layout.width(), layout.height(), font);
      PlanFrameFigure(layout, plan, state).draw(canvas);
      image = canvas.rgb_image();
    }
    encoder->add_frame(image);
  }
  const std::string bytes = encoder->finish();
  io::write_file_atomically(output, bytes);
  report.frames_s = seconds_since(t1);

  report.file = output;
  report.codec = encoder->codec();
  report.frames = schedule.frames();
  report.width = layout.width();
  report.height = layout.height();
  report.fps = o.fps;
  report.duration_s = schedule.duration_s();
  report.steps = plan.steps.size();
  report.largest_block = schedule.largest_block();
  report.bytes = bytes.size();
  report.map_box = layout.map_box();
  report.pixels_per_metre = layout.transform().scale();
  return report;
}

}  // namespace surecover::render
