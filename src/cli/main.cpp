// Purpose: the surecover command line: one subcommand per job.
#include "cli/exit_codes.h"
#include "cli/plan_command.h"

#include <CLI/CLI.hpp>

#include <iostream>

int main(int argc, char** argv) {
  CLI::App app{"surecover: guaranteed coverage plans for a blind, unreliable disk robot"};
  app.require_subcommand(1);
  int exit_code = surecover::cli::kExitOk;
  surecover::cli::add_plan_command(app, exit_code);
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
