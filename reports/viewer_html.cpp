// Purpose: the step viewer pages.
#include "reports/viewer_html.h"

#include "io/atomic_file.h"
#include "io/input_error.h"
#include "io/number_format.h"
#include "render/palette.h"
#include "render/playback_style.h"
#include "render/result_set.h"
#include "reports/coverage_curve_svg.h"
#include "reports/html.h"
#include "reports/viewer_assets.h"

#include <atomic>
#include <cmath>
#include <thread>

namespace surecover::reports {
namespace {

namespace fs = std::filesystem;

std::string css_colour(const render::Colour& c) {
  const auto channel = [](double v) { return std::to_string(static_cast<int>(std::lround(v * 255))); };
  return "rgba(" + channel(c.r) + "," + channel(c.g) + "," + channel(c.b) + "," + fixed(c.a, 2) + ")";
}

// The scene colours for the script, as CSS variables: the same as the animation's.
std::string colour_variables() {
  using namespace render;
  const std::pair<const char*, Colour> vars[] = {
      {"--background", kBackground}, {"--uncovered", kUncovered},  {"--wall", kWall},
      {"--covered", kCoveredSoFar},  {"--step-region", kStepRegion}, {"--sweep", kSweep},
      {"--sweep-edge", kSweepEdge},  {"--states-before", kStatesBefore}, {"--states-after", kStatesAfter},
      {"--heading", kHeading},       {"--cone", kHeading.with_alpha(0.25)}};
  std::string out = ":root{";
  for (const auto& [name, colour] : vars) out += std::string(name) + ":" + css_colour(colour) + ";";
  return out + "}\n";
}

// JSON text safe inside <script type="application/json">: every '<' (only ever inside a
// string) as \u003c, so nothing in it can end or confuse the element ("</script>",
// "<!--").
std::string script_safe(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (const char c : json) {
    if (c == '<') out += "\\u003c";
    else out += c;
  }
  return out;
}

std::string grouped(double v, int decimals) {
  std::string text = fixed(v, decimals);
  const std::size_t dot = text.find('.');
  const std::string whole = text.substr(0, dot), rest = dot == std::string::npos ? "" : text.substr(dot);
  std::string out;
  for (std::size_t i = 0; i < whole.size(); ++i) {
    if (i > 0 && (whole.size() - i) % 3 == 0 && whole[i - 1] != '-') out += ',';
    out += whole[i];
  }
  return out + rest;
}

std::string key_item(const render::Colour& c, const std::string& label, bool line) {
  return "<li><span" + std::string(line ? " class=\"line\"" : "") + " style=\"background:" + css_colour(c) + "\"></span>" +
         escape_html(label) + "</li>\n";
}

}  // namespace

std::string viewer_html(const render::SavedPlan& plan, const ViewerData& data, const std::string& back_href) {
  const std::string theta = render::theta_text(plan.theta_max_deg);
  const std::string title = plan.map_name + ", \u03B8max = " + theta + "\u00B0";
  std::string out = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                    "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
                    "<title>" + escape_html("surecover viewer: " + title) + "</title>\n<style>\n" +
                    colour_variables() + std::string(viewer_style()) + "</style>\n</head>\n<body>\n";
  out += "<h1>" + escape_html(title) + ": the plan step by step</h1>\n";
  out += "<p>" + grouped(static_cast<double>(plan.steps.size()), 0) + " steps, plan length " + grouped(plan.plan_length, 1) +
         " m (nominal path); certainly covered at the end: " + fixed(100.0 * plan.ccr_area / plan.free_area, 2) +
         " % of W (" + fixed(plan.ccr_area, 2) + " of " + fixed(plan.free_area, 2) + " m\u00B2), robot radius " +
         io::format_double(plan.robot_radius) + " m.";
  if (!back_href.empty()) out += " <a href=\"" + escape_html(back_href) + "\">Back to the report</a>.";
  out += "</p>\n<noscript><p class=\"note\">The viewer needs JavaScript; the numbers are in plan.json.</p></noscript>\n";
  out += "<div class=\"viewer\">\n<div class=\"stage\"><div class=\"layers\"><canvas id=\"map\" aria-label=\"map of the plan\"></canvas>"
         "<canvas id=\"coverage-layer\"></canvas><canvas id=\"step-layer\"></canvas></div></div>\n"
         "<aside>\n<div class=\"controls\">\n"
         "<input type=\"range\" id=\"step-slider\" min=\"0\" max=\"0\" value=\"0\" aria-label=\"step\">\n"
         "<button id=\"back\" title=\"one step back (\u2190)\">\u25C0</button>"
         "<button id=\"play\" title=\"play or pause (space)\">Play</button>"
         "<button id=\"forward\" title=\"one step on (\u2192; shift: 1 % of the plan)\">\u25B6</button>\n"
         "<label>step <input type=\"number\" id=\"step-number\" min=\"0\" value=\"0\"></label>\n"
         "<label>speed <select id=\"speed\"><option value=\"1\">1 step/s</option><option value=\"10\">10 steps/s</option>"
         "<option value=\"100\">100 steps/s</option><option value=\"1000\">1,000 steps/s</option>"
         "<option value=\"10000\">10,000 steps/s</option></select></label>\n"
         "<label><input type=\"checkbox\" id=\"show-step\" checked> the current step</label>\n</div>\n";
  out += "<dl class=\"readout\">\n<dt>step</dt><dd id=\"step-text\"></dd>\n"
         "<dt>heading</dt><dd id=\"heading-text\"></dd>\n"
         "<dt>plan length</dt><dd id=\"length-text\"></dd>\n"
         "<dt>covered</dt><dd><output id=\"coverage\"></output><br><span class=\"note\" id=\"coverage-note\"></span></dd>\n"
         "</dl>\n";
  out += "<ul class=\"key\">\n" + key_item(render::kCoveredSoFar, "certainly covered so far", false) +
         key_item(render::kStepRegion, "certainly covered by this step (Theorem 1)", false) +
         key_item(render::kSweep, "its sweep: every path the heading error allows", false) +
         key_item(render::kHeading, "commanded heading and its error cone \u00B1\u03B8max", true) +
         key_item(render::kStatesBefore, "possible states before the step", true) +
         key_item(render::kStatesAfter, "possible states after it", true) + "</ul>\n";
  out += "<figure>\n" + coverage_curve_svg(data.curve, plan.plan_length, 420, 260) +
         "<figcaption>Certainly covered share of W against plan length, after each of " +
         std::to_string(data.block_steps.size()) + " blocks of steps; the marker follows the slider.</figcaption>\n"
         "</figure>\n";
  out += "<p class=\"note\">Coverage polygons are simplified for display (within " +
         fixed(100.0 * ViewerDataOptions{}.tolerance_per_size, 2) +
         " % of the map's size); the exact region is ccr.wkt. Open at a step with #step=K (add &amp;nostep to hide the step's layer).</p>\n</aside>\n</div>\n";
  out += "<script type=\"application/json\" id=\"plan-data\">" + script_safe(data.json) + "</script>\n";
  out += "<script>\n" + std::string(viewer_script()) + "</script>\n</body>\n</html>\n";
  return out;
}

fs::path write_run_viewer(const fs::path& run_dir, const std::string& back_href, const ViewerDataOptions& options) {
  const render::SavedPlan plan = render::read_saved_plan(run_dir);
  render::CoverageProgression progression(plan, 1, false);  // the viewer needs the areas only
  const ViewerData data = viewer_data(plan, progression, options);
  const fs::path file = run_dir / "viewer.html";
  io::write_file_atomically(file, viewer_html(plan, data, back_href));
  return file;
}

ViewerSummary write_run_viewers(const ResultInput& result, int threads, const ViewerDataOptions& options) {
  std::vector<fs::path> runs;
  for (const SummaryRow& row : result.summary.rows)
    if (row.ok()) runs.push_back(result.run_dir(row));
  std::vector<std::string> errors(runs.size());
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t i = next++; i < runs.size(); i = next++) {
      try {
        write_run_viewer(runs[i], "../../../index.html", options);
      } catch (const std::exception& e) {  // io::InputError, or geometry a page cannot show
        errors[i] = io::one_line(e.what());
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min<int>(threads, static_cast<int>(runs.size())); ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  ViewerSummary summary;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (!errors[i].empty()) throw io::InputError(errors[i]);
    summary.files.push_back(runs[i] / "viewer.html");
    std::error_code ec;
    summary.bytes += fs::file_size(summary.files.back(), ec);
  }
  return summary;
}

}  // namespace surecover::reports
