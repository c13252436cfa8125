// Purpose: typed reading of the batch tables.
#include "reports/summary_table.h"

#include "io/atomic_file.h"
#include "io/input_error.h"
#include "reports/csv_table.h"

#include <charconv>
#include <cmath>
#include <set>

namespace surecover::reports {
namespace {

const std::vector<std::string>& required_columns() {
  static const std::vector<std::string> c = {"environment", "theta_max_deg", "radius",   "status",
                                             "coverage_ratio", "ccr_area", "free_area", "envelope_ratio",
                                             "nodes", "edges", "steps", "plan_length", "error"};
  return c;
}

class Columns {
 public:
  Columns(const CsvRow& header, const std::string& file, const std::vector<std::string>& required) : file_(file) {
    for (std::size_t i = 0; i < header.fields.size(); ++i) index_[header.fields[i]] = i;
    for (const std::string& name : required)
      if (!index_.count(name))
        throw io::InputError(io::located_message(file, header.line, 0, name, "column missing from the header"));
  }
  bool has(const std::string& name) const { return index_.count(name) != 0; }
  const std::string& text(const CsvRow& row, const std::string& name) const { return row.fields[index_.at(name)]; }

  double number(const CsvRow& row, const std::string& name) const {
    const std::string& t = text(row, name);
    double v = 0.0;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size() || !std::isfinite(v))
      throw io::InputError(io::located_message(file_, row.line, 0, name, "expected a number, got '" + t + "'"));
    return v;
  }
  std::optional<double> optional_number(const CsvRow& row, const std::string& name) const {
    if (!has(name) || text(row, name).empty()) return std::nullopt;
    return number(row, name);
  }
  std::optional<long long> optional_count(const CsvRow& row, const std::string& name) const {
    if (!has(name) || text(row, name).empty()) return std::nullopt;
    const std::string& t = text(row, name);
    long long v = 0;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    if (r.ec != std::errc() || r.ptr != t.data() + t.size() || v < 0)
      throw io::InputError(io::located_message(file_, row.line, 0, name, "expected a count, got '" + t + "'"));
    return v;
  }

 private:
  std::string file_;
  std::map<std::string, std::size_t> index_;
};

std::vector<CsvRow> read_rows(const std::filesystem::path& file) {
  std::vector<CsvRow> rows = parse_csv(io::read_file(file), file.string());
  if (rows.empty()) throw io::InputError(file.string() + ": empty: expected a header row");
  for (const CsvRow& r : rows)
    if (r.fields.size() != rows.front().fields.size())
      throw io::InputError(io::located_message(file.string(), r.line, 0, "",
                                               std::to_string(r.fields.size()) + " fields, the header has " +
                                                   std::to_string(rows.front().fields.size())));
  return rows;
}

}  // namespace

SummaryTable read_summary_csv(const std::filesystem::path& file) {
  const std::vector<CsvRow> rows = read_rows(file);
  const Columns columns(rows.front(), file.string(), required_columns());
  SummaryTable table;
  table.file = file;
  table.header = rows.front().fields;
  std::set<std::pair<std::string, double>> seen;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const CsvRow& row = rows[i];
    SummaryRow r;
    r.line = row.line;
    r.environment = columns.text(row, "environment");
    if (r.environment.empty())
      throw io::InputError(io::located_message(file.string(), row.line, 0, "environment", "empty"));
    r.theta_text = columns.text(row, "theta_max_deg");
    r.theta_max_deg = columns.number(row, "theta_max_deg");
    r.radius = columns.number(row, "radius");
    r.status = columns.text(row, "status");
    if (r.status != "ok" && r.status != "failed")
      throw io::InputError(io::located_message(file.string(), row.line, 0, "status",
                                               "expected ok or failed, got '" + r.status + "'"));
    r.coverage_ratio = columns.optional_number(row, "coverage_ratio");
    r.ccr_area = columns.optional_number(row, "ccr_area");
    r.free_area = columns.optional_number(row, "free_area");
    r.envelope_ratio = columns.optional_number(row, "envelope_ratio");
    r.plan_length = columns.optional_number(row, "plan_length");
    r.nodes = columns.optional_count(row, "nodes");
    r.edges = columns.optional_count(row, "edges");
    r.steps = columns.optional_count(row, "steps");
    r.violations = columns.optional_count(row, "violations");
    r.error = columns.text(row, "error");
    if (r.ok() && !r.coverage_ratio)
      throw io::InputError(io::located_message(file.string(), row.line, 0, "coverage_ratio", "empty for a run with status ok"));
    if (!seen.insert({r.environment, r.theta_max_deg}).second)
      throw io::InputError(io::located_message(file.string(), row.line, 0, "",
                                               "run " + r.environment + ", theta " + r.theta_text + " given twice"));
    table.fields.push_back(row.fields);
    table.rows.push_back(std::move(r));
  }
  return table;
}

std::map<std::pair<std::string, double>, double> read_wall_times(const std::filesystem::path& file) {
  const std::vector<CsvRow> rows = read_rows(file);
  const Columns columns(rows.front(), file.string(), {"environment", "theta_max_deg", "wall_s"});
  std::map<std::pair<std::string, double>, double> wall;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const std::optional<double> w = columns.optional_number(rows[i], "wall_s");
    if (w) wall[{columns.text(rows[i], "environment"), columns.number(rows[i], "theta_max_deg")}] = *w;
  }
  return wall;
}

}  // namespace surecover::reports
