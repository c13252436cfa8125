// Purpose: the HTML form of a diff.
#include "reports/diff_html.h"

#include "reports/area_change_figure.h"
#include "reports/diff_table.h"
#include "reports/html.h"
#include "render/figure_writer.h"

#include <algorithm>

namespace surecover::reports {
namespace {

std::string side_html(const std::string& which, const Side& s) {
  std::string t = "<dt>" + which + "</dt><dd><code>" + escape_html(s.label) + "</code>";
  if (!s.tool_version.empty()) t += " (surecover " + escape_html(s.tool_version) + ")";
  if (s.bare_summary) t += " (bare summary.csv)";
  return t + "</dd>\n";
}

std::string row_html(const SummaryRow& r) {
  return escape_html(run_name(r)) + (r.ok() ? ": coverage " + fixed(*r.coverage_ratio, 4) : ": failed");
}

}  // namespace

std::string diff_html(const DiffResult& d, const DiffHtmlOptions& options) {
  std::string out = page_head("surecover diff");
  out += "<h1>surecover diff</h1>\n<dl class=\"meta\">\n" + side_html("OLD", d.old_side) + side_html("NEW", d.new_side) +
         "<dt>tolerance</dt><dd>" + fixed(d.tolerance, 4) + " of coverage ratio" +
         (d.length_tolerance ? ", plans up to " + percent_text(*d.length_tolerance) + " longer" : std::string()) +
         "</dd>\n</dl>\n";
  out += std::string("<p id=\"verdict\"><strong>") + (d.regressions() > 0 ? "Regression: " : "OK: ") +
         escape_html(verdict(d)) + "</strong></p>\n";

  out += "<h2 id=\"runs\">Runs</h2>\n<table class=\"sortable\" id=\"diff-runs\">\n<thead><tr>";
  for (std::size_t i = 0; i < diff_columns().size(); ++i)
    out += std::string(i == 0 || i == 10 ? "<th class=\"text\">" : "<th>") + escape_html(diff_columns()[i]) + "</th>";
  out += "</tr></thead>\n<tbody>\n";
  for (const RunDiff& r : d.runs) {
    const std::vector<std::string> cells = diff_cells(r);
    out += r.regression ? "<tr class=\"regression\">" : cells.back() == "better" ? "<tr class=\"better\">" : "<tr>";
    for (std::size_t i = 0; i < cells.size(); ++i)
      out += std::string(i == 0 || i == 10 ? "<td class=\"text\">" : "<td>") + escape_html(cells[i]) + "</td>";
    out += "</tr>\n";
  }
  out += "</tbody>\n</table>\n";

  out += "<h2 id=\"one-side\">Runs on one side only</h2>\n";
  if (d.only_old.empty() && d.only_new.empty()) {
    out += "<p>None.</p>\n";
  } else {
    out += "<ul>\n";
    for (const SummaryRow& r : d.only_old) out += "<li>only in OLD: " + row_html(r) + "</li>\n";
    for (const SummaryRow& r : d.only_new) out += "<li>only in NEW: " + row_html(r) + "</li>\n";
    out += "</ul>\n";
  }

  out += "<h2 id=\"environments\">Changed environments</h2>\n";
  if (d.environments.empty()) {
    out += "<p>None: the maps and parameters both sides record are the same (or a side records none).</p>\n";
  } else {
    out += "<p>A changed map or parameter set changes results without any planner change.</p>\n<ul>\n";
    for (const EnvironmentDiff& e : d.environments) {
      if (e.map_changed())
        out += "<li>" + escape_html(e.name) + ": map changed (SHA-256 <code>" + escape_html(e.old_map_sha256) +
               "</code> \u2192 <code>" + escape_html(e.new_map_sha256) + "</code>)</li>\n";
      if (e.parameters_changed())
        out += "<li>" + escape_html(e.name) + ": parameters changed (<code>" + escape_html(e.old_parameters) +
               "</code> \u2192 <code>" + escape_html(e.new_parameters) + "</code>)</li>\n";
    }
    out += "</ul>\n";
  }

  // Pictures of the runs whose region changed, largest change first.
  std::vector<const RunDiff*> changed;
  for (const RunDiff& r : d.runs)
    if (r.area && (r.area->gained_area > 0.0 || r.area->lost_area > 0.0) && !r.environment.outer.empty())
      changed.push_back(&r);
  std::stable_sort(changed.begin(), changed.end(), [](const RunDiff* a, const RunDiff* b) {
    return a->area->gained_area + a->area->lost_area > b->area->gained_area + b->area->lost_area;
  });
  out += "<h2 id=\"areas\">Gained and lost regions</h2>\n";
  if (changed.empty()) {
    out += "<p>No certainly covered region changed";
    if (d.old_side.bare_summary || d.new_side.bare_summary) out += " that could be compared (a side is a bare summary.csv)";
    out += ".</p>\n";
  }
  render::FigureSize size;
  size.width_px = options.figure_width_px;
  for (std::size_t i = 0; i < changed.size() && i < options.max_pictures; ++i) {
    const RunDiff& r = *changed[i];
    const AreaChangeFigure figure(r.environment, r.new_region, *r.area, run_name(r.new_row), size);
    const std::string png = render::render_figure(figure, render::Format::kPng, render::Backend::kCairo, size.dpi);
    out += "<h3>" + escape_html(run_name(r.new_row)) + "</h3>\n<p><img class=\"figure\" alt=\"gained (green) and lost "
           "(vermillion) region of " + escape_html(run_name(r.new_row)) + "\" src=\"" + data_uri("image/png", png) +
           "\"></p>\n";
  }
  if (changed.size() > options.max_pictures)
    out += "<p class=\"note\">" + std::to_string(changed.size() - options.max_pictures) +
           " more runs changed their region; their areas are in the table.</p>\n";

  if (!d.notes.empty()) {
    out += "<h2 id=\"notes\">Notes</h2>\n<ul>\n";
    for (const std::string& n : d.notes) out += "<li>" + escape_html(n) + "</li>\n";
    out += "</ul>\n";
  }
  return out + page_tail();
}

}  // namespace surecover::reports
