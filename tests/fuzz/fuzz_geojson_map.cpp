// Purpose: libFuzzer target for GeoJSON maps (io::parse_geojson_map) and their validation as
// W, as io::read_map does for a .geojson file. Anything but io::InputError escaping is a
// finding.
#include "fuzz_support.h"
#include "io/geojson_map.h"
#include "io/input_error.h"
#include "io/map_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace surecover;
  const std::string s = fuzz::text(data, size);
  io::looks_like_json(s);
  try {
    io::parse_geojson_map(s, "fuzz.geojson");
  } catch (const io::InputError&) {
  }
  try {
    io::read_map(fuzz::scratch_file("map.geojson", data, size));
  } catch (const io::InputError&) {
  }
  return 0;
}
