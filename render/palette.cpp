// Purpose: viridis sampling and the Okabe-Ito set.
#include "render/palette.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace surecover::render {
namespace {

// viridis at t = 0, 1/9, ..., 1 (the ten-colour sampling of the colour map).
constexpr std::array<std::uint32_t, 10> kViridis = {0x440154, 0x482878, 0x3E4A89, 0x31688E, 0x26828E,
                                                    0x1F9E89, 0x35B779, 0x6DCD59, 0xB4DE2C, 0xFDE725};

// Okabe & Ito (2008), black last.
constexpr std::array<std::uint32_t, 8> kOkabeIto = {0x0072B2, 0xE69F00, 0x009E73, 0xD55E00,
                                                    0xCC79A7, 0x56B4E9, 0xF0E442, 0x000000};

}  // namespace

Colour viridis(double t) {
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0);
  const double x = t * (kViridis.size() - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(x), kViridis.size() - 2);
  const double f = x - static_cast<double>(i);
  const Colour a = Colour::hex(kViridis[i]);
  const Colour b = Colour::hex(kViridis[i + 1]);
  // Rounded to 8 bits: every backend then stores exactly the same pixel value.
  const auto mix = [f](double u, double v) { return std::round((u + (v - u) * f) * 255.0) / 255.0; };
  return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b), 1.0};
}

std::vector<Colour> ordered_colours(std::size_t count) {
  std::vector<Colour> out;
  out.reserve(count);
  for (std::size_t i = 0; i < count; ++i)
    out.push_back(viridis(count == 1 ? 0.5 : static_cast<double>(i) / static_cast<double>(count - 1)));
  return out;
}

ThetaPalette::ThetaPalette(std::vector<double> thetas) : thetas_(std::move(thetas)) {
  std::sort(thetas_.begin(), thetas_.end());
  thetas_.erase(std::unique(thetas_.begin(), thetas_.end()), thetas_.end());
  colours_ = ordered_colours(thetas_.size());
}

Colour ThetaPalette::colour(double theta_max_deg) const {
  if (thetas_.empty()) return viridis(0.5);
  std::size_t best = 0;
  for (std::size_t i = 1; i < thetas_.size(); ++i)
    if (std::fabs(thetas_[i] - theta_max_deg) < std::fabs(thetas_[best] - theta_max_deg)) best = i;
  return colours_[best];
}

Colour category_colour(std::size_t index) { return Colour::hex(kOkabeIto[index % kOkabeIto.size()]); }

}  // namespace surecover::render
