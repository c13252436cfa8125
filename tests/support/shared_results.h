// Purpose: a batch result folder in the build tree shared by test processes. CTest runs each
// test in its own process, several at once, and many of them read the same smoke batch.
// Contract: the folder is (re)written only while a process holds its exclusive lock and only
// when it is stale, so once one process has brought it up to date nobody writes it again and
// the others may read or copy it without a lock. (A batch run on an up-to-date folder still
// rewrites its manifest and probes it with a ".writable" file: a recursive copy running
// beside it failed on the file that vanished, so a fresh folder must not be touched at all.)
#pragma once

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace surecover::testing {

// Brings `out` up to date: unless its stamp ("<out>.stamp", beside it, written only after a
// successful `write_results`) is newer than every file of `inputs` (folders are walked),
// runs `write_results`, which must throw on failure. Safe to call from many processes.
inline void refresh_shared_results(const std::filesystem::path& out, const std::vector<std::filesystem::path>& inputs,
                                   const std::function<void()>& write_results) {
  namespace fs = std::filesystem;
  fs::create_directories(out.parent_path());
  const std::string lock_file = out.string() + ".lock";
  const int fd = ::open(lock_file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0 || ::flock(fd, LOCK_EX) != 0) {
    if (fd >= 0) ::close(fd);
    throw std::runtime_error("cannot lock " + lock_file);
  }
  const fs::path stamp = out.string() + ".stamp";
  try {
    std::error_code ec;
    const auto written = fs::last_write_time(stamp, ec);
    bool fresh = !ec;
    for (const fs::path& input : inputs) {
      if (!fresh) break;
      if (fs::is_directory(input)) {
        for (const auto& e : fs::recursive_directory_iterator(input)) fresh = fresh && e.last_write_time() < written;
      } else {
        fresh = fs::last_write_time(input) < written;
      }
    }
    if (!fresh) {
      fs::remove(stamp, ec);  // a failed or interrupted run leaves the folder stale
      write_results();
      std::ofstream(stamp) << "written by the tests after a successful batch\n";
    }
  } catch (...) {
    ::close(fd);
    throw;
  }
  ::close(fd);  // releases the lock
}

}  // namespace surecover::testing
