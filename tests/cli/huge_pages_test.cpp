// Purpose: the planning commands re-execute themselves with glibc's huge-page tunable
// (src/cli/huge_pages.h): the rule, and the environment the running command really has.
#include "batch/batch_test_support.h"
#include "cli/huge_pages.h"
#include "io/temp_dir.h"

#include <gtest/gtest.h>

#include <elf.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace surecover::cli {
namespace {

using testing::Child;
using testing::slurp;

TEST(HugePageTunables, AddsTheTunableToWhatIsSetWhenAskedFor) {
  EXPECT_EQ(huge_page_tunables(nullptr, "1"), "glibc.malloc.hugetlb=1");
  EXPECT_EQ(huge_page_tunables("", "1"), "glibc.malloc.hugetlb=1");
  EXPECT_EQ(huge_page_tunables("glibc.malloc.check=3", "1"), "glibc.malloc.check=3:glibc.malloc.hugetlb=1");
}

TEST(HugePageTunables, LeavesTheProcessAsItIsUnlessAskedForOrWhenTheUserChose) {
  EXPECT_EQ(huge_page_tunables(nullptr, nullptr), std::nullopt);  // off by default
  EXPECT_EQ(huge_page_tunables("glibc.malloc.check=3", nullptr), std::nullopt);
  EXPECT_EQ(huge_page_tunables(nullptr, "0"), std::nullopt);
  EXPECT_EQ(huge_page_tunables(nullptr, ""), std::nullopt);
  EXPECT_EQ(huge_page_tunables(nullptr, "yes"), std::nullopt);
  EXPECT_EQ(huge_page_tunables("glibc.malloc.hugetlb=0", "1"), std::nullopt);
  EXPECT_EQ(huge_page_tunables("glibc.malloc.check=3:glibc.malloc.hugetlb=2", "1"), std::nullopt);
}

// Sets (or, with nullptr, unsets) an environment variable for one test.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value) ::setenv(name, value, 1);
    else ::unsetenv(name);
  }
  ~ScopedEnv() {
    if (old_) ::setenv(name_.c_str(), old_->c_str(), 1);
    else ::unsetenv(name_.c_str());
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  std::string name_;
  std::optional<std::string> old_;
};

struct Observed {
  std::optional<std::string> tunables;  // GLIBC_TUNABLES of the command while it reads its map
  std::string ccr;                      // its ccr.wkt
};

// Runs `surecover plan` on a map read from a FIFO. The command blocks opening it for
// reading: once this side's open succeeds, the command (after any re-execution) is waiting
// for the map, and /proc/PID/environ shows the environment it runs with.
Observed plan_through_fifo(const testing::TempDir& dir, const std::string& name) {
  Observed seen;
  const std::filesystem::path fifo = dir / (name + ".yaml");
  if (::mkfifo(fifo.c_str(), 0600) != 0) {
    ADD_FAILURE() << "mkfifo failed: " << errno;
    return seen;
  }
  Child child({"plan", fifo.string(), "--theta-max", "4", "--out", (dir / name).string()}, dir / (name + ".out"),
              dir / (name + ".err"));
  int fd = -1;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (fd < 0 && child.running() && std::chrono::steady_clock::now() < deadline) {
    fd = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);  // ENXIO until the command opens it
    if (fd < 0) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (fd < 0) {
    ADD_FAILURE() << "the command never opened its map: " << child.wait().err;
    return seen;
  }
  const std::string environ_text = slurp("/proc/" + std::to_string(child.pid()) + "/environ");
  for (std::size_t at = 0; at < environ_text.size();) {
    const std::size_t end = std::min(environ_text.find('\0', at), environ_text.size());
    const std::string entry = environ_text.substr(at, end - at);
    if (entry.rfind("GLIBC_TUNABLES=", 0) == 0) seen.tunables = entry.substr(15);
    at = end + 1;
  }
  const std::string map = slurp(testing::repo_path("maps/small/square.yaml"));
  EXPECT_EQ(::write(fd, map.data(), map.size()), static_cast<ssize_t>(map.size()));  // < PIPE_BUF: at once
  ::close(fd);
  const testing::Outcome r = child.wait();
  EXPECT_EQ(r.exit_code, 0) << r.err;
  seen.ccr = slurp(dir / name / "ccr.wkt");
  return seen;
}

TEST(HugePages, PlanRunsWithTheTunableOnlyWhenAskedForAndNotSetByTheUser) {
  if (!reexec_supported()) GTEST_SKIP() << "this build never re-executes (a sanitizer build, or not glibc on Linux)";
  testing::TempDir dir;
  Observed on, off, users;
  {
    const ScopedEnv tunables("GLIBC_TUNABLES", nullptr), setting("SURECOVER_HUGE_PAGES", "1");
    on = plan_through_fifo(dir, "on");
  }
  {
    const ScopedEnv tunables("GLIBC_TUNABLES", nullptr), setting("SURECOVER_HUGE_PAGES", nullptr);
    off = plan_through_fifo(dir, "off");
  }
  {
    const ScopedEnv tunables("GLIBC_TUNABLES", "glibc.malloc.hugetlb=0"), setting("SURECOVER_HUGE_PAGES", "1");
    users = plan_through_fifo(dir, "users");
  }
  EXPECT_EQ(on.tunables, std::optional<std::string>("glibc.malloc.hugetlb=1"));
  EXPECT_EQ(off.tunables, std::nullopt);
  EXPECT_EQ(users.tunables, std::optional<std::string>("glibc.malloc.hugetlb=0"));
  // The same plan either way.
  EXPECT_FALSE(on.ccr.empty());
  EXPECT_TRUE(on.ccr == off.ccr);
  EXPECT_TRUE(on.ccr == users.ccr);
}

// The dynamic loader build/surecover names (its PT_INTERP), or "" when it names none.
std::string interpreter_of(const std::string& binary) {
  std::ifstream in(binary, std::ios::binary);
  Elf64_Ehdr header{};
  if (!in.read(reinterpret_cast<char*>(&header), sizeof header) || std::memcmp(header.e_ident, ELFMAG, SELFMAG) != 0 ||
      header.e_ident[EI_CLASS] != ELFCLASS64)
    return "";
  for (int i = 0; i < header.e_phnum; ++i) {
    Elf64_Phdr ph{};
    in.seekg(static_cast<std::streamoff>(header.e_phoff + static_cast<std::uint64_t>(i) * header.e_phentsize));
    if (!in.read(reinterpret_cast<char*>(&ph), sizeof ph)) return "";
    if (ph.p_type != PT_INTERP) continue;
    std::string path(ph.p_filesz, '\0');
    in.seekg(static_cast<std::streamoff>(ph.p_offset));
    if (!in.read(path.data(), static_cast<std::streamsize>(path.size()))) return "";
    return path.c_str();  // without the terminating NUL
  }
  return "";
}

// Run through the dynamic loader (`ld.so surecover plan ...`), /proc/self/exe is the loader:
// re-executing that would run the loader on "plan". The command must plan as usual.
TEST(HugePages, PlanRunThroughTheDynamicLoaderStillPlans) {
  if (!reexec_supported()) GTEST_SKIP() << "this build never re-executes (a sanitizer build, or not glibc on Linux)";
  const std::string loader = interpreter_of(SURECOVER_BINARY);
  if (loader.empty()) GTEST_SKIP() << SURECOVER_BINARY << " names no dynamic loader";
  testing::TempDir dir;
  const ScopedEnv tunables("GLIBC_TUNABLES", nullptr), setting("SURECOVER_HUGE_PAGES", "1");
  const std::string command = loader + " " + SURECOVER_BINARY + " plan " + testing::repo_path("maps/small/square.yaml") +
                              " --theta-max 4 --out " + (dir / "out").string() + " > " + (dir / "log").string() + " 2>&1";
  const int status = std::system(command.c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << slurp(dir / "log");
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "out/ccr.wkt")) << slurp(dir / "log");
}

}  // namespace
}  // namespace surecover::cli
