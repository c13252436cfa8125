// Purpose: libFuzzer target for ROS map_server metadata (io::parse_ros_map_yaml and the
// format sniffing io::is_ros_map_yaml). Anything but io::InputError escaping is a finding.
#include "fuzz_support.h"
#include "io/input_error.h"
#include "io/ros_map.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string s = surecover::fuzz::text(data, size);
  surecover::io::is_ros_map_yaml(s);
  try {
    surecover::io::parse_ros_map_yaml(s, "/fuzz/maps/map.yaml");
  } catch (const surecover::io::InputError&) {
  }
  return 0;
}
