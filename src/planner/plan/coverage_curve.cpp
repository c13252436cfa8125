// Purpose: nominal step lengths and the coverage-against-length curve.
#include "planner/plan/coverage_curve.h"

#include <algorithm>

namespace surecover {

std::vector<double> nominal_step_lengths(const RayShooter& rays, const Vec2& start, const std::vector<double>& headings) {
  std::vector<double> lengths(headings.size(), 0.0);
  Vec2 x = start;
  for (std::size_t i = 0; i < headings.size(); ++i) {
    const auto hit = rays.shoot(x, headings[i]);
    if (!hit) break;
    lengths[i] = hit->distance;
    x = hit->point;
  }
  return lengths;
}

std::vector<double> covered_after_steps(CoverageTracker tracker, const std::vector<StepRegion>& regions,
                                        const std::vector<bool>& first_time, double sample_area) {
  std::vector<double> covered(regions.size());
  for (std::size_t i = 0; i < regions.size(); ++i) {
    if (first_time[i]) tracker.add(regions[i]);
    covered[i] = static_cast<double>(tracker.covered_samples()) * sample_area;
  }
  return covered;
}

CoverageProgress coverage_progress(const std::vector<double>& lengths, const std::vector<double>& covered_after) {
  CoverageProgress progress;
  const std::size_t n = std::min(lengths.size(), covered_after.size());
  if (n == 0) return progress;
  std::vector<double> length_after(n);
  double length = 0.0;
  for (std::size_t i = 0; i < n; ++i) length_after[i] = length += lengths[i];
  const double final_covered = covered_after[n - 1];
  const auto length_to = [&](double share) {
    for (std::size_t i = 0; i < n; ++i)
      if (covered_after[i] >= share * final_covered) return length_after[i];
    return length_after.back();
  };
  progress.length_to_90 = length_to(0.9);
  progress.length_to_99 = length_to(0.99);
  // Points evenly spaced in length (the last step of each share), and the end.
  const double spacing = length > 0.0 ? length / static_cast<double>(kCurvePoints) : 1.0;
  double next = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (length_after[i] >= next || i + 1 == n) {
      progress.curve.push_back({i + 1, length_after[i], covered_after[i]});
      while (next <= length_after[i]) next += spacing;
    }
  }
  return progress;
}

}  // namespace surecover
