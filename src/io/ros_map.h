// Purpose: ROS map_server maps: the YAML metadata file and its image, read into an
// occupancy grid with map_server's semantics.
#pragma once

#include "io/occupancy_grid.h"

#include <filesystem>
#include <string>

namespace surecover::io {

// map_server's metadata (the YAML keys of the same names).
struct RosMapMetadata {
  std::filesystem::path image;  // resolved: relative paths are taken from the YAML's folder
  double resolution = 0.0;      // metres per pixel (> 0)
  Vec2 origin{0.0, 0.0};        // pose of the lower-left pixel's lower-left corner, metres
  double yaw = 0.0;             // radians
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  enum class Mode { kTrinary, kScale, kRaw } mode = Mode::kTrinary;
};

// True when `text` is a YAML mapping with an `image` key (how a ROS map file is told from
// our YAML map format). Malformed YAML gives false.
bool is_ros_map_yaml(const std::string& text);

// Parses the metadata; `origin` names the file in messages and gives the folder relative
// image paths start from. Keys: image, resolution, origin [x, y, yaw] (required),
// occupied_thresh, free_thresh (required), negate (0/1 or bool, default 0), mode (trinary,
// scale or raw, default trinary); other keys are ignored, as map_server does. Throws
// InputError "FILE:LINE:COL: KEY: problem".
RosMapMetadata parse_ros_map_yaml(const std::string& text, const std::filesystem::path& origin);

// Classifies the image's pixels. A cell is free when map_server would publish it as free
// (occupancy 0), every other cell (occupied, unknown, in between) counts as obstacle:
// with shade the mean of the colour channels in [0, 1] (in trinary mode averaged with the
// opacity when the image has alpha, as map_server does) and occ = negate ? shade : 1 - shade,
//   trinary: free when occ < free_thresh;
//   scale:   free when the pixel is opaque and occ < free_thresh;
//   raw:     the pixel value round(255 shade) is the occupancy in percent (0..100; larger
//            values are unknown); free when value / 100 < free_thresh.
// Image rows run top-down, grid rows bottom-up. Throws InputError for image errors.
OccupancyGrid read_ros_map(const RosMapMetadata& metadata);

}  // namespace surecover::io
