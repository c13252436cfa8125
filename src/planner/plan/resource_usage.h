// Purpose: the process's peak resident memory, read between planner phases (getrusage: a
// system call, no file I/O) so that a run reports where its memory peaks.
#pragma once

namespace surecover {

// Peak resident set size of the whole process so far, MiB (monotone: a phase's figure is the
// peak reached by the end of that phase, earlier phases and other threads included).
double peak_rss_mib();

}  // namespace surecover
