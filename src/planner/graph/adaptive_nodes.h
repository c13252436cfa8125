// Purpose: the adaptive graph's node placement, one mechanism per function, each measured
// on its own (docs/PLANNER.md):
//  - face segments: faces shorter than the smallest layer carry no layer node; they get the
//    whole face, its halves and its quarters (none shorter than the shortest segment);
//  - corner segments: where two faces meet at a vertex of C (the robot wedged in a corner
//    of W), short segments ending at the vertex on both faces: bounces into a corner shrink
//    the possible states towards it, so these are where the robot relocalises;
//  - gap segments: for an opening of C narrower than the largest layer (a door, an aisle
//    between two obstacles), the stretch of a facing wall from which a heading's whole
//    cone passes the opening (its backprojection), so that edges through it exist;
//  - landing segments: the possible-state segment a safe action really produces (its
//    image), as a node of its own when no node holds it snugly, rounded outwards to a
//    canonical grid so that nearby images share a node.
#pragma once

#include "planner/graph/layers.h"
#include "planner/cspace/ray_shooter.h"

#include <cstddef>
#include <vector>

namespace surecover {

std::vector<Node> face_segments(const ConfigurationSpace& cspace, double shorter_than, double min_segment);

std::vector<Node> corner_segments(const ConfigurationSpace& cspace, double min_segment);

// Gap segments: openings of C between two arcs (W's convex corners: door jambs, obstacle
// corners), or an arc and a face, at most `max_width` metres wide (in C: the robot's centre
// passes through them); from each side, at headings 0, +-15, +-30 and +-45 degrees off the
// opening's normal, the part of every face from which both extremal rays (heading +-
// theta_max, radians) cross the opening, when it is at least `min_segment` long and the
// central ray from its middle reaches the opening. Not held snugly (1.5 times its length)
// by a node of `nodes` or by one returned before it; narrowest openings first.
// Deterministic.
std::vector<Node> gap_segments(const RayShooter& rays, const std::vector<Node>& nodes, double theta_max,
                               double min_segment, double max_width);

// True for a node that a landing round placed (on a face or an arc), false for the layers
// and the face, corner and gap segments.
bool is_landing_node(const Node& node);
// True for a gap segment.
bool is_gap_node(const Node& node);
// True for the nodes placed before the landing rounds: the layers, face and corner segments.
bool is_initial_node(const Node& node);

struct LandingSettings {
  double theta_max = 0.0;     // radians
  double min_segment = 0.02;  // metres: images are widened to at least this
  // An image needs no node of its own when a node on its face holds it and is at most this
  // many times its length.
  double snug = 1.5;
  std::size_t max_new = 0;    // at most this many new nodes on faces
  std::size_t max_new_on_arcs = 0;  // and at most this many on arcs (0: images on arcs are skipped)
  int threads = 1;
};

// Landing segments of safe actions from nodes[sources_begin, nodes.size()), headings
// theta_max / 2 apart over every direction into C. Returns the new nodes (not yet in
// `nodes`), most precise first: ranked by how much shorter than the snuggest node already
// holding them they are. None of them is held snugly (within `snug` times its length) by a
// node of `nodes` or by one returned before it. Deterministic.
std::vector<Node> landing_segments(const RayShooter& rays, const std::vector<Node>& nodes,
                                   std::size_t sources_begin, const LandingSettings& settings);

}  // namespace surecover
