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
  std::string verdict = r.regression ? "regression" : !r.changed ? "same"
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

std::string verdict(const DiffResult& d) {
  const std::string tol = fixed(d.tolerance, 4);
  const std::size_t n = d.regressions();
  if (n > 0) {
    std::string names;
    for (const RunDiff& r : d.runs)
      if (r.regression) names += (names.empty() ? "" : "; ") + run_name(r.new_row);
    return std::to_string(n) + " of " + std::to_string(d.runs.size()) + " runs lost more than " + tol +
           " of coverage ratio: " + names;
  }
  if (d.identical()) return "no changes (" + std::to_string(d.runs.size()) + " runs matched)";
  return "no run lost more than " + tol + " of coverage ratio (" + std::to_string(d.runs.size()) + " matched, " +
         std::to_string(d.changed()) + " changed, " + std::to_string(d.only_old.size()) + " only in OLD, " +
         std::to_string(d.only_new.size()) + " only in NEW)";
}

}  // namespace surecover::reports
