// Purpose: a diff as GitHub-flavoured markdown, sized for a CI job summary or a
// pull-request comment, and as plain text for the terminal.
#pragma once

#include "reports/run_diff.h"

#include <string>

namespace surecover::reports {

// Verdict, the table of changed runs (every run when few), runs on one side only, changed
// maps and parameters, and notes.
std::string diff_markdown(const DiffResult& diff);

// The same for a terminal: one line per finding, the verdict last.
std::string diff_text(const DiffResult& diff);

}  // namespace surecover::reports
