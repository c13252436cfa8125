// Purpose: atomic_file: whole-file replacement, failures that name the path and leave no
// temporary behind, sets of files replaced whole or not at all, concurrent writers never
// mix their contents.
#include "io/atomic_file.h"
#include "io/input_error.h"
#include "io/temp_dir.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <thread>
#include <vector>

namespace surecover {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

// The message of the io::InputError `f` must throw.
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const io::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected io::InputError";
  return "";
}

TEST(AtomicFile, WriteThenReadBack) {
  TempDir dir;
  const std::string content = std::string("line 1\nline 2\n") + std::string(3, '\0') + "\xff end";
  io::write_file_atomically(dir / "a.txt", content);
  EXPECT_EQ(io::read_file(dir / "a.txt"), content);
  EXPECT_EQ(testing::slurp(dir / "a.txt"), content);
  io::write_file_atomically(dir / "empty.txt", "");
  EXPECT_TRUE(fs::exists(dir / "empty.txt"));
  EXPECT_EQ(io::read_file(dir / "empty.txt"), "");
  const std::string big(3 << 20, 'b');
  io::write_file_atomically(dir / "big.bin", big);
  EXPECT_EQ(io::read_file(dir / "big.bin"), big);
  EXPECT_EQ(dir.entries(), (std::set<std::string>{"a.txt", "empty.txt", "big.bin"}));
}

TEST(AtomicFile, ExistingFileIsReplacedWhole) {
  TempDir dir;
  io::write_file_atomically(dir / "f.json", std::string(10000, 'x'));
  io::write_file_atomically(dir / "f.json", "short");
  EXPECT_EQ(io::read_file(dir / "f.json"), "short");
  EXPECT_EQ(dir.entries(), std::set<std::string>{"f.json"});
  // A hard link to the old file keeps the old content: the file is replaced, not rewritten.
  fs::create_hard_link(dir / "f.json", dir / "old.json");
  io::write_file_atomically(dir / "f.json", "new");
  EXPECT_EQ(io::read_file(dir / "f.json"), "new");
  EXPECT_EQ(io::read_file(dir / "old.json"), "short");
}

TEST(AtomicFile, RelativePathWritesInTheCurrentDirectory) {
  TempDir dir;
  const fs::path before = fs::current_path();
  fs::current_path(dir.path());
  EXPECT_NO_THROW(io::write_file_atomically("rel.txt", "r"));
  fs::current_path(before);
  EXPECT_EQ(io::read_file(dir / "rel.txt"), "r");
  EXPECT_EQ(dir.entries(), std::set<std::string>{"rel.txt"});
}

TEST(AtomicFile, MissingDirectoryThrowsNamingThePath) {
  TempDir dir;
  const fs::path target = dir / "no/such/dir/x.json";
  const std::string message = error_of([&] { io::write_file_atomically(target, "x"); });
  EXPECT_EQ(message.rfind(target.string() + ": cannot write: ", 0), 0u) << message;
  EXPECT_NE(message.find("No such file or directory"), std::string::npos) << message;
  EXPECT_TRUE(dir.entries().empty());
}

TEST(AtomicFile, PathUnderARegularFileThrowsAndLeavesNothing) {
  // Tests may run as root, for whom chmod-read-only directories are writable: a path below
  // a regular file fails for everyone.
  TempDir dir;
  const fs::path file = dir.write("somefile", "keep");
  const fs::path target = file / "x.json";
  const std::string message = error_of([&] { io::write_file_atomically(target, "x"); });
  EXPECT_EQ(message.rfind(target.string() + ": ", 0), 0u) << message;
  EXPECT_NE(message.find("Not a directory"), std::string::npos) << message;
  EXPECT_EQ(dir.entries(), std::set<std::string>{"somefile"});
  EXPECT_EQ(testing::slurp(file), "keep");
}

TEST(AtomicFile, ProcThrowsNamingThePath) {
  const fs::path target = "/proc/surecover_test_cannot_exist.json";
  const std::string message = error_of([&] { io::write_file_atomically(target, "x"); });
  EXPECT_EQ(message.rfind(target.string() + ": ", 0), 0u) << message;
  EXPECT_FALSE(fs::exists(target));
}

TEST(AtomicFile, FailedRenameRemovesTheTemporary) {
  // The temporary can be created beside the target but not renamed over it (a directory).
  TempDir dir;
  fs::create_directory(dir / "target");
  const std::string message = error_of([&] { io::write_file_atomically(dir / "target", "x"); });
  EXPECT_EQ(message.rfind((dir / "target").string() + ": cannot rename into place: ", 0), 0u) << message;
  EXPECT_EQ(dir.entries(), std::set<std::string>{"target"});
  EXPECT_TRUE(fs::is_directory(dir / "target"));
}

// write_files_atomically: when one file of the set cannot be written, none is replaced and no
// temporary is left (an earlier plan stays whole when the disk fills).
TEST(AtomicFile, SetOfFilesIsReplacedWholeOrNotAtAll) {
  TempDir dir;
  dir.write("a.txt", "old a");
  dir.write("b.txt", "old b");
  const std::string message = error_of([&] {
    io::write_files_atomically({{dir / "a.txt", "new a"}, {dir / "b.txt", "new b"}, {dir / "missing" / "c.txt", "c"}});
  });
  EXPECT_EQ(message.rfind((dir / "missing" / "c.txt").string() + ": cannot write: ", 0), 0u) << message;
  EXPECT_EQ(dir.entries(), (std::set<std::string>{"a.txt", "b.txt"}));
  EXPECT_EQ(testing::slurp(dir / "a.txt"), "old a");
  EXPECT_EQ(testing::slurp(dir / "b.txt"), "old b");
  io::write_files_atomically({{dir / "a.txt", "new a"}, {dir / "b.txt", "new b"}});
  EXPECT_EQ(testing::slurp(dir / "a.txt"), "new a");
  EXPECT_EQ(testing::slurp(dir / "b.txt"), "new b");
  EXPECT_EQ(dir.entries(), (std::set<std::string>{"a.txt", "b.txt"}));
}

TEST(AtomicFile, ConcurrentWritersNeverMixContents) {
  TempDir dir;
  const fs::path target = dir / "shared.txt";
  constexpr int kThreads = 4;
  constexpr int kWrites = 40;
  std::vector<std::string> contents;
  for (int t = 0; t < kThreads; ++t) contents.push_back(std::string(200000 + 1000 * t, static_cast<char>('a' + t)));
  std::vector<std::thread> threads;
  std::vector<int> failures(kThreads, 0);
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      for (int i = 0; i < kWrites; ++i) {
        try {
          io::write_file_atomically(target, contents[static_cast<std::size_t>(t)]);
        } catch (const io::InputError&) {
          ++failures[static_cast<std::size_t>(t)];
        }
      }
    });
  for (std::thread& th : threads) th.join();
  for (int t = 0; t < kThreads; ++t) EXPECT_EQ(failures[static_cast<std::size_t>(t)], 0) << "thread " << t;
  const std::string final_content = io::read_file(target);
  EXPECT_NE(std::find(contents.begin(), contents.end(), final_content), contents.end())
      << "mixed content of size " << final_content.size();
  EXPECT_EQ(dir.entries(), std::set<std::string>{"shared.txt"});
}

TEST(AtomicFile, ReadFileErrorsNameThePath) {
  TempDir dir;
  std::string message = error_of([&] { io::read_file(dir / "missing.txt"); });
  EXPECT_EQ(message, (dir / "missing.txt").string() + ": cannot read: No such file or directory");
  message = error_of([&] { io::read_file(dir.path()); });
  EXPECT_EQ(message, dir.path().string() + ": cannot read: is a directory");
  const fs::path file = dir.write("f", "x");
  message = error_of([&] { io::read_file(file / "g"); });
  EXPECT_EQ(message, (file / "g").string() + ": cannot read: Not a directory");
}

}  // namespace
}  // namespace surecover
