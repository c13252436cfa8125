// Purpose: libFuzzer target for batch configs (batch::parse_batch_config). Anything but
// io::InputError escaping is a finding.
#include "batch/batch_config.h"
#include "fuzz_support.h"
#include "io/input_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    surecover::batch::parse_batch_config(surecover::fuzz::text(data, size), "/fuzz/configs/config.yaml");
  } catch (const surecover::io::InputError&) {
  }
  return 0;
}
