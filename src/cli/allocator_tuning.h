// Purpose: the executable's heap policy. The planner allocates and frees vectors of
// hundreds of megabytes (a graph's edges, their route arcs) many times per run; glibc's
// default hands each back to the kernel, and every new one then costs a page fault per
// 4 KiB. A process-wide setting, so it belongs to the program, not to the library.
#pragma once

namespace surecover::cli {

// Keeps large freed blocks in the heap for reuse (glibc only; elsewhere nothing happens).
// Left alone when GLIBC_TUNABLES sets malloc options: the user's choice wins.
void tune_allocator();

}  // namespace surecover::cli
