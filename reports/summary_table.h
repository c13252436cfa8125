// Purpose: summary.csv (one row per job, columns of configs/README.md) and timings.csv read
// back into typed rows; both keep the text of every field as written.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace surecover::reports {

struct SummaryRow {
  int line = 0;                 // line in summary.csv
  std::string environment;
  double theta_max_deg = 0.0;   // degrees
  std::string theta_text;       // the field as written, e.g. "1" or "0.5"
  double radius = 0.0;          // metres
  std::string status;           // "ok" or "failed"
  // Empty for failed jobs (the CSV leaves them blank).
  std::optional<double> coverage_ratio, ccr_area, free_area, envelope_ratio, plan_length;
  std::optional<long long> nodes, edges, steps;
  std::string error;
  std::optional<long long> violations;  // with batch --validate
  bool ok() const { return status == "ok"; }
};

struct SummaryTable {
  std::filesystem::path file;
  std::vector<std::string> header;               // column names, in file order
  std::vector<std::vector<std::string>> fields;  // every row's fields, as written
  std::vector<SummaryRow> rows;                  // same order
};

// Reads summary.csv. Throws io::InputError "FILE:LINE: COLUMN: ..." for a missing or
// unknown-format header, a row with the wrong number of fields, a number that does not
// parse, a status other than ok/failed, or a (environment, theta) given twice.
SummaryTable read_summary_csv(const std::filesystem::path& file);

// Wall seconds per job from timings.csv ("wall_s"), by (environment, theta_max_deg field).
// Throws io::InputError like read_summary_csv.
std::map<std::pair<std::string, double>, double> read_wall_times(const std::filesystem::path& file);

}  // namespace surecover::reports
