// Purpose: libFuzzer target for our YAML map format (io::parse_yaml_map): YAML, keys, types,
// units, coordinates and the validation of W. Anything but io::InputError escaping is a
// finding (the plan command would report it as an internal error, exit 3).
#include "fuzz_support.h"
#include "io/input_error.h"
#include "io/map_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    surecover::io::parse_yaml_map(surecover::fuzz::text(data, size), "fuzz.yaml");
  } catch (const surecover::io::InputError&) {
  }
  return 0;
}
