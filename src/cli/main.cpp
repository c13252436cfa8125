// Purpose: the surecover command line: one subcommand per job.
#include "cli/exit_codes.h"
#include "cli/huge_pages.h"
#include "cli/animate_command.h"
#include "cli/batch_command.h"
#include "cli/import_command.h"
#include "cli/plan_command.h"
#include "cli/render_command.h"
#include "cli/report_command.h"
#include "cli/validate_command.h"
#include "cli/version_command.h"

#include <CLI/CLI.hpp>

#include <cstring>
#include <iostream>
#include <string>

int main(int argc, char** argv) {
  // The commands that plan, check or draw plans allocate large buffers: on huge pages when
  // SURECOVER_HUGE_PAGES=1 asks for them (huge_pages.h). The others start once, quickly.
  if (argc > 1)
    for (const char* heavy : {"plan", "batch", "validate", "report", "render", "animate", "import"})
      if (std::strcmp(argv[1], heavy) == 0) surecover::cli::reexec_with_huge_pages(argv);
  CLI::App app{"surecover: guaranteed coverage plans for a blind, unreliable disk robot"};
  app.require_subcommand(1);
  // Parse errors as one line on stderr, like every other bad input.
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return "surecover: error: " + std::string(e.what()) + " (run with --help for usage)\n";
  });
  int exit_code = surecover::cli::kExitOk;
  surecover::cli::add_plan_command(app, exit_code);
  surecover::cli::add_import_command(app, exit_code);
  surecover::cli::add_batch_command(app, exit_code);
  surecover::cli::add_merge_command(app, exit_code);
  surecover::cli::add_render_command(app, exit_code);
  surecover::cli::add_animate_command(app, exit_code);
  surecover::cli::add_validate_command(app, exit_code);
  surecover::cli::add_report_command(app, exit_code);
  surecover::cli::add_diff_command(app, exit_code);
  surecover::cli::add_version_command(app);
  // CLI11 reports an unknown first word only as "A subcommand is required": name it.
  if (argc > 1 && argv[1][0] != '-') {
    std::string known;
    bool found = false;
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
      known += (known.empty() ? "" : ", ") + sub->get_name();
      found = found || sub->check_name(argv[1]);
    }
    if (!found) {
      std::cerr << "surecover: error: unknown command '" << argv[1] << "' (expected " << known
                << "; run with --help for usage)\n";
      return surecover::cli::kExitBadInput;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? surecover::cli::kExitOk : surecover::cli::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "surecover: internal error: " << e.what() << "\n";
    return surecover::cli::kExitInternal;
  }
  return exit_code;
}
