// Purpose: draws docs/performance_scaling.{svg,png}, graph-construction time against node
// count, from the CSV that graph_scaling writes (series,nodes,seconds), with a
// least-squares power-law fit per series (the exponent is printed and shown in the legend)
// and an n^1.5 reference line. Uses our own chart composer (render/line_chart.h).
//
// Usage: scaling_plot IN.csv OUT_STEM   (writes OUT_STEM.svg and OUT_STEM.png)
#include "render/figure_writer.h"
#include "render/line_chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace surecover::render;

// Least-squares slope of log y against log x.
double fit_exponent(const std::vector<std::pair<double, double>>& points) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(points.size());
  for (const auto& [x, y] : points) {
    const double lx = std::log(x), ly = std::log(y);
    sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: scaling_plot IN.csv OUT_STEM\n";
    return 2;
  }
  std::ifstream in(argv[1]);
  if (!in) {
    std::cerr << argv[1] << ": cannot read\n";
    return 1;
  }
  std::map<std::string, std::vector<std::pair<double, double>>> by_series;
  std::vector<std::string> order;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::stringstream fields(line);
    std::string name, nodes, seconds;
    if (!std::getline(fields, name, ',') || !std::getline(fields, nodes, ',') || !std::getline(fields, seconds, ','))
      continue;
    if (!by_series.count(name)) order.push_back(name);
    by_series[name].emplace_back(std::stod(nodes), std::stod(seconds));
  }
  LogLogChart chart{"Graph construction time against node count", "nodes", "graph construction (s)", {}};
  double x_min = INFINITY, x_max = 0, y_at_min = 0;
  for (const std::string& name : order) {
    auto points = by_series[name];
    std::sort(points.begin(), points.end());
    char label[160];
    if (points.size() >= 2) {
      const double k = fit_exponent(points);
      std::snprintf(label, sizeof label, "%s (fit n^%.2f)", name.c_str(), k);
      std::cout << name << ": exponent " << k << " over " << points.size() << " points\n";
    } else {
      std::snprintf(label, sizeof label, "%s", name.c_str());
    }
    if (points.front().first < x_min) x_min = points.front().first, y_at_min = points.front().second;
    x_max = std::max(x_max, points.back().first);
    chart.series.push_back({label, points, false});
  }
  if (x_max > x_min)
    chart.series.push_back({"n^1.5 (target)", {{x_min, y_at_min}, {x_max, y_at_min * std::pow(x_max / x_min, 1.5)}}, true});
  const LogLogChartFigure figure(std::move(chart), FigureSize{1600, 960});
  const std::string stem = argv[2];
  write_figure(figure, Format::kSvg, Backend::kCairo, 200.0, stem + ".svg");
  write_figure(figure, Format::kPng, Backend::kCairo, 200.0, stem + ".png");
  return 0;
}
