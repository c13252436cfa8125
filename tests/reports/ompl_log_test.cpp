// Purpose: DIR/ompl.log follows OMPL's benchmark log format (the EBNF of OMPL's benchmark
// documentation, as ompl_benchmark_statistics.py reads it): every count line matches the
// lines that follow, every run has one "value; " per property, and the values are the
// batch's.
#include "reports/csv_table.h"
#include "reports/ompl_log.h"
#include "reports/reports_test_support.h"

#include <gtest/gtest.h>

#include <map>
#include <sstream>

namespace surecover::testing {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

// "N suffix" -> N, failing the test when the line does not end with the suffix.
int count(const std::string& line, const std::string& suffix) {
  EXPECT_TRUE(line.size() > suffix.size() && line.compare(line.size() - suffix.size(), suffix.size(), suffix) == 0)
      << "'" << line << "' does not end with '" << suffix << "'";
  return std::stoi(line);
}

std::vector<std::string> split_runs(const std::string& line) {
  std::vector<std::string> values;
  std::size_t at = 0;
  for (std::size_t next; (next = line.find("; ", at)) != std::string::npos; at = next + 2) values.push_back(line.substr(at, next - at));
  EXPECT_EQ(at, line.size()) << "run line does not end with '; ': " << line;
  return values;
}

TEST(OmplLog, FieldCountsFollowTheBenchmarkLogFormat) {
  const auto dir = smoke_results();
  const std::vector<std::string> l = lines_of(slurp(dir / "ompl.log"));
  const auto csv = reports::parse_csv(slurp(dir / "summary.csv"), "summary.csv");
  std::size_t i = 0;
  ASSERT_GT(l.size(), 20u);
  // Preamble: version, experiment, experiment properties, host, date, setup, seed, limits,
  // runs per planner, total time, enums, planner count.
  EXPECT_EQ(l[i++].rfind("surecover version ", 0), 0u);
  EXPECT_EQ(l[i++], "Experiment smoke");
  const int props = count(l[i++], " experiment properties");
  EXPECT_EQ(props, 4);
  for (int p = 0; p < props; ++p, ++i) {
    const std::size_t eq = l[i].find(" = ");
    ASSERT_NE(eq, std::string::npos) << l[i];
    const std::string type = l[i].substr(l[i].rfind(' ', eq - 1) + 1, eq - l[i].rfind(' ', eq - 1) - 1);
    EXPECT_TRUE(type == "INTEGER" || type == "REAL") << l[i];
    EXPECT_NO_THROW(std::stod(l[i].substr(eq + 3))) << l[i];
  }
  EXPECT_EQ(l[i++].rfind("Running on ", 0), 0u);
  EXPECT_EQ(l[i++].rfind("Starting at ", 0), 0u);
  EXPECT_EQ(l[i++], "<<<|");
  while (i < l.size() && l[i].rfind("|>>>", 0) != 0) ++i;
  ASSERT_LT(i, l.size());
  ++i;
  EXPECT_EQ(count(l[i++], " is the random seed"), 0);
  count(l[i++], " seconds per run");
  count(l[i++], " MB per run");
  EXPECT_EQ(count(l[i++], " runs per planner"), 1);
  EXPECT_GT(std::stod(l[i]), 0.0);
  count(l[i++], " seconds spent to collect the data");
  EXPECT_EQ(count(l[i++], " enum type"), 0);
  const int planners = count(l[i++], " planners");
  EXPECT_EQ(planners, static_cast<int>(csv.size()) - 1);

  std::map<std::string, std::string> ratio_of;  // planner -> coverage ratio property
  for (int p = 0; p < planners; ++p) {
    const std::string name = l[i++];
    EXPECT_EQ(name.find(' '), std::string::npos) << name;
    const int common = count(l[i++], " common properties");
    EXPECT_GE(common, 3);
    for (int c = 0; c < common; ++c, ++i) EXPECT_NE(l[i].find(" = "), std::string::npos) << l[i];
    const int properties = count(l[i++], " properties for each run");
    EXPECT_EQ(properties, static_cast<int>(reports::ompl_run_properties().size()));
    std::vector<std::string> names;
    for (int q = 0; q < properties; ++q, ++i) {
      const std::string type = l[i].substr(l[i].rfind(' ') + 1);
      EXPECT_TRUE(type == "BOOLEAN" || type == "INTEGER" || type == "REAL") << l[i];
      names.push_back(l[i]);
    }
    EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));  // as OMPL writes them
    const int runs = count(l[i++], " runs");
    EXPECT_EQ(runs, 1);
    for (int r = 0; r < runs; ++r, ++i) {
      const std::vector<std::string> values = split_runs(l[i]);
      ASSERT_EQ(values.size(), static_cast<std::size_t>(properties)) << l[i];
      for (std::size_t q = 0; q < values.size(); ++q) {
        if (names[q] == "coverage ratio REAL") ratio_of[name] = values[q];
        if (!values[q].empty()) {
          EXPECT_NO_THROW(std::stod(values[q])) << names[q] << ": " << values[q];
        }
      }
    }
    EXPECT_EQ(l[i++], ".");
  }
  EXPECT_EQ(i, l.size());
  // The coverage ratios are summary.csv's.
  for (std::size_t r = 1; r < csv.size(); ++r) {
    const auto& f = csv[r].fields;
    EXPECT_EQ(ratio_of["surecover_" + f[0] + "_theta_" + f[1]], f[4]) << f[0] << " " << f[1];
  }
}

}  // namespace
}  // namespace surecover::testing
