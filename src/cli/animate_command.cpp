// Purpose: the animate subcommand: options -> render::AnimationOptions, then
// render::animate_run; one line on stdout, or one error line on stderr (exit 2).
#include "cli/animate_command.h"

#include "cli/exit_codes.h"
#include "io/input_error.h"
#include "render/animate_run.h"

#include <iostream>
#include <memory>
#include <optional>
#include <thread>

namespace surecover::cli {
namespace {

struct AnimateArgs {
  std::string dir;
  std::string output;  // empty: RUN_DIR/animation.mp4
  std::optional<int> fps;
  std::optional<double> duration;
  std::optional<int> width;
  int threads = 0;
  bool quiet = false;
};

int run_animate(const AnimateArgs& args) {
  try {
    const std::filesystem::path output =
        args.output.empty() ? std::filesystem::path(args.dir) / "animation.mp4" : std::filesystem::path(args.output);
    const render::AnimationFormat format = render::animation_format(output);
    render::AnimationOptions options;
    // Given values are checked as given (0 is not "the default" on the command line).
    if (args.fps && *args.fps <= 0) throw io::InputError("--fps: must be a positive number of frames per second, got " + std::to_string(*args.fps));
    if (args.duration && !(*args.duration > 0.0)) throw io::InputError("--duration: must be a positive number of seconds");
    if (args.width && *args.width <= 0) throw io::InputError("--width: must be a positive even number of pixels, got " + std::to_string(*args.width));
    if (args.threads < 0) throw io::InputError("--threads: must be >= 0 (0: all cores)");
    options.fps = args.fps.value_or(0);
    options.duration_s = args.duration.value_or(0.0);
    options.width_px = args.width.value_or(0);
    options.threads = args.threads > 0 ? args.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    try {
      render::resolved_options(options, format, 0);
    } catch (const std::invalid_argument& e) {
      throw io::InputError(std::string("--") + e.what());
    }
    const render::AnimationReport r = render::animate_run(args.dir, output, options);
    if (r.codec.rfind("H.264", 0) != 0 && format == render::AnimationFormat::kMp4)
      std::cerr << "surecover animate: warning: no H.264 encoder (libx264) in this libavcodec: wrote " << r.codec << "\n";
    if (!args.quiet)
      std::cout << "surecover animate: " << r.frames << " frames " << r.width << "x" << r.height << " at " << r.fps
                << " fps (" << r.duration_s << " s; " << r.steps << " steps, up to " << r.largest_block
                << " a frame), " << r.codec << ", " << (r.bytes + 1023) / 1024 << " KB in "
                << r.prepare_s + r.frames_s << " s -> " << r.file.string() << "\n";
    return kExitOk;
  } catch (const io::InputError& e) {
    std::cerr << "surecover animate: error: " << io::one_line(e.what()) << "\n";
    return kExitBadInput;
  }
}

}  // namespace

void add_animate_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<AnimateArgs>();
  CLI::App* cmd = app.add_subcommand("animate", "Play a saved plan back as a video: MP4 (H.264) or GIF");
  cmd->add_option("dir", args->dir, "Run folder holding plan.json (of `surecover plan`, or runs/<env>/theta_<v>/ of a batch)")
      ->required();
  cmd->add_option("-o,--output", args->output, "Output file, .mp4 or .gif (default RUN_DIR/animation.mp4)");
  cmd->add_option("--fps", args->fps, "Frames per second (default 25 for MP4, 10 for GIF)");
  cmd->add_option("--duration", args->duration,
                  "Clip length in seconds (default 0.25 s a step, 10 .. 60 s; long plans advance in blocks of steps)");
  cmd->add_option("--width", args->width, "Frame width in pixels, even (default 1280 for MP4, 720 for GIF)");
  cmd->add_option("--threads", args->threads, "Threads for the step regions (default: all cores)");
  cmd->add_flag("--quiet", args->quiet, "Print nothing on success");
  cmd->callback([args, &exit_code] { exit_code = run_animate(*args); });
}

}  // namespace surecover::cli
