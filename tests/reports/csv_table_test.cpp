// Purpose: the RFC 4180 reader: quoting, line breaks in fields, located errors.
#include "io/input_error.h"
#include "reports/csv_table.h"

#include <gtest/gtest.h>

namespace surecover::reports {
namespace {

TEST(CsvTable, PlainAndQuotedFields) {
  const auto rows = parse_csv("a,b,c\n1,\"x, \"\"y\"\"\",\r\n\n2,\"two\nlines\",z", "t.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].fields, (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(rows[1].fields, (std::vector<std::string>{"1", "x, \"y\"", ""}));
  EXPECT_EQ(rows[1].line, 2);
  EXPECT_EQ(rows[2].fields, (std::vector<std::string>{"2", "two\nlines", "z"}));
  EXPECT_EQ(rows[2].line, 4);  // the empty line 3 is skipped
}

TEST(CsvTable, ErrorsNameFileAndLine) {
  try {
    parse_csv("a,b\n1,\"open\n", "t.csv");
    FAIL() << "no error";
  } catch (const io::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "t.csv:2: unterminated quoted field");
  }
  EXPECT_THROW(parse_csv("a,b\n1,x\"y\n", "t.csv"), io::InputError);
  EXPECT_THROW(parse_csv("a,b\n\"x\"y,1\n", "t.csv"), io::InputError);
}

}  // namespace
}  // namespace surecover::reports
