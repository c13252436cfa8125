// Purpose: the planning commands' large allocations on transparent huge pages, when asked
// for (SURECOVER_HUGE_PAGES=1). glibc's malloc (2.35 and later) asks the kernel to back its
// heaps and large blocks with 2 MiB pages when the tunable glibc.malloc.hugetlb=1 is set,
// and reads tunables only when a process starts: so the command re-executes itself once
// with the tunable added. The plans are the same; the page faults of large, short-lived
// buffers get fewer but each costs a 2 MiB page, which is faster on some machines and
// slower on others (docs/PERFORMANCE.md: off by default since 2026-12-24).
#pragma once

#include <optional>
#include <string>

namespace surecover::cli {

// The GLIBC_TUNABLES value to re-execute with, given the current one (nullptr: unset) and
// SURECOVER_HUGE_PAGES (nullptr: unset; only "1" turns huge pages on); nullopt when the
// process should run as it is: not asked for, or the user set glibc.malloc.hugetlb already.
std::optional<std::string> huge_page_tunables(const char* current_tunables, const char* setting);

// Re-executes this process (the file /proc/self/exe names, the same arguments) with
// huge_page_tunables' value in GLIBC_TUNABLES. Returns when it does not: nothing to change,
// a sanitizer build (its allocator is not glibc's), not Linux with glibc, the dynamic loader
// run as the program (`ld.so surecover ...`), or the exec failed.
void reexec_with_huge_pages(char** argv);

// False where reexec_with_huge_pages never re-executes (those builds).
bool reexec_supported();

}  // namespace surecover::cli
