// Purpose: the HTML index of a result directory.
#include "reports/index_html.h"

#include "batch/job.h"
#include "io/atomic_file.h"
#include "io/input_error.h"
#include "io/number_format.h"
#include "reports/html.h"

#include <algorithm>
#include <map>
#include <set>

namespace surecover::reports {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct Inlined {
  std::string html;  // <img ...> or empty
  bool found = false;
};

// DIR/figures/<stem>.png (or .svg) as an inlined image.
Inlined figure(const fs::path& dir, const std::string& stem, const std::string& alt) {
  std::error_code ec;
  for (const auto& [ext, mime] : {std::pair<const char*, const char*>{"png", "image/png"}, {"svg", "image/svg+xml"}}) {
    const fs::path file = dir / "figures" / (stem + "." + ext);
    if (!fs::is_regular_file(file, ec)) continue;
    return {"<img class=\"figure\" alt=\"" + escape_html(alt) + "\" src=\"" + data_uri(mime, io::read_file(file)) + "\">",
            true};
  }
  return {};
}

std::string json_text(const json& j, const char* key) {
  if (!j.contains(key)) return "";
  const json& v = j.at(key);
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_float()) return io::format_double(v.get<double>());
  return v.dump();
}

void meta_row(std::string& out, const std::string& name, const std::string& value) {
  if (value.empty()) return;
  out += "<dt>" + escape_html(name) + "</dt><dd>" + escape_html(value) + "</dd>\n";
}

// Thetas of the table, ascending, with the text the CSV spells them with.
std::vector<std::pair<double, std::string>> thetas_of(const SummaryTable& summary) {
  std::map<double, std::string> t;
  for (const SummaryRow& r : summary.rows) t.emplace(r.theta_max_deg, r.theta_text);
  return {t.begin(), t.end()};
}

std::vector<std::string> environments_of(const SummaryTable& summary) {
  std::vector<std::string> names;
  for (const SummaryRow& r : summary.rows)
    if (std::find(names.begin(), names.end(), r.environment) == names.end()) names.push_back(r.environment);
  return names;
}

// A table environment x theta_max of one value of each run.
template <typename Value>
std::string pivot_table(const SummaryTable& summary, const std::string& id, const std::string& caption, Value value) {
  const auto thetas = thetas_of(summary);
  std::string out = "<table class=\"sortable\" id=\"" + id + "\">\n<caption>" + escape_html(caption) +
                    "</caption>\n<thead><tr><th class=\"text\">environment</th>";
  for (const auto& t : thetas) out += "<th>\u03B8max " + escape_html(t.second) + "\u00B0</th>";
  out += "</tr></thead>\n<tbody>\n";
  for (const std::string& env : environments_of(summary)) {
    out += "<tr><td class=\"text\">" + escape_html(env) + "</td>";
    for (const auto& t : thetas) {
      const auto it = std::find_if(summary.rows.begin(), summary.rows.end(), [&](const SummaryRow& r) {
        return r.environment == env && r.theta_max_deg == t.first;
      });
      if (it == summary.rows.end()) out += "<td></td>";
      else if (!it->ok()) out += "<td class=\"text\">failed</td>";
      else out += "<td>" + escape_html(value(*it)) + "</td>";
    }
    out += "</tr>\n";
  }
  return out + "</tbody>\n</table>\n";
}

// Links to each run's step viewer (and animation), environment x theta_max; empty when no
// run has a viewer.
std::string viewer_table(const ResultInput& result) {
  const SummaryTable& summary = result.summary;
  const auto thetas = thetas_of(summary);
  std::error_code ec;
  std::string rows;
  std::size_t viewers = 0;
  for (const std::string& env : environments_of(summary)) {
    rows += "<tr><td class=\"text\">" + escape_html(env) + "</td>";
    for (const auto& t : thetas) {
      const std::string folder = "runs/" + env + "/" + batch::theta_folder(t.first);
      std::string cell;
      if (fs::exists(result.dir / folder / "viewer.html", ec)) {
        cell = "<a href=\"" + escape_html(relative_href(folder + "/viewer.html")) + "\">viewer</a>";
        ++viewers;
      }
      for (const char* ext : {"mp4", "gif"})
        if (fs::exists(result.dir / folder / ("animation." + std::string(ext)), ec))
          cell += " <a href=\"" + escape_html(relative_href(folder + "/animation." + ext)) + "\">" + ext + "</a>";
      rows += "<td class=\"text\">" + cell + "</td>";
    }
    rows += "</tr>\n";
  }
  if (viewers == 0) return "";
  std::string out = "<table id=\"viewers\">\n<caption>Step viewers: each plan step by step (coverage so far, the "
                    "step's sweep and error cone, coverage against plan length)</caption>\n<thead><tr>"
                    "<th class=\"text\">environment</th>";
  for (const auto& t : thetas) out += "<th>\u03B8max " + escape_html(t.second) + "\u00B0</th>";
  return out + "</tr></thead>\n<tbody>\n" + rows + "</tbody>\n</table>\n";
}

std::string metadata(const ResultInput& result) {
  std::string out = "<h2 id=\"metadata\">Run</h2>\n<dl class=\"meta\">\n";
  meta_row(out, "result directory", result.dir.string());
  if (!result.manifest) {
    out += "</dl>\n<p class=\"note\">No manifest.json: tool version, maps and times are unknown.</p>\n";
    return out;
  }
  const json& m = *result.manifest;
  meta_row(out, "tool version", json_text(m, "tool_version"));
  if (m.contains("config") && m["config"].is_object()) {
    meta_row(out, "config", json_text(m["config"], "name"));
    meta_row(out, "config file", json_text(m["config"], "file"));
    meta_row(out, "config SHA-256", json_text(m["config"], "sha256"));
  }
  meta_row(out, "shard", json_text(m, "shard"));
  if (m.contains("jobs") && m["jobs"].is_object()) {
    std::string jobs;
    for (const auto& [k, v] : m["jobs"].items()) jobs += (jobs.empty() ? "" : ", ") + k + " " + v.dump();
    meta_row(out, "jobs", jobs);
  }
  meta_row(out, "started (UTC)", json_text(m, "started_at"));
  meta_row(out, "finished (UTC)", json_text(m, "finished_at"));
  meta_row(out, "host", json_text(m, "host"));
  meta_row(out, "threads", json_text(m, "threads"));
  if (m.contains("wall_s") && m["wall_s"].is_number()) meta_row(out, "wall time", fixed(m["wall_s"].get<double>(), 1) + " s");
  if (m.contains("peak_rss_mb") && m["peak_rss_mb"].is_number())
    meta_row(out, "peak resident memory", fixed(m["peak_rss_mb"].get<double>(), 0) + " MB");
  if (m.contains("glibc_tunables") && m["glibc_tunables"].is_string())
    meta_row(out, "glibc tunables", json_text(m, "glibc_tunables"));
  out += "</dl>\n";
  if (!result.environments.empty()) {
    out += "<table id=\"environments\">\n<caption>Environments</caption>\n<thead><tr><th class=\"text\">environment</th>"
           "<th class=\"text\">map</th><th class=\"text\">map SHA-256</th><th class=\"text\">parameters</th></tr></thead>\n<tbody>\n";
    for (const EnvironmentInfo& e : result.environments)
      out += "<tr><td class=\"text\">" + escape_html(e.name) + "</td><td class=\"text\">" + escape_html(e.map) +
             "</td><td class=\"text\"><code>" + escape_html(e.map_sha256) + "</code></td><td class=\"text\"><code>" +
             escape_html(e.parameters.dump()) + "</code></td></tr>\n";
    out += "</tbody>\n</table>\n";
  }
  return out;
}

std::string run_links(const ResultInput& result, const SummaryRow& row) {
  const std::string folder = "runs/" + row.environment + "/" + batch::theta_folder(row.theta_max_deg);
  std::error_code ec;
  std::string out;
  if (fs::exists(result.dir / folder / "viewer.html", ec))
    out += "<a class=\"viewer\" href=\"" + escape_html(relative_href(folder + "/viewer.html")) + "\">viewer</a>";
  for (const char* file : {"plan.json", "ccr.wkt", "ccr.geojson", "envelope.wkt", "job.json"}) {
    if (!fs::exists(result.dir / folder / file, ec)) continue;
    out += std::string(out.empty() ? "" : " ") + "<a href=\"" + escape_html(relative_href(folder + "/" + file)) + "\">" +
           file + "</a>";
  }
  for (const char* ext : {"mp4", "gif"}) {
    const std::string clip = folder + "/animation." + ext;
    if (fs::exists(result.dir / clip, ec))
      out += " <a href=\"" + escape_html(relative_href(clip)) + "\">animation (" + ext + ")</a>";
  }
  for (const char* ext : {"png", "svg", "pdf"}) {
    const std::string fig = "figures/run_" + row.environment + "_" + batch::theta_folder(row.theta_max_deg) + "." + ext;
    if (fs::exists(result.dir / fig, ec))
      out += " <a href=\"" + escape_html(relative_href(fig)) + "\">picture (" + ext + ")</a>";
  }
  return out;
}

}  // namespace

std::string index_html(const ResultInput& result) {
  const SummaryTable& summary = result.summary;
  std::string name = result.manifest && result.manifest->contains("config")
                         ? json_text((*result.manifest)["config"], "name") : result.dir.filename().string();
  std::string out = page_head("surecover: " + name);
  out += "<h1>surecover batch: " + escape_html(name) + "</h1>\n";
  std::size_t failed = 0;
  for (const SummaryRow& r : summary.rows) failed += r.ok() ? 0 : 1;
  out += "<p>" + std::to_string(summary.rows.size()) + " runs, " + std::to_string(failed) +
         " failed. Coverage ratio: certainly covered area over free area of W (Theorem 1); envelope ratio: "
         "certainly covered area over the Theorem-2 envelope, the most any plan can certainly cover.</p>\n";
  out += "<p><a href=\"#metadata\">run</a> \u00B7 <a href=\"#coverage\">coverage</a> \u00B7 <a href=\"#chart\">chart</a>"
         " \u00B7 <a href=\"#heatmaps\">heat maps</a> \u00B7 <a href=\"#failed\">failed jobs</a> \u00B7 "
         "<a href=\"#all-runs\">all runs</a></p>\n";
  out += metadata(result);

  out += "<h2 id=\"coverage\">Coverage</h2>\n";
  out += pivot_table(summary, "coverage-ratio", "Coverage ratio (certainly covered / free area)",
                     [](const SummaryRow& r) { return fixed(*r.coverage_ratio, 4); });
  out += pivot_table(summary, "envelope-ratio", "Envelope ratio (certainly covered / Theorem-2 envelope)",
                     [](const SummaryRow& r) { return r.envelope_ratio ? fixed(*r.envelope_ratio, 4) : std::string(); });
  out += pivot_table(summary, "plan-length", "Plan length (m, nominal path)",
                     [](const SummaryRow& r) { return r.plan_length ? fixed(*r.plan_length, 1) : std::string(); });
  out += viewer_table(result);

  out += "<h2 id=\"chart\">Coverage ratio against \u03B8max (Fig. 10)</h2>\n";
  const Inlined chart = figure(result.dir, "coverage_ratio", "coverage ratio against theta_max per environment");
  out += chart.found ? "<p>" + chart.html + "</p>\n"
                     : "<p class=\"note\">No figures/coverage_ratio.png or .svg: figures were not drawn "
                       "(output.figures off or --no-figures; <code>surecover render DIR</code> draws them).</p>\n";
  out += "<h2 id=\"heatmaps\">Heat maps</h2>\n";
  for (const std::string& env : environments_of(summary)) {
    const Inlined map = figure(result.dir, "heatmap_" + env, "stacked heat map of " + env);
    out += "<h3>" + escape_html(env) + "</h3>\n";
    out += map.found ? "<p>" + map.html + "</p>\n"
                     : "<p class=\"note\">No figures/heatmap_" + escape_html(env) + ".png or .svg.</p>\n";
  }

  out += "<h2 id=\"failed\">Failed jobs</h2>\n";
  if (failed == 0) {
    out += "<p>None.</p>\n";
  } else {
    out += "<table id=\"failed-jobs\">\n<thead><tr><th class=\"text\">environment</th><th>\u03B8max (\u00B0)</th>"
           "<th class=\"text\">error</th></tr></thead>\n<tbody>\n";
    for (const SummaryRow& r : summary.rows)
      if (!r.ok())
        out += "<tr class=\"failed\"><td class=\"text\">" + escape_html(r.environment) + "</td><td>" +
               escape_html(r.theta_text) + "</td><td class=\"text\">" + escape_html(r.error) + "</td></tr>\n";
    out += "</tbody>\n</table>\n";
  }

  out += "<h2 id=\"all-runs\">All runs (summary.csv)</h2>\n<table class=\"sortable\" id=\"runs\">\n<thead><tr>";
  for (const std::string& h : summary.header) out += "<th>" + escape_html(h) + "</th>";
  out += "<th class=\"text\">files</th></tr></thead>\n<tbody>\n";
  for (std::size_t i = 0; i < summary.rows.size(); ++i) {
    out += summary.rows[i].ok() ? "<tr>" : "<tr class=\"failed\">";
    for (const std::string& f : summary.fields[i]) out += "<td>" + escape_html(f) + "</td>";
    out += "<td class=\"text\">" + run_links(result, summary.rows[i]) + "</td></tr>\n";
  }
  out += "</tbody>\n</table>\n";
  out += "<p class=\"note\">Also in this directory: <a href=\"summary.csv\">summary.csv</a>, "
         "<a href=\"timings.csv\">timings.csv</a>, <a href=\"manifest.json\">manifest.json</a>, "
         "<a href=\"ompl.log\">ompl.log</a> (OMPL benchmark log).</p>\n";
  return out + page_tail();
}

ReportSummary write_index_html(const fs::path& dir) {
  const ResultInput result = read_result_input(dir);
  if (result.bare_summary) throw io::InputError(dir.string() + ": not a directory: a report needs a batch result directory");
  ReportSummary s;
  const std::string html = index_html(result);
  s.file = dir / "index.html";
  s.bytes = html.size();
  std::size_t at = 0;
  while ((at = html.find("<img class=\"figure\"", at)) != std::string::npos) {
    ++s.figures;
    ++at;
  }
  io::write_file_atomically(s.file, html);
  return s;
}

}  // namespace surecover::reports
