// Purpose: ROS map_server YAML metadata (yaml-cpp) and the pixel classification of its image.
#include "io/ros_map.h"

#include "io/input_error.h"
#include "io/raster_image.h"
#include "io/yaml_errors.h"

#include <cmath>
#include <set>

namespace surecover::io {
namespace {

double number(const std::string& origin, const YAML::Node& node, const std::string& key) {
  double value = 0.0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, value))
    fail_at(origin, node, key, "expected a number");
  if (!std::isfinite(value)) fail_at(origin, node, key, "must be finite");
  return value;
}

const YAML::Node& required(const std::string& origin, const YAML::Node& root, const YAML::Node& node,
                           const std::string& key) {
  if (!node || node.IsNull()) fail_at(origin, root, key, "required key of a ROS map file is missing");
  return node;
}

}  // namespace

bool is_ros_map_yaml(const std::string& text) {
  try {
    const YAML::Node root = YAML::Load(text);
    return root.IsMap() && root["image"];
  } catch (const YAML::Exception&) {
    return false;
  }
}

RosMapMetadata parse_ros_map_yaml(const std::string& text, const std::filesystem::path& path) {
  const std::string origin = path.string();
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(located_message(origin, line_of(e.mark), column_of(e.mark), "", e.msg));
  }
  if (!root.IsMap()) fail_at(origin, root, "", "expected a YAML mapping (a ROS map file)");
  std::set<std::string> seen;
  for (const auto& kv : root)
    if (kv.first.IsScalar() && !seen.insert(kv.first.Scalar()).second)
      fail_at(origin, kv.first, kv.first.Scalar(), "duplicate key");
  RosMapMetadata m;

  const YAML::Node image = required(origin, root, root["image"], "image");
  if (!image.IsScalar() || image.Scalar().empty()) fail_at(origin, image, "image", "expected the image file's name");
  m.image = image.Scalar();
  if (m.image.is_relative()) m.image = path.parent_path() / m.image;

  const YAML::Node resolution = required(origin, root, root["resolution"], "resolution");
  m.resolution = number(origin, resolution, "resolution");
  if (!(m.resolution > 0.0)) fail_at(origin, resolution, "resolution", "must be a positive number of metres per pixel");

  const YAML::Node pose = required(origin, root, root["origin"], "origin");
  if (!pose.IsSequence() || pose.size() != 3) fail_at(origin, pose, "origin", "expected [x, y, yaw]");
  m.origin = {number(origin, pose[0], "origin"), number(origin, pose[1], "origin")};
  m.yaw = number(origin, pose[2], "origin");

  const YAML::Node occupied = required(origin, root, root["occupied_thresh"], "occupied_thresh");
  m.occupied_thresh = number(origin, occupied, "occupied_thresh");
  const YAML::Node free = required(origin, root, root["free_thresh"], "free_thresh");
  m.free_thresh = number(origin, free, "free_thresh");
  if (m.occupied_thresh < 0.0 || m.occupied_thresh > 1.0) fail_at(origin, occupied, "occupied_thresh", "must be in [0, 1]");
  if (m.free_thresh < 0.0 || m.free_thresh > 1.0) fail_at(origin, free, "free_thresh", "must be in [0, 1]");
  if (!(m.free_thresh < m.occupied_thresh)) fail_at(origin, free, "free_thresh", "must be smaller than occupied_thresh");

  if (const YAML::Node negate = root["negate"]; negate && !negate.IsNull()) {
    int as_int = 0;
    bool as_bool = false;
    if (negate.IsScalar() && YAML::convert<int>::decode(negate, as_int) && (as_int == 0 || as_int == 1))
      m.negate = as_int == 1;
    else if (negate.IsScalar() && YAML::convert<bool>::decode(negate, as_bool))
      m.negate = as_bool;
    else
      fail_at(origin, negate, "negate", "expected 0, 1, true or false");
  }
  if (const YAML::Node mode = root["mode"]; mode && !mode.IsNull()) {
    const std::string s = mode.IsScalar() ? mode.Scalar() : "";
    if (s == "trinary") m.mode = RosMapMetadata::Mode::kTrinary;
    else if (s == "scale") m.mode = RosMapMetadata::Mode::kScale;
    else if (s == "raw") m.mode = RosMapMetadata::Mode::kRaw;
    else fail_at(origin, mode, "mode", "expected trinary, scale or raw");
  }
  return m;
}

OccupancyGrid read_ros_map(const RosMapMetadata& m) {
  const RasterImage image = read_raster_image(m.image);
  OccupancyGrid grid;
  grid.width = image.width;
  grid.height = image.height;
  grid.cell_size = m.resolution;
  grid.origin = m.origin;
  grid.yaw = m.yaw;
  grid.free.assign(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height), 0);
  for (int r = 0; r < image.height; ++r) {
    for (int c = 0; c < image.width; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * image.width + c;  // image row r (top-down)
      const double colour = image.colour[i];
      const double alpha = image.has_alpha ? image.alpha[i] : 1.0;
      bool free = false;
      switch (m.mode) {
        case RosMapMetadata::Mode::kTrinary: {
          const double shade = image.has_alpha ? (3.0 * colour + alpha) / 4.0 : colour;
          const double occ = m.negate ? shade : 1.0 - shade;
          free = occ < m.free_thresh;
          break;
        }
        case RosMapMetadata::Mode::kScale: {
          const double occ = m.negate ? colour : 1.0 - colour;
          free = alpha >= 1.0 && occ < m.free_thresh;
          break;
        }
        case RosMapMetadata::Mode::kRaw: {
          const double value = std::round(colour * 255.0);
          free = value <= 100.0 && value / 100.0 < m.free_thresh;
          break;
        }
      }
      const std::size_t cell = static_cast<std::size_t>(image.height - 1 - r) * image.width + c;
      grid.free[cell] = free ? 1 : 0;
    }
  }
  return grid;
}

}  // namespace surecover::io
