// Purpose: markdown and plain-text forms of a diff.
#include "reports/diff_markdown.h"

#include "reports/diff_table.h"
#include "reports/html.h"

namespace surecover::reports {
namespace {

// Markdown table cells: pipes escaped, line breaks gone.
std::string cell(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '|') out += "\\|";
    else if (c == '\n' || c == '\r') out += ' ';
    else out += c;
  }
  return out;
}

std::string side_text(const Side& s) {
  std::string t = "`" + s.label + "`";
  if (!s.tool_version.empty()) t += " (surecover " + s.tool_version + ")";
  if (s.bare_summary) t += " (bare summary.csv)";
  return t;
}

std::string row_text(const SummaryRow& r) {
  return run_name(r) + (r.ok() ? ": coverage " + (r.coverage_ratio ? fixed(*r.coverage_ratio, 4) : std::string()) : ": failed");
}

}  // namespace

std::string diff_markdown(const DiffResult& d) {
  std::string out = "## surecover diff\n\n";
  out += "OLD: " + side_text(d.old_side) + "  \nNEW: " + side_text(d.new_side) + "\n\n";
  // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string.
  out += d.regressions() > 0 ? "**Regression: " : "**OK: ";
  out += verdict(d);
  out += "**\n\n";
  // A CI summary stays short: the changed runs, or every run when there are few.
  std::vector<const RunDiff*> shown;
  for (const RunDiff& r : d.runs)
    if (r.changed || d.runs.size() <= 12) shown.push_back(&r);
  if (!shown.empty()) {
    out += shown.size() == d.runs.size() ? "### Runs\n\n" : "### Changed runs\n\n";
    out += "|";
    for (const std::string& c : diff_columns()) {
      out += ' ';
      out += c;
      out += " |";
    }
    out += "\n|";
    for (std::size_t i = 0; i < diff_columns().size(); ++i) out += i < 2 || i == 10 ? " --- |" : " ---: |";
    out += "\n";
    for (const RunDiff* r : shown) {
      out += "|";
      std::vector<std::string> cells = diff_cells(*r);
      if (r->regression) cells.back() = "**" + cells.back() + "**";
      for (const std::string& c : cells) {
        out += ' ';
        out += cell(c);
        out += " |";
      }
      out += "\n";
    }
    out += "\n";
  }
  if (!d.only_old.empty() || !d.only_new.empty()) {
    out += "### Runs on one side only\n\n";
    for (const SummaryRow& r : d.only_old) out += "- only in OLD: " + cell(row_text(r)) + "\n";
    for (const SummaryRow& r : d.only_new) out += "- only in NEW: " + cell(row_text(r)) + "\n";
    out += "\n";
  }
  if (!d.environments.empty()) {
    out += "### Changed environments (not a planner change)\n\n";
    for (const EnvironmentDiff& e : d.environments) {
      if (e.map_changed())
        out += "- " + cell(e.name) + ": map changed (SHA-256 `" + e.old_map_sha256 + "` -> `" + e.new_map_sha256 + "`)\n";
      if (e.parameters_changed())
        out += "- " + cell(e.name) + ": parameters changed (`" + cell(e.old_parameters) + "` -> `" +
               cell(e.new_parameters) + "`)\n";
    }
    out += "\n";
  }
  if (!d.notes.empty()) {
    out += "### Notes\n\n";
    for (const std::string& n : d.notes) out += "- " + n + "\n";
    out += "\n";
  }
  return out;
}

std::string diff_text(const DiffResult& d) {
  std::string out = "OLD: " + side_text(d.old_side) + "\nNEW: " + side_text(d.new_side) + "\n";
  for (const RunDiff& r : d.runs) {
    if (!r.changed) continue;
    const std::vector<std::string> c = diff_cells(r);
    out += (r.coverage_regression ? "regression: " : r.length_regression ? "longer plan: " : "changed: ") +
           run_name(r.new_row) + ": coverage " + c[2] + " -> " + c[3];
    if (!c[4].empty()) out += " (" + c[4] + ")";
    if (!c[5].empty()) out += ", steps " + c[5];
    if (!c[6].empty()) out += ", plan length " + c[6] + " m";
    if (r.area) out += ", area +" + c[8] + " / -" + c[9] + " m\u00B2";
    out += "\n";
  }
  for (const SummaryRow& r : d.only_old) out += "only in OLD: " + row_text(r) + "\n";
  for (const SummaryRow& r : d.only_new) out += "only in NEW: " + row_text(r) + "\n";
  for (const EnvironmentDiff& e : d.environments) {
    if (e.map_changed()) out += "map changed: " + e.name + " (" + e.old_map_sha256 + " -> " + e.new_map_sha256 + ")\n";
    if (e.parameters_changed()) out += "parameters changed: " + e.name + " (" + e.old_parameters + " -> " + e.new_parameters + ")\n";
  }
  for (const std::string& n : d.notes) out += "note: " + n + "\n";
  return out + (d.regressions() > 0 ? "REGRESSION: " : "ok: ") + verdict(d) + "\n";
}

}  // namespace surecover::reports
