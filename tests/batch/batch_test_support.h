// Purpose: test helper for the batch tests: repository paths, running build/surecover as a
// subprocess (to completion, or in the background to be killed), and comparing result
// directories file by file.
#pragma once

#include "support/repo_path.h"

#include "io/temp_dir.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace surecover::testing {

struct Outcome {
  int exit_code = -1;  // -1: killed by a signal
  std::string out;
  std::string err;
};

inline std::size_t line_count(const std::string& s) {
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

// build/surecover started with `args`, stdout and stderr going to files.
class Child {
 public:
  Child(const std::vector<std::string>& args, const std::filesystem::path& out_file,
        const std::filesystem::path& err_file)
      : out_file_(out_file), err_file_(err_file) {
    std::vector<std::string> argv_text = {SURECOVER_BINARY};
    argv_text.insert(argv_text.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : argv_text) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int rc = ::posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) {
      pid_ = -1;
      ADD_FAILURE() << "posix_spawn " << SURECOVER_BINARY << " failed: " << rc;
    }
  }
  ~Child() {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      wait();
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  // True while the process runs (reaps it, keeping its status, once it has ended).
  bool running() {
    if (pid_ <= 0) return false;
    const pid_t r = ::waitpid(pid_, &status_, WNOHANG);
    if (r == pid_) {
      pid_ = -1;
      return false;
    }
    return r == 0;
  }

  void kill(int signal) {
    if (pid_ > 0) ::kill(pid_, signal);
  }

  // The process id while it runs (-1 once it has been reaped).
  pid_t pid() const { return pid_; }

  Outcome wait() {
    if (pid_ > 0) {
      while (::waitpid(pid_, &status_, 0) < 0 && errno == EINTR) {
      }
      pid_ = -1;
    }
    Outcome r;
    r.exit_code = WIFEXITED(status_) ? WEXITSTATUS(status_) : -1;
    r.out = slurp(out_file_);
    r.err = slurp(err_file_);
    return r;
  }

 private:
  pid_t pid_ = -1;
  int status_ = 0;
  std::filesystem::path out_file_, err_file_;
};

// Runs build/surecover with `args` to completion; stdout/stderr go through files in `scratch`.
inline Outcome run_surecover(const std::vector<std::string>& args, const std::filesystem::path& scratch) {
  const std::filesystem::path out = scratch / "stdout.txt";
  const std::filesystem::path err = scratch / "stderr.txt";
  Outcome r = Child(args, out, err).wait();
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

// Every regular file under `dir`, by path relative to it, with its content.
inline std::map<std::string, std::string> tree(const std::filesystem::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files[std::filesystem::relative(e.path(), dir).string()] = slurp(e.path());
  return files;
}

// Every entry (file or folder) under `dir`, relative to it.
inline std::vector<std::string> entries_below(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    names.push_back(std::filesystem::relative(e.path(), dir).string());
  std::sort(names.begin(), names.end());
  return names;
}

// `json_text` without its top-level "timings_s" object and, when present, its
// "peak_rss_mib" object (the measurements that change between identical runs; as written
// by nlohmann's dump with indentation: the key, its object up to the matching brace, and
// the comma before it). Fails the test when there is no "timings_s" object.
inline std::string without_object(const std::string& json_text, const std::string& name, bool required) {
  const std::string key = "\"" + name + "\": {";
  const std::size_t at = json_text.find(key);
  if (at == std::string::npos) {
    if (required) ADD_FAILURE() << "no \"" << name << "\" object";
    return json_text;
  }
  std::size_t end = json_text.find('}', at);
  if (end == std::string::npos) {
    ADD_FAILURE() << "unterminated \"" << name << "\" object";
    return json_text;
  }
  std::size_t begin = json_text.rfind(',', at);
  if (begin == std::string::npos) begin = at;
  return json_text.substr(0, begin) + json_text.substr(end + 1);
}

inline std::string without_timings(const std::string& json_text) {
  return without_object(without_object(json_text, "timings_s", true), "peak_rss_mib", false);
}

// stat() of a file: inode and modification time, to see whether it was rewritten.
struct FileStamp {
  ino_t inode = 0;
  long long mtime_ns = 0;
  bool operator==(const FileStamp&) const = default;
};

inline FileStamp stamp(const std::filesystem::path& p) {
  struct stat st {};
  if (::stat(p.c_str(), &st) != 0) return {};
  return {st.st_ino, static_cast<long long>(st.st_mtim.tv_sec) * 1000000000LL + st.st_mtim.tv_nsec};
}

// The run folders DIR/runs/<env>/<theta_...> (complete ones; temporaries start with '.').
inline std::vector<std::filesystem::path> run_folders(const std::filesystem::path& out) {
  std::vector<std::filesystem::path> dirs;
  std::error_code ec;
  if (!std::filesystem::is_directory(out / "runs", ec)) return dirs;
  for (const auto& env : std::filesystem::directory_iterator(out / "runs", ec)) {
    if (!env.is_directory()) continue;
    for (const auto& run : std::filesystem::directory_iterator(env.path(), ec))
      if (run.is_directory() && run.path().filename().string().rfind("theta_", 0) == 0) dirs.push_back(run.path());
  }
  std::sort(dirs.begin(), dirs.end());
  return dirs;
}

}  // namespace surecover::testing
