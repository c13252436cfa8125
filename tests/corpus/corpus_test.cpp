// Purpose: every file of the bad-input corpus (tests/corpus/bad/) run through build/surecover
// with the command its README row names (plan for maps, batch for configs, diff for result
// tables): the documented
// non-zero exit status, exactly one line on stderr naming the file (or the corpus file it
// reads, or the output path; and the file's line where the row gives one) and holding the row's message fragment, nothing on stdout, no crash (no
// signal, no internal error 3, no hang) and no output left behind. The README's table is
// the list of cases: a row added there is a test.
#include "batch/batch_test_support.h"

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace surecover {
namespace {

namespace fs = std::filesystem;
using testing::Child;
using testing::Outcome;
using testing::TempDir;

const fs::path kCorpus = fs::path(SURECOVER_SOURCE_DIR) / "tests" / "corpus" / "bad";
constexpr auto kTimeout = std::chrono::seconds(300);

// One row of the README's table:
// | `file` | command | extra arguments | exit | line | `message fragment` | notes |
struct Case {
  std::string file;
  std::string command;  // plan, batch, diff, or "-" for a data file another case reads
  std::string extra;    // "-", "no --out", or arguments with {file} and {out} placeholders
  int exit_code = 2;
  int line = 0;         // 0: the message has no line number
  std::string message;
  std::string notes;
};

// Test names and failure messages show the file, not the struct's bytes.
void PrintTo(const Case& c, std::ostream* os) { *os << c.file; }

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(' ');
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(' ') - b + 1);
}

// Text between the first and last backtick, or the cell as is.
std::string unquote(const std::string& cell) {
  const auto b = cell.find('`');
  const auto e = cell.rfind('`');
  if (b == std::string::npos || e == b) return cell;
  return cell.substr(b + 1, e - b - 1);
}

std::vector<std::string> split_row(const std::string& row) {
  // Cells are separated by '|' outside backticks (a fragment may hold a '|').
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false;
  for (std::size_t i = 1; i < row.size(); ++i) {
    const char c = row[i];
    if (c == '`') quoted = !quoted;
    if (c == '|' && !quoted) {
      cells.push_back(trim(cell));
      cell.clear();
    } else {
      cell += c;
    }
  }
  return cells;
}

std::vector<Case> read_cases() {
  std::ifstream in(kCorpus / "README.md");
  std::vector<Case> cases;
  std::string row;
  while (std::getline(in, row)) {
    if (row.rfind("| `", 0) != 0) continue;  // header, separator and prose
    const std::vector<std::string> cells = split_row(row);
    if (cells.size() < 7) {
      ADD_FAILURE() << "README row with " << cells.size() << " cells: " << row;
      continue;
    }
    Case c;
    c.file = unquote(cells[0]);
    c.command = cells[1];
    c.extra = unquote(cells[2]);
    c.exit_code = cells[3] == "-" ? 0 : std::stoi(cells[3]);
    c.line = cells[4] == "-" ? 0 : std::stoi(cells[4]);
    c.message = unquote(cells[5]);
    c.notes = cells[6];
    cases.push_back(c);
  }
  return cases;
}

std::vector<Case> runnable_cases() {
  std::vector<Case> out;
  for (const Case& c : read_cases())
    if (c.command != "-") out.push_back(c);
  return out;
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// Every regular file below `dir` (none when it does not exist).
std::vector<std::string> files_below(const fs::path& dir) {
  std::vector<std::string> files;
  std::error_code ec;
  if (!fs::exists(dir, ec)) return files;
  for (const auto& e : fs::recursive_directory_iterator(dir, ec))
    if (e.is_regular_file()) files.push_back(fs::relative(e.path(), dir).string());
  return files;
}

// Runs build/surecover to its end, killing it after kTimeout (then exit_code is -1 and the
// test fails as a hang).
Outcome run_bounded(const std::vector<std::string>& args, const TempDir& scratch, bool& timed_out) {
  Child child(args, scratch / "stdout.txt", scratch / "stderr.txt");
  const auto deadline = std::chrono::steady_clock::now() + kTimeout;
  timed_out = false;
  while (child.running()) {
    if (std::chrono::steady_clock::now() > deadline) {
      timed_out = true;
      child.kill(SIGKILL);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return child.wait();
}

class Corpus : public ::testing::TestWithParam<Case> {};

TEST_P(Corpus, FailsCleanlyWithOneLocatedLine) {
  const Case& c = GetParam();
  if (c.notes.find("importer pending") != std::string::npos)
    GTEST_SKIP() << c.file << ": importer pending (ROS map_server and Moving AI maps are not read by "
                 << "`surecover plan` yet; remove the README mark when they are): " << c.notes;
  const TempDir scratch;
  const fs::path file = kCorpus / c.file;
  ASSERT_TRUE(fs::is_regular_file(file)) << file;
  const std::string before = testing::slurp(file);
  const fs::path out = scratch / "out";  // does not exist yet

  std::vector<std::string> args = {c.command, file.string()};
  bool own_out = c.extra.find("--out") == std::string::npos && c.extra != "no --out";
  if (c.command == "plan") {
    args.insert(args.end(), {"--theta-max", "1", "--threads", "1"});
  } else if (c.command == "diff") {
    args.push_back(file.string());  // the same bare summary.csv on both sides; no output
    own_out = false;
  } else {
    ASSERT_EQ(c.command, "batch") << "unknown command in the README row of " << c.file;
    args.insert(args.end(), {"--jobs", "1", "--quiet"});
  }
  if (own_out) args.insert(args.end(), {"--out", out.string()});
  std::string named_out;  // an output path given by the row: the message may name it instead
  if (c.extra != "-" && c.extra != "no --out") {
    for (const std::string& w : words(c.extra)) {
      args.push_back(replace_all(replace_all(w, "{file}", file.string()), "{out}", out.string()));
      if (args[args.size() - 2] == "--out") named_out = args.back();
    }
  }

  bool timed_out = false;
  const Outcome r = run_bounded(args, scratch, timed_out);
  ASSERT_FALSE(timed_out) << c.file << ": still running after " << kTimeout.count() << " s";
  ASSERT_NE(r.exit_code, -1) << c.file << ": killed by a signal (crash); stderr: " << r.err;
  EXPECT_NE(r.exit_code, 3) << c.file << ": internal error: " << r.err;
  EXPECT_EQ(r.exit_code, c.exit_code) << c.file << ": stderr: " << r.err;
  EXPECT_EQ(testing::line_count(r.err), 1u) << c.file << ": stderr: " << r.err;
  EXPECT_TRUE(!r.err.empty() && r.err.back() == '\n') << r.err;
  // The case's file, or a file of the corpus it reads (a ROS map's image), or the output path.
  const bool names_file = r.err.find((kCorpus / "").string()) != std::string::npos;
  const bool names_out = !named_out.empty() && r.err.find(named_out) != std::string::npos;
  EXPECT_TRUE(names_file || names_out) << "neither a file of " << kCorpus << " nor the output path named in: " << r.err;
  if (c.line > 0) {
    EXPECT_NE(r.err.find(file.string() + ":" + std::to_string(c.line) + ":"), std::string::npos)
        << "line " << c.line << " not named in: " << r.err;
  }
  EXPECT_NE(r.err.find(c.message), std::string::npos) << "'" << c.message << "' not in: " << r.err;
  EXPECT_TRUE(r.out.empty()) << "stdout: " << r.out;
  // No partial output: the output directory is absent or holds no file; the input unchanged.
  EXPECT_EQ(files_below(out), std::vector<std::string>{}) << c.file << ": left files in " << out;
  EXPECT_TRUE(fs::is_regular_file(file)) << file;
  EXPECT_EQ(testing::slurp(file), before) << file << " was changed";
}

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  std::string name;
  for (const char ch : info.param.file) name += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Bad, Corpus, ::testing::ValuesIn(runnable_cases()), case_name);

// The README indexes every file of the folder once, and every file it names exists.
TEST(CorpusIndex, ReadmeListsEveryFileOnce) {
  std::multiset<std::string> listed;
  std::size_t runnable = 0;
  for (const Case& c : read_cases()) {
    listed.insert(c.file);
    if (c.command != "-") ++runnable;
    EXPECT_TRUE(c.command == "-" || c.exit_code != 0) << c.file << ": a bad input must exit non-zero";
  }
  std::set<std::string> present;
  for (const auto& e : fs::directory_iterator(kCorpus))
    if (e.is_regular_file() && e.path().filename() != "README.md") present.insert(e.path().filename().string());
  for (const std::string& f : present) EXPECT_EQ(listed.count(f), 1u) << f << " is not listed once in README.md";
  for (const std::string& f : listed) EXPECT_TRUE(present.count(f)) << f << " is listed but missing";
  EXPECT_GE(runnable, 40u);
}

}  // namespace
}  // namespace surecover
