// Purpose: mallopt thresholds for a program whose peaks are large vectors.
#include "cli/allocator_tuning.h"

#include <cstdlib>
#include <cstring>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace surecover::cli {

void tune_allocator() {
#if defined(__GLIBC__)
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  if (tunables && std::strstr(tunables, "glibc.malloc.")) return;
  // Blocks below 256 MiB come from the heap instead of their own mapping, and up to 1 GiB
  // of free heap top is kept: the paper batch (docs/PERFORMANCE.md) planned 6 % faster,
  // with a third fewer page faults; one plan's peak memory grew by about 1 %.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
}

}  // namespace surecover::cli
