// Purpose: the figures' colours: an ordered, colour-blind-safe ramp for theta_max (viridis)
// and a categorical set for environments (Okabe-Ito), plus the fixed scene colours.
#pragma once

#include "render/colour.h"

#include <cstddef>
#include <vector>

namespace surecover::render {

// Viridis at t in [0, 1] (0: dark purple, 1: yellow), interpolated between ten samples of
// the published colour map, rounded to 8-bit channels. Perceptually ordered and readable with every common colour-vision
// deficiency, and in grey scale.
Colour viridis(double t);

// `count` ordered colours for ascending theta_max, spread evenly over viridis from dark
// (smallest error) to light (largest); one colour gives the ramp's middle.
std::vector<Colour> ordered_colours(std::size_t count);

// One colour per theta_max of a result set, from ordered_colours(): the same theta has the
// same colour in every figure of the set.
class ThetaPalette {
 public:
  explicit ThetaPalette(std::vector<double> thetas);  // any order; duplicates dropped
  // Colour of the listed theta nearest to `theta_max_deg`.
  Colour colour(double theta_max_deg) const;
  const std::vector<double>& thetas() const { return thetas_; }

 private:
  std::vector<double> thetas_;  // ascending
  std::vector<Colour> colours_;
};

// Okabe-Ito categorical colours (colour-blind safe), cycling after eight; index 0 is blue.
Colour category_colour(std::size_t index);

// Fixed colours of the scene.
inline constexpr Colour kBackground = Colour::hex(0xFFFFFF);  // outside W and inside holes
inline constexpr Colour kUncovered = Colour::hex(0xDDDDDD);   // free space no plan covers
inline constexpr Colour kWall = Colour::hex(0x1A1A1A);        // walls and hole outlines
inline constexpr Colour kInk = Colour::hex(0x000000);         // text, axes, scale bar
inline constexpr Colour kGrid = Colour::hex(0xD0D0D0);        // chart grid lines
inline constexpr Colour kEnvelope = Colour::hex(0xD55E00);    // Theorem-2 envelope outline (vermillion)
inline constexpr Colour kPath = Colour::hex(0xCC3311, 0.3);   // nominal plan path, translucent
inline constexpr Colour kStart = Colour::hex(0xFFFFFF);       // start marker fill (black outline)

}  // namespace surecover::render
