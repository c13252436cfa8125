// Purpose: segment layers (Section VI-A) and their placement along the faces of dC.
#pragma once

#include "planner/cspace/configuration_space.h"

#include <vector>

namespace surecover {

struct Layer {
  double length = 1.0;      // l: segment length, metres (> 0)
  double max_offset = 0.5;  // o_max: largest spacing between segment starts, metres (> 0)
};

// Table I of the paper.
std::vector<Layer> table_one_layers();

// A graph node: possible states [p, q] on primitive `face` of dC, p -> q along its
// direction. `face` is a ConfigurationSpace::primitive_id: a face, or an arc after the
// faces (the states are then the sub-arc from p to q, see safe_action.h).
struct Node {
  Vec2 p;
  Vec2 q;
  int face = -1;
  int layer = -1;
  double start = 0.0;   // arc length of p from the primitive's start, metres
  double length = 0.0;  // arc length from p to q, metres (on a face |q - p|)
};

// Places every layer on every face at least as long as the layer: starts spaced
// o = (l_f - l) / ceil((l_f - l) / o_max) so the last segment ends at the face's end.
// Nodes come face by face, then layer by layer, then along the face.
std::vector<Node> place_layers(const ConfigurationSpace& cspace, const std::vector<Layer>& layers);

}  // namespace surecover
