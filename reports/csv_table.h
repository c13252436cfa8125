// Purpose: reading RFC 4180 CSV text (summary.csv, timings.csv) into rows of fields, each
// row knowing the line it starts on, so errors can name it.
#pragma once

#include <string>
#include <vector>

namespace surecover::reports {

struct CsvRow {
  int line = 0;                     // 1-based line the row starts on
  std::vector<std::string> fields;  // unquoted
};

// Parses `text` (fields separated by commas, rows by LF or CRLF; a field in double quotes
// may hold commas, line breaks and doubled quotes). A final line break is optional; empty
// lines are skipped. Throws io::InputError "FILE:LINE: ..." for an unterminated quote or a
// quote inside an unquoted field. `file` only names the source in errors.
std::vector<CsvRow> parse_csv(const std::string& text, const std::string& file);

}  // namespace surecover::reports
