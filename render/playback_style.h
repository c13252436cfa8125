// Purpose: the colours of a plan played back, shared by the animation's frames and the
// report's step viewer so both show the same layers the same way (Okabe-Ito colours,
// colour-blind safe, on the scene colours of palette.h).
#pragma once

#include "render/colour.h"

namespace surecover::render {

inline constexpr Colour kCoveredSoFar = Colour::hex(0x0072B2);      // certainly covered so far (blue)
inline constexpr Colour kStepRegion = Colour::hex(0x56B4E9, 0.75);  // region the current step covers (sky blue)
inline constexpr Colour kSweep = Colour::hex(0xE69F00, 0.35);       // the current step's sweep of possible paths (orange)
inline constexpr Colour kSweepEdge = Colour::hex(0xE69F00);         // its extremal paths
inline constexpr Colour kStatesBefore = Colour::hex(0x000000);      // possible states before the step
inline constexpr Colour kStatesAfter = Colour::hex(0xD55E00);       // possible states after it (vermillion)
inline constexpr Colour kHeading = Colour::hex(0xCC79A7);           // commanded heading and its error cone (purple)

}  // namespace surecover::render
