// Purpose: temporary-then-rename writes with POSIX calls (fsync before rename).
#include "io/atomic_file.h"

#include "io/input_error.h"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace surecover::io {
namespace {

std::atomic<unsigned> temporary_counter{0};

// Writes `content` to a new temporary beside `path` and flushes it; returns the temporary's
// path. Throws InputError naming `path` (the temporary is removed).
std::filesystem::path stage(const std::filesystem::path& path, std::string_view content) {
  // Unique per process and call (two threads writing the same file never share a
  // temporary); O_EXCL never follows or truncates something that is already there.
  std::string tmp_name = ".";  // appended piecewise: GCC 12 warns falsely on "." + string
  tmp_name += path.filename().string();
  tmp_name += ".tmp.";
  tmp_name += std::to_string(::getpid());
  tmp_name += '.';
  tmp_name += std::to_string(temporary_counter.fetch_add(1));
  const std::filesystem::path tmp = path.parent_path() / tmp_name;
  int fd = -1;
  // errno is read first: close() and unlink() may change it.
  const auto fail = [&](const std::string& what) {
    const std::string reason = std::strerror(errno);
    if (fd >= 0) ::close(fd);
    ::unlink(tmp.c_str());
    throw InputError(path.string() + ": cannot " + what + ": " + reason);
  };
  fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) {
    const std::string reason = std::strerror(errno);
    throw InputError(path.string() + ": cannot write: " + reason);
  }
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("write");
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) fail("sync");
  const int closing = fd;
  fd = -1;
  if (::close(closing) != 0) fail("close");
  return tmp;
}

// Renames the staged temporary `tmp` over `path` (removing it on failure) and makes the
// rename durable.
void commit(const std::filesystem::path& tmp, const std::filesystem::path& path) {
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw InputError(path.string() + ": cannot rename into place: " + reason);
  }
  // Best effort: some file systems refuse to sync a directory.
  const std::filesystem::path dir = path.parent_path().empty() ? "." : path.parent_path();
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

}  // namespace

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  commit(stage(path, content), path);
}

void write_files_atomically(const std::vector<std::pair<std::filesystem::path, std::string>>& files) {
  std::vector<std::filesystem::path> staged;
  try {
    for (const auto& [path, content] : files) staged.push_back(stage(path, content));
  } catch (...) {
    for (const auto& tmp : staged) ::unlink(tmp.c_str());
    throw;
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    try {
      commit(staged[i], files[i].first);
    } catch (...) {
      for (std::size_t k = i + 1; k < staged.size(); ++k) ::unlink(staged[k].c_str());
      throw;
    }
  }
}

std::string read_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path.string() + ": cannot read: is a directory");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot read: " + (errno ? std::strerror(errno) : "cannot open"));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path.string() + ": cannot read: I/O error");
  return text.str();
}

}  // namespace surecover::io
