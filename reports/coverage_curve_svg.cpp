// Purpose: the coverage-against-plan-length chart as SVG text.
#include "reports/coverage_curve_svg.h"

#include "render/nice_numbers.h"
#include "render/playback_style.h"
#include "reports/html.h"

#include <algorithm>
#include <cmath>

namespace surecover::reports {
namespace {

std::string num(double v) { return fixed(v, 1); }

std::string hex(const render::Colour& c) {
  static const char* digits = "0123456789ABCDEF";
  std::string out = "#";
  for (const double channel : {c.r, c.g, c.b}) {
    const int v = static_cast<int>(std::lround(channel * 255));
    out += digits[v >> 4];
    out += digits[v & 15];
  }
  return out;
}

// "12,000" style labels for metres; the step decides the decimals.
std::string length_label(double value, double step) {
  std::string text = render::tick_label(value, step);
  const std::size_t dot = text.find('.');
  std::string whole = text.substr(0, dot), rest = dot == std::string::npos ? "" : text.substr(dot);
  std::string grouped;
  for (std::size_t i = 0; i < whole.size(); ++i) {
    if (i > 0 && (whole.size() - i) % 3 == 0) grouped += ',';
    grouped += whole[i];
  }
  return grouped + rest;
}

}  // namespace

std::string coverage_curve_svg(const std::vector<std::pair<double, double>>& points, double plan_length, int width,
                               int height) {
  const double left = 52, right = width - 14.0, top = 12, bottom = height - 40.0;
  const double x_max = plan_length > 0 ? plan_length : 1.0;
  const auto px = [&](double x) { return left + (right - left) * std::clamp(x / x_max, 0.0, 1.0); };
  const auto py = [&](double ratio) { return bottom - (bottom - top) * std::clamp(ratio, 0.0, 1.0); };
  std::string out = "<svg id=\"chart\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(width) +
                    "\" height=\"" + std::to_string(height) + "\" viewBox=\"0 0 " + std::to_string(width) + " " +
                    std::to_string(height) + "\" role=\"img\" aria-label=\"coverage against plan length\"" +
                    " data-x-max=\"" + escape_html(fixed(x_max, 6)) + "\" data-left=\"" + num(left) +
                    "\" data-right=\"" + num(right) + "\" data-top=\"" + num(top) + "\" data-bottom=\"" + num(bottom) +
                    "\" font-size=\"11\">\n";
  // Grid and ticks: coverage every 20 %, length at round steps.
  for (int p = 0; p <= 100; p += 20) {
    const double y = py(p / 100.0);
    out += "<line x1=\"" + num(left) + "\" y1=\"" + num(y) + "\" x2=\"" + num(right) + "\" y2=\"" + num(y) +
           "\" stroke=\"#D0D0D0\"/><text x=\"" + num(left - 5) + "\" y=\"" + num(y + 4) +
           "\" text-anchor=\"end\">" + std::to_string(p) + "</text>\n";
  }
  const double step = render::nice_step(x_max / 5.0);
  for (double x = 0.0; x <= x_max * (1 + 1e-9); x += step) {
    const double X = px(x);
    out += "<line x1=\"" + num(X) + "\" y1=\"" + num(top) + "\" x2=\"" + num(X) + "\" y2=\"" + num(bottom) +
           "\" stroke=\"#D0D0D0\"/><text x=\"" + num(X) + "\" y=\"" + num(bottom + 15) + "\" text-anchor=\"middle\">" +
           escape_html(length_label(x, step)) + "</text>\n";
  }
  out += "<rect x=\"" + num(left) + "\" y=\"" + num(top) + "\" width=\"" + num(right - left) + "\" height=\"" +
         num(bottom - top) + "\" fill=\"none\" stroke=\"#000\"/>\n";
  out += "<text x=\"" + num((left + right) / 2) + "\" y=\"" + num(height - 6.0) +
         "\" text-anchor=\"middle\">plan length (m)</text>\n";
  out += "<text transform=\"translate(12 " + num((top + bottom) / 2) +
         ") rotate(-90)\" text-anchor=\"middle\">certainly covered (% of W)</text>\n";
  std::string line;
  for (const auto& [x, ratio] : points) {
    if (!line.empty()) line += ' ';  // appended piecewise: GCC 12 warns falsely on " " + string
    line += num(px(x));
    line += ',';
    line += num(py(ratio));
  }
  out += "<polyline points=\"" + line + "\" fill=\"none\" stroke=\"#000\" stroke-width=\"1.5\"/>\n";
  out += "<line id=\"chart-now\" x1=\"" + num(left) + "\" y1=\"" + num(top) + "\" x2=\"" + num(left) + "\" y2=\"" +
         num(bottom) + "\" stroke=\"" + hex(render::kStatesAfter) + "\"/>\n";
  out += "<circle id=\"chart-marker\" cx=\"" + num(left) + "\" cy=\"" + num(bottom) + "\" r=\"4\" fill=\"" +
         hex(render::kStatesAfter) + "\"/>\n";
  return out + "</svg>\n";
}

}  // namespace surecover::reports
