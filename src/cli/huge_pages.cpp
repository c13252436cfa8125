// Purpose: re-executing the planning commands with glibc's huge-page tunable (huge_pages.h).
#include "cli/huge_pages.h"

#include <cstdlib>
#include <cstring>

#if defined(__linux__) && defined(__GLIBC__)
#include <sys/auxv.h>
#include <unistd.h>

#include <climits>
#endif

// Sanitizers bring their own allocator (GCC defines __SANITIZE_*, clang __has_feature).
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define SURECOVER_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define SURECOVER_SANITIZED 1
#endif
#endif

#if defined(__linux__) && defined(__GLIBC__) && !defined(SURECOVER_SANITIZED)
#define SURECOVER_REEXEC 1
#endif

namespace surecover::cli {

std::optional<std::string> huge_page_tunables(const char* current_tunables, const char* setting) {
  if (setting == nullptr || std::strcmp(setting, "1") != 0) return std::nullopt;  // opt-in
  const std::string current = current_tunables != nullptr ? current_tunables : "";
  if (current.find("glibc.malloc.hugetlb") != std::string::npos) return std::nullopt;  // the user's choice
  return current.empty() ? "glibc.malloc.hugetlb=1" : current + ":glibc.malloc.hugetlb=1";
}

bool reexec_supported() {
#ifdef SURECOVER_REEXEC
  return true;
#else
  return false;
#endif
}

void reexec_with_huge_pages(char** argv) {
#ifdef SURECOVER_REEXEC
  // Run as `ld.so surecover ...` (the loader is the executable: no interpreter, AT_BASE 0)
  // /proc/self/exe is the loader itself; statically linked, there is nothing to gain.
  if (::getauxval(AT_BASE) == 0) return;
  // The file, not the magic link: under valgrind or qemu-user, which report the program's
  // own path here, the exec then runs the program and not the emulator's binary.
  char path[PATH_MAX];
  const ssize_t length = ::readlink("/proc/self/exe", path, sizeof path - 1);
  if (length <= 0) return;
  path[length] = '\0';
  const char* before = std::getenv("GLIBC_TUNABLES");
  const std::optional<std::string> saved = before != nullptr ? std::optional<std::string>(before) : std::nullopt;
  const std::optional<std::string> tunables = huge_page_tunables(before, std::getenv("SURECOVER_HUGE_PAGES"));
  if (!tunables || ::setenv("GLIBC_TUNABLES", tunables->c_str(), 1) != 0) return;
  ::execv(path, argv);
  // The exec failed (the file was replaced meanwhile, or is gone): go on as we are, with
  // the environment as it was.
  if (saved) ::setenv("GLIBC_TUNABLES", saved->c_str(), 1);
  else ::unsetenv("GLIBC_TUNABLES");
#else
  (void)argv;
#endif
}

}  // namespace surecover::cli
