// Purpose: peak resident set size from getrusage.
#include "planner/plan/resource_usage.h"

#include <sys/resource.h>

namespace surecover {

double peak_rss_mib() {
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) != 0) return 0.0;
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

}  // namespace surecover
