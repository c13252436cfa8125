// Purpose: a small RFC 4180 reader (the tables are our own, written by batch/job_record).
#include "reports/csv_table.h"

#include "io/input_error.h"

namespace surecover::reports {

std::vector<CsvRow> parse_csv(const std::string& text, const std::string& file) {
  std::vector<CsvRow> rows;
  CsvRow row;
  std::string field;
  bool quoted = false;       // inside a quoted field
  bool was_quoted = false;   // the current field started with a quote
  bool row_has_data = false; // anything seen on this row (an empty line is not a row)
  int line = 1;
  int quote_line = 0;        // where the open quoted field started
  row.line = 1;
  const auto fail = [&](const std::string& what) {
    throw io::InputError(io::located_message(file, line, 0, "", what));
  };
  const auto end_field = [&] {
    row.fields.push_back(std::move(field));
    field.clear();
    was_quoted = false;
  };
  const auto end_row = [&] {
    if (row_has_data) {
      end_field();
      rows.push_back(std::move(row));
    }
    row = CsvRow{};
    field.clear();
    was_quoted = false;
    row_has_data = false;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          field += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        if (c == '\n') ++line;
        field += c;
      }
      continue;
    }
    if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') continue;
    if (c == '\n') {
      end_row();
      ++line;
      row.line = line;
      continue;
    }
    if (!row_has_data) row.line = line;
    row_has_data = true;
    if (c == ',') {
      end_field();
    } else if (c == '"') {
      if (!field.empty() || was_quoted) fail("quote inside an unquoted field");
      quoted = true;
      was_quoted = true;
      quote_line = line;
    } else {
      if (was_quoted) fail("text after a closing quote");
      field += c;
    }
  }
  if (quoted) {
    line = quote_line;
    fail("unterminated quoted field");
  }
  end_row();
  return rows;
}

}  // namespace surecover::reports
