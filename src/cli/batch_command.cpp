// Purpose: the batch and merge subcommands.
#include "cli/batch_command.h"

#include "batch/batch_runner.h"
#include "cli/batch_animations.h"
#include "cli/batch_figures.h"
#include "cli/exit_codes.h"
#include "cli/report_command.h"
#include "io/input_error.h"

#include <iostream>
#include <memory>
#include <thread>

namespace surecover::cli {
namespace {

struct BatchArgs {
  std::string config;
  std::string out;
  int jobs = 0;
  std::string shard;
  bool resume = false;
  bool quiet = false;
  bool validate = false;
  bool no_figures = false;
  bool no_animations = false;
  bool no_report = false;
  int validate_trials = 200;
  int validate_points = 1000;
};

void report(const char* what, const batch::BatchOutcome& o, const std::string& out) {
  std::cout << what << ": " << o.jobs << " jobs (" << o.ran << " ran, " << o.skipped
            << " up to date, " << o.failed << " failed) in " << o.wall_s << " s -> " << out << "\n";
}

// The figures of a finished (or merged) result directory. false, with one error line on
// stderr, when they cannot be drawn; the results stay as they are.
bool figures(const char* what, const std::filesystem::path& dir, const batch::FigureSettings& settings, bool quiet,
             int threads) {
  if (!settings.enabled) return true;
  try {
    const render::RenderReport r = draw_batch_figures(dir, settings, threads);
    if (!quiet)
      std::cout << what << ": " << r.files.size() << " figures in " << r.read_s + r.render_s << " s -> "
                << (dir / "figures").string() << "\n";
    return true;
  } catch (const std::exception& e) {  // io::InputError, or options that give no figure
    std::cerr << what << ": error: figures: " << io::one_line(e.what()) << "\n";
    return false;
  }
}

// The clips of output.animations, when it asks for them. false, with one error line on
// stderr, when one cannot be written; the results stay as they are.
bool animations(const char* what, const std::filesystem::path& dir, const batch::AnimationSettings& settings, bool quiet,
                int threads) {
  if (!settings.enabled) return true;
  try {
    const BatchAnimations a = write_batch_animations(dir, settings, threads);
    std::size_t bytes = 0, frames = 0;
    for (const render::AnimationReport& r : a.clips) bytes += r.bytes, frames += r.frames;
    if (!quiet)
      std::cout << what << ": " << a.clips.size() << " animations (" << settings.format << ", "
                << (a.clips.empty() ? std::string("-") : a.clips.front().codec) << ", " << frames << " frames, "
                << (bytes + 1023) / 1024 << " KB) in " << a.seconds << " s -> runs/<env>/theta_<v>/animation."
                << settings.format << "\n";
    for (const render::AnimationReport& r : a.clips)
      if (settings.format == "mp4" && r.codec.rfind("H.264", 0) != 0) {
        std::cerr << what << ": warning: no H.264 encoder (libx264) in this libavcodec: wrote " << r.codec << "\n";
        break;
      }
    return true;
  } catch (const std::exception& e) {  // io::InputError, or a library that fails
    std::cerr << what << ": error: animations: " << io::one_line(e.what()) << "\n";
    return false;
  }
}

int run_batch_command(const BatchArgs& args) {
  try {
    const batch::BatchConfig config = batch::read_batch_config(args.config);
    batch::BatchOptions options;
    if (!args.out.empty()) options.out = args.out;
    else if (config.output_dir) options.out = *config.output_dir;
    else throw io::InputError(args.config + ": output.dir: not set and no --out given");
    if (args.jobs < 0)
      throw io::InputError("--jobs: expected a number of threads >= 1 (or 0 for all cores), got " + std::to_string(args.jobs));
    options.jobs = args.jobs > 0 ? args.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    if (!args.shard.empty()) options.shard = batch::parse_shard(args.shard);
    options.resume = args.resume;
    if (args.validate) {
      if (args.validate_trials < 4) throw io::InputError("--validate-trials: must be >= 4");
      if (args.validate_points < 0) throw io::InputError("--validate-points: must be >= 0");
      batch::JobValidation request;
      request.trials = args.validate_trials;
      request.points = args.validate_points;
      options.validate = request;
    }
    options.progress = args.quiet ? batch::ProgressMode::kQuiet : batch::ProgressMode::kAuto;
    const batch::BatchOutcome outcome = batch::run_batch(config, options);
    if (!args.quiet) report("surecover batch", outcome, options.out.string());
    if (!args.quiet && outcome.violated > 0)
      std::cout << "surecover batch: " << outcome.violated << " runs violate their claims (see summary.csv)\n";
    // A shard holds part of the jobs: its figures would mislead; `merge` draws them.
    const bool drawn = options.shard || args.no_figures ||
                       figures("surecover batch", options.out, config.figures, args.quiet, options.jobs);
    // The clips of output.animations (before the report, which links them): none for a
    // shard either.
    const bool animated = options.shard || args.no_animations ||
                          animations("surecover batch", options.out, config.animations, args.quiet, options.jobs);
    // The report and OMPL log describe the whole config: not for a shard either.
    const bool reported = options.shard || args.no_report || write_reports("surecover batch", options.out, args.quiet, options.jobs, config.viewers);
    return outcome.failed > 0 || outcome.violated > 0 || !drawn || !animated || !reported ? kExitFailure : kExitOk;
  } catch (const io::InputError& e) {
    std::cerr << "surecover batch: error: " << io::one_line(e.what()) << "\n";
    return kExitBadInput;
  }
}

}  // namespace

void add_batch_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<BatchArgs>();
  CLI::App* cmd = app.add_subcommand("batch", "Plan every (environment, theta_max) job of a YAML config");
  cmd->add_option("config", args->config, "Batch config (configs/README.md)")->required();
  cmd->add_option("--out", args->out, "Result directory (default: the config's output.dir)");
  cmd->add_option("--jobs", args->jobs, "Worker threads (default: all cores); results do not depend on it");
  cmd->add_option("--shard", args->shard, "Run only the K-th of N shares of the jobs, K/N");
  cmd->add_flag("--resume", args->resume, "Keep finished runs whose map, parameters and tool version are unchanged");
  cmd->add_flag("--quiet", args->quiet, "No progress output");
  cmd->add_flag("--no-figures", args->no_figures, "Do not draw the figures of output.figures after planning");
  cmd->add_flag("--no-animations", args->no_animations, "Do not write the clips of output.animations after planning");
  cmd->add_flag("--no-report", args->no_report, "Do not write DIR/index.html, the step viewers and DIR/ompl.log after planning");
  cmd->add_flag("--validate", args->validate, "Run every plan in the independent simulator and add its findings to summary.csv");
  cmd->add_option("--validate-trials", args->validate_trials, "Simulated executions per run with --validate")->capture_default_str();
  cmd->add_option("--validate-points", args->validate_points, "Region points checked per run with --validate")->capture_default_str();
  cmd->callback([args, &exit_code] { exit_code = run_batch_command(*args); });
}

void add_merge_command(CLI::App& app, int& exit_code) {
  auto shards = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  auto no_figures = std::make_shared<bool>(false);
  auto no_animations = std::make_shared<bool>(false);
  auto no_report = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("merge", "Combine the result directories of shards into one");
  cmd->add_option("shards", *shards, "Shard result directories")->required();
  cmd->add_option("--out", *out, "Merged result directory")->required();
  cmd->add_flag("--no-figures", *no_figures, "Do not draw the figures of the config's output.figures");
  cmd->add_flag("--no-animations", *no_animations, "Do not write the clips of the config's output.animations");
  cmd->add_flag("--no-report", *no_report, "Do not write DIR/index.html, the step viewers and DIR/ompl.log");
  cmd->callback([shards, out, no_figures, no_animations, no_report, &exit_code] {
    try {
      std::vector<std::filesystem::path> dirs(shards->begin(), shards->end());
      const batch::BatchOutcome o = batch::merge_results(dirs, *out);
      report("surecover merge", o, *out);
      if (o.missing > 0)
        std::cerr << "surecover merge: warning: " << o.missing << " of " << o.jobs
                  << " jobs are in none of the shards (a shard not given, not run or not finished)\n";
      const int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
      const bool drawn = *no_figures || figures("surecover merge", *out, batch::figure_settings_of(*out), false, threads);
      const bool animated =
          *no_animations || animations("surecover merge", *out, batch::animation_settings_of(*out), false, threads);
      const bool reported =
          *no_report || write_reports("surecover merge", *out, false, threads, batch::viewers_setting_of(*out));
      exit_code = o.failed > 0 || o.missing > 0 || !drawn || !animated || !reported ? kExitFailure : kExitOk;
    } catch (const io::InputError& e) {
      std::cerr << "surecover merge: error: " << io::one_line(e.what()) << "\n";
      exit_code = kExitBadInput;
    }
  });
}

}  // namespace surecover::cli
