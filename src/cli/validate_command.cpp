// Purpose: the validate subcommand: every run of a result directory executed by the
// independent simulator; counts, worst cases, and exit 1 on any violation.
#include "cli/validate_command.h"

#include "cli/exit_codes.h"
#include "io/input_error.h"
#include "validate/run_validation.h"

#include <atomic>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

namespace surecover::cli {
namespace {

struct ValidateArgs {
  std::string dir;
  int trials = 200;
  int points = 1000;
  std::uint64_t seed = 1;
  int jobs = 0;
};

int run_validate(const ValidateArgs& args) {
  try {
    const sim::ValidationOptions options =
        validate::validation_options(args.trials, args.points, args.seed, "--trials", "--points");
    const std::vector<std::filesystem::path> runs = validate::find_runs(args.dir);
    std::vector<std::optional<validate::RunValidation>> results(runs.size());
    std::vector<std::string> errors(runs.size());
    std::atomic<std::size_t> next{0};
    const auto work = [&] {
      for (std::size_t i = next++; i < runs.size(); i = next++) {
        try {
          results[i] = validate::validate_run(runs[i], options);
        } catch (const io::InputError& e) {
          errors[i] = io::one_line(e.what());
        }
      }
    };
    const int jobs = args.jobs > 0 ? args.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    std::vector<std::thread> pool;
    for (int t = 1; t < std::min<int>(jobs, static_cast<int>(runs.size())); ++t) pool.emplace_back(work);
    work();
    for (auto& t : pool) t.join();

    long trials = 0, steps = 0, points = 0, violations = 0;
    int bad_runs = 0, unreadable = 0;
    for (std::size_t i = 0; i < runs.size(); ++i) {
      if (!results[i]) {
        std::cout << runs[i].string() << ": error: " << errors[i] << "\n";
        ++unreadable;
        continue;
      }
      const sim::ValidationReport& r = results[i]->report;
      trials += r.trials;
      steps += r.steps_simulated;
      points += r.points_checked;
      violations += r.violation_count;
      char line[256];
      std::snprintf(line, sizeof line, "%d trials, %d steps, %d points, %d violations (worst position error %.3g m, coverage margin %.3g m)",
                    r.trials, r.steps_simulated, r.points_checked, r.violation_count,
                    r.worst_position_error, -r.worst_coverage_gap);
      std::cout << runs[i].string() << ": " << line << "\n";
      if (r.violation_count > 0) {
        ++bad_runs;
        for (const auto& [kind, n] : r.violations_by_kind) std::cout << "  " << kind << ": " << n << "\n";
        for (std::size_t k = 0; k < std::min<std::size_t>(5, r.violations.size()); ++k) {
          const sim::Violation& v = r.violations[k];
          std::snprintf(line, sizeof line, "  worst: %s, trial %d, step %d, at (%.6f, %.6f), by %.3g m",
                        v.kind.c_str(), v.trial, v.step, v.where.x, v.where.y, v.amount);
          std::cout << line << "\n";
        }
      }
    }
    std::cout << "surecover validate: " << runs.size() << " runs, " << trials << " trials, " << steps
              << " steps, " << points << " points checked, " << violations << " violations in "
              << bad_runs << " runs" << (unreadable ? ", " + std::to_string(unreadable) + " unreadable" : "") << "\n";
    if (unreadable) return kExitBadInput;
    return violations > 0 ? kExitFailure : kExitOk;
  } catch (const io::InputError& e) {
    std::cerr << "surecover validate: error: " << io::one_line(e.what()) << "\n";
    return kExitBadInput;
  }
}

}  // namespace

void add_validate_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ValidateArgs>();
  CLI::App* cmd = app.add_subcommand("validate", "Execute saved plans in an independent simulator and check their claims");
  cmd->add_option("dir", args->dir, "A run folder (with plan.json) or a batch result directory")->required();
  cmd->add_option("--trials", args->trials, "Trials per run: +theta, -theta, alternating (2), then random-extreme and uniform")->capture_default_str();
  cmd->add_option("--points", args->points, "Points sampled in each certainly covered region")->capture_default_str();
  cmd->add_option("--seed", args->seed, "Seed of all sampling (deterministic)")->capture_default_str();
  cmd->add_option("--jobs", args->jobs, "Runs validated in parallel (default: all cores)");
  cmd->callback([args, &exit_code] { exit_code = run_validate(*args); });
}

}  // namespace surecover::cli
