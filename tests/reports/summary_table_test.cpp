// Purpose: summary.csv and timings.csv read back: typed rows, failed runs, located errors.
#include "io/input_error.h"
#include "io/temp_dir.h"
#include "reports/summary_table.h"

#include <gtest/gtest.h>

namespace surecover::reports {
namespace {

const std::string kHeader =
    "environment,theta_max_deg,radius,status,coverage_ratio,ccr_area,free_area,envelope_ratio,nodes,edges,steps,"
    "plan_length,error\n";

TEST(SummaryTable, ReadsOkAndFailedRows) {
  const testing::TempDir dir;
  const auto file = dir.write("summary.csv", kHeader +
                                                 "maze,1,0.3,ok,0.98,9.8,10,0.99,10,20,30,40.5,\n"
                                                 "maze,2.5,0.3,failed,,,,,,,,,\"bad, map\"\n");
  const SummaryTable t = read_summary_csv(file);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.header.size(), 13u);
  EXPECT_EQ(t.rows[0].theta_text, "1");
  EXPECT_DOUBLE_EQ(*t.rows[0].coverage_ratio, 0.98);
  EXPECT_EQ(*t.rows[0].steps, 30);
  EXPECT_TRUE(t.rows[0].ok());
  EXPECT_FALSE(t.rows[1].ok());
  EXPECT_FALSE(t.rows[1].coverage_ratio.has_value());
  EXPECT_EQ(t.rows[1].error, "bad, map");
  EXPECT_EQ(t.fields[1][12], "bad, map");
}

TEST(SummaryTable, BadInputNamesFileLineAndColumn) {
  const testing::TempDir dir;
  const auto expect_error = [&](const std::string& text, const std::string& message) {
    const auto file = dir.write("summary.csv", text);
    try {
      read_summary_csv(file);
      ADD_FAILURE() << "no error for " << text;
    } catch (const io::InputError& e) {
      EXPECT_EQ(std::string(e.what()), file.string() + message);
    }
  };
  expect_error("", ": empty: expected a header row");
  expect_error("environment,theta_max_deg\n", ":1: radius: column missing from the header");
  expect_error(kHeader + "maze,1,0.3,ok,zero,9.8,10,0.99,10,20,30,40.5,\n", ":2: coverage_ratio: expected a number, got 'zero'");
  expect_error(kHeader + "maze,1,0.3,done,0.9,9.8,10,0.99,10,20,30,40.5,\n", ":2: status: expected ok or failed, got 'done'");
  expect_error(kHeader + "maze,1,0.3,ok,0.9\n", ":2: 5 fields, the header has 13");
  expect_error(kHeader + "maze,1,0.3,ok,0.9,9.8,10,0.99,-1,20,30,40.5,\n", ":2: nodes: expected a count, got '-1'");
  expect_error(kHeader + "maze,1,0.3,ok,0.9,9.8,10,0.99,1,20,30,40.5,\nmaze,1.0,0.3,ok,0.9,9.8,10,0.99,1,20,30,40.5,\n",
               ":3: run maze, theta 1.0 given twice");
}

TEST(SummaryTable, WallTimesFromTimings) {
  const testing::TempDir dir;
  const auto file = dir.write("timings.csv", "environment,theta_max_deg,status,total_s,wall_s\nmaze,1,ok,0.5,0.75\nmaze,2,failed,,\n");
  const auto wall = read_wall_times(file);
  ASSERT_EQ(wall.size(), 1u);
  EXPECT_DOUBLE_EQ(wall.at({"maze", 1.0}), 0.75);
}

}  // namespace
}  // namespace surecover::reports
