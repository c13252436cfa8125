// Purpose: marker shapes as outlines, shared by every backend so markers look the same.
#pragma once

#include "render/canvas.h"

namespace surecover::render {

// Closed outline (open ring) of a marker `size` units across, centred on `centre`; areas
// are balanced so shapes of one size look equally heavy. Circles use enough vertices to
// look round at any size.
Path marker_outline(Point centre, MarkerShape shape, double size);

}  // namespace surecover::render
