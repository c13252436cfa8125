// Purpose: crash safety when the output cannot be written. A full disk is simulated without
// root tricks by a file-size limit (RLIMIT_FSIZE, with SIGXFSZ ignored, so write() fails
// with EFBIG exactly where a full disk fails with ENOSPC); a read-only directory by
// permission bits when not root (root ignores them; /proc cases are in the corpus). Each
// gives exit 2 with one line on stderr, and leaves earlier results byte for byte as they were
// and no temporaries.
#include "batch/batch_test_support.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <grp.h>
#include <pwd.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

namespace surecover {
namespace {

namespace fs = std::filesystem;
using testing::Child;
using testing::Outcome;
using testing::TempDir;

// Runs build/surecover with files limited to `max_file_bytes` (0: no limit). The limit and
// the ignored SIGXFSZ are set in this process only around the spawn, which copies both.
Outcome run_limited(const std::vector<std::string>& args, const TempDir& scratch, rlim_t max_file_bytes) {
  rlimit saved{};
  ::getrlimit(RLIMIT_FSIZE, &saved);
  struct sigaction ignore {}, saved_action {};
  ignore.sa_handler = SIG_IGN;
  if (max_file_bytes > 0) {
    rlimit limited = saved;
    limited.rlim_cur = max_file_bytes;
    ::sigaction(SIGXFSZ, &ignore, &saved_action);
    EXPECT_EQ(::setrlimit(RLIMIT_FSIZE, &limited), 0);
  }
  Child child(args, scratch / "stdout.txt", scratch / "stderr.txt");
  if (max_file_bytes > 0) {
    ::setrlimit(RLIMIT_FSIZE, &saved);
    ::sigaction(SIGXFSZ, &saved_action, nullptr);
  }
  return child.wait();
}

// Every file and folder below `dir` with its content ("<dir>" for folders).
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> all;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    all[fs::relative(e.path(), dir).string()] = e.is_directory() ? "<dir>" : testing::slurp(e.path());
  return all;
}

void expect_clean_failure(const Outcome& r, const std::string& what) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(testing::line_count(r.err), 1u) << "stderr: " << r.err;
  EXPECT_NE(r.err.find(what), std::string::npos) << "'" << what << "' not in: " << r.err;
  EXPECT_TRUE(r.out.empty()) << "stdout: " << r.out;
}

std::vector<std::string> plan_args(const fs::path& out, const std::string& theta) {
  return {"plan", testing::repo_path("maps/small/square.yaml"), "--theta-max", theta, "--threads", "1",
          "--out", out.string()};
}

// A disk that fills while plan.json and the other files are written: nothing of the new plan
// lands, the earlier plan stays whole (not a mix of old and new files).
TEST(OutputFailure, FullDiskKeepsTheEarlierPlanWhole) {
  const TempDir scratch;
  const fs::path out = scratch / "out";
  ASSERT_EQ(run_limited(plan_args(out, "1"), scratch, 0).exit_code, 0);
  const auto before = snapshot(out);
  // Room for every file of the new plan but its largest: the disk fills part way through.
  const fs::path probe = scratch / "probe";
  ASSERT_EQ(run_limited(plan_args(probe, "2"), scratch, 0).exit_code, 0);
  std::vector<std::size_t> sizes;
  for (const auto& [name, content] : snapshot(probe)) sizes.push_back(content.size());
  std::sort(sizes.begin(), sizes.end());
  ASSERT_EQ(sizes.size(), 4u);
  // Midway between the two largest (plan.json's timings make its size vary by a few bytes).
  const Outcome r = run_limited(plan_args(out, "2"), scratch, (sizes[2] + sizes[3]) / 2);
  expect_clean_failure(r, "File too large");
  EXPECT_EQ(snapshot(out), before);
}

TEST(OutputFailure, FullDiskLeavesNoNewOutputDirectory) {
  const TempDir scratch;
  const fs::path out = scratch / "new" / "out";
  const Outcome r = run_limited(plan_args(out, "1"), scratch, 100);
  expect_clean_failure(r, "File too large");
  EXPECT_FALSE(fs::exists(scratch / "new")) << "left " << out;
}

// The paper's planner: quick, and what is tested is how results are written.
fs::path write_config(const TempDir& dir) {
  return dir.write("sweep.yaml", "name: sweep\ngraph: paper\nroute: paper\ntheta_max_deg: [1.0, 2.0]\nenvironments:\n"
                                 "  - { name: square, map: " + testing::repo_path("maps/small/square.yaml") +
                                     " }\n  - { name: l_shape, map: " + testing::repo_path("maps/small/l_shape.yaml") + " }\n");
}

// A batch rerun (not --resume: every job runs again) on a full disk stops at the first run it
// cannot write, exit 2, and leaves the earlier result directory exactly as it was.
TEST(OutputFailure, FullDiskKeepsTheEarlierBatchResults) {
  const TempDir scratch;
  const fs::path config = write_config(scratch);
  const fs::path out = scratch / "results";
  const std::vector<std::string> args = {"batch", config.string(), "--out", out.string(), "--jobs", "1", "--quiet"};
  ASSERT_EQ(run_limited(args, scratch, 0).exit_code, 0);
  const auto before = snapshot(out);
  const Outcome r = run_limited(args, scratch, 4096);
  expect_clean_failure(r, "File too large");
  EXPECT_EQ(snapshot(out), before);
  // And the results are still good for --resume: nothing is planned again.
  const Outcome resumed = run_limited({"batch", config.string(), "--out", out.string(), "--jobs", "1", "--resume"},
                                      scratch, 0);
  EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("0 ran, 4 up to date"), std::string::npos) << resumed.out;
}

// A result directory that became read-only: exit 2 naming it, earlier results untouched.
// Runs build/surecover as the unprivileged user `nobody` (the test runs as root, which
// ignores permission bits): fork, drop group and user, exec. stdout and stderr go to files
// opened before the privileges are dropped.
Outcome run_as_nobody(const std::vector<std::string>& args, const TempDir& scratch) {
  const passwd* nobody = ::getpwnam("nobody");
  if (nobody == nullptr) {
    ADD_FAILURE() << "no user 'nobody'";
    return {};
  }
  const fs::path out_file = scratch / "stdout.txt", err_file = scratch / "stderr.txt";
  std::vector<std::string> argv_text = {SURECOVER_BINARY};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int out = ::open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out < 0 || err < 0 || ::dup2(out, STDOUT_FILENO) < 0 || ::dup2(err, STDERR_FILENO) < 0) ::_exit(120);
    if (::setgroups(0, nullptr) != 0 || ::setgid(nobody->pw_gid) != 0 || ::setuid(nobody->pw_uid) != 0) ::_exit(121);
    ::execv(argv[0], argv.data());
    ::_exit(122);
  }
  Outcome r;
  int status = 0;
  ::waitpid(pid, &status, 0);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = testing::slurp(out_file);
  r.err = testing::slurp(err_file);
  return r;
}

TEST(OutputFailure, ReadOnlyResultDirectoryKeepsTheEarlierResults) {
  const TempDir scratch;
  const fs::path config = write_config(scratch);
  const fs::path out = scratch / "results";
  const std::vector<std::string> args = {"batch", config.string(), "--out", out.string(), "--jobs", "1", "--quiet"};
  ASSERT_EQ(run_limited(args, scratch, 0).exit_code, 0);
  const auto before = snapshot(out);
  std::vector<fs::path> dirs = {out};
  for (const auto& e : fs::recursive_directory_iterator(out))
    if (e.is_directory()) dirs.push_back(e.path());
  const fs::perms write = fs::perms::owner_write | fs::perms::group_write | fs::perms::others_write;
  for (const fs::path& d : dirs) fs::permissions(d, write, fs::perm_options::remove);
  Outcome r;
  if (::geteuid() == 0) {
    // Root ignores permission bits: the batch runs as `nobody`, who may read the scratch
    // folder, the config and the maps, and execute the binary, but write nothing of `out`.
    fs::permissions(scratch.path(), fs::perms::others_read | fs::perms::others_exec, fs::perm_options::add);
    for (const auto& e : fs::recursive_directory_iterator(scratch.path()))
      fs::permissions(e.path(), e.is_directory() ? fs::perms::others_read | fs::perms::others_exec : fs::perms::others_read,
                      fs::perm_options::add);
    r = run_as_nobody(args, scratch);
  } else {
    r = run_limited(args, scratch, 0);
  }
  for (const fs::path& d : dirs) fs::permissions(d, fs::perms::owner_write, fs::perm_options::add);
  expect_clean_failure(r, out.string());
  EXPECT_EQ(snapshot(out), before);
}

}  // namespace
}  // namespace surecover
