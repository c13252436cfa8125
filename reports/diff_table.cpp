// Purpose: text cells of a diff.
#include "reports/diff_table.h"

#include "reports/html.h"

#include <cmath>
#include <cstdio>

namespace surecover::reports {

std::string signed_fixed(double value, int decimals) {
  const std::string t = fixed(value, decimals);
  // "-0.0000" and "0.0000" read as no change.
  if (std::stod(t) == 0.0) return fixed(0.0, decimals);
  return value > 0 ? "+" + t : t;
}

const std::vector<std::string>& diff_columns() {
  static const std::vector<std::string> c = {"environment", "θmax (°)", "old ratio", "new ratio", "Δ ratio",
                                             "Δ steps", "Δ plan length (m)", "runtime new/old", "gained (m²)",
                                             "lost (m²)", "verdict"};
  return c;
}

std::vector<std::string> diff_cells(const RunDiff& r) {
  const auto ratio = [](const SummaryRow& row) {
    return row.ok() ? fixed(*row.coverage_ratio, 4) : std::string("failed");
  };
  std::string verdict = r.coverage_regression ? "regression" : r.length_regression ? "longer plan" : !r.changed ? "same"
                        : r.ratio_change && *r.ratio_change > 0 ? "better" : "changed";
  std::string gained, lost;
  if (r.area) {
    gained = fixed(r.area->gained_area, 4);
    lost = fixed(r.area->lost_area, 4);
  } else {
    gained = lost = "n/a (" + r.area_note + ")";
  }
  return {r.new_row.environment,
          r.new_row.theta_text,
          ratio(r.old_row),
          ratio(r.new_row),
          r.ratio_change ? signed_fixed(*r.ratio_change, 4) : "",
          r.steps_change ? signed_fixed(static_cast<double>(*r.steps_change), 0) : "",
          r.length_change ? signed_fixed(*r.length_change, 2) : "",
          r.runtime_ratio ? fixed(*r.runtime_ratio, 2) : "",
          gained,
          lost,
          verdict};
}

std::string percent_text(double share) {
  std::string t = fixed(100.0 * share, 3);  // trailing zeros dropped: "10", "12.5", "0.001"
  while (t.find('.') != std::string::npos && (t.back() == '0' || t.back() == '.')) t.pop_back();
  return t + " %";
}

std::string verdict(const DiffResult& d) {
  const std::string tol = fixed(d.tolerance, 4);
  const std::string runs = std::to_string(d.runs.size());
  std::size_t lost = 0, longer = 0;
  std::string lost_names, longer_names;
  for (const RunDiff& r : d.runs) {
    if (r.coverage_regression) ++lost, lost_names += (lost_names.empty() ? "" : "; ") + run_name(r.new_row);
    if (r.length_regression)
      ++longer, longer_names += (longer_names.empty() ? "" : "; ") + run_name(r.new_row) + " (" +
                                signed_fixed(100.0 * (*r.new_row.plan_length / *r.old_row.plan_length - 1.0), 1) + " %)";
  }
  if (lost > 0 || longer > 0) {
    std::string out;
    if (lost > 0) out = std::to_string(lost) + " of " + runs + " runs lost more than " + tol + " of coverage ratio: " + lost_names;
    if (lost > 0 && longer > 0) out += "; and ";
    if (longer > 0)
      out += std::to_string(longer) + " of " + runs + " runs have plans more than " + percent_text(*d.length_tolerance) +
             " longer: " + longer_names;
    return out;
  }
  if (d.identical()) return "no changes (" + runs + " runs matched)";
  const std::string lengths =
      d.length_tolerance ? " and no plan grew by more than " + percent_text(*d.length_tolerance) : std::string();
  return "no run lost more than " + tol + " of coverage ratio" + lengths + " (" + runs + " matched, " +
         std::to_string(d.changed()) + " changed, " + std::to_string(d.only_old.size()) + " only in OLD, " +
         std::to_string(d.only_new.size()) + " only in NEW)";
}

}  // namespace surecover::reports
