// Purpose: libFuzzer target for reading saved plans (validate::parse_claimed_plan, what
// `surecover validate` reads from plan.json and ccr.wkt). The input up to its first NUL byte
// is plan.json, the rest ccr.wkt ("MULTIPOLYGON EMPTY" when there is no NUL). Anything but
// io::InputError escaping is a finding.
#include "fuzz_support.h"
#include "io/input_error.h"
#include "validate/run_validation.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string s = surecover::fuzz::text(data, size);
  const std::size_t nul = s.find('\0');
  const std::string plan = s.substr(0, nul);
  const std::string ccr = nul == std::string::npos ? "MULTIPOLYGON EMPTY" : s.substr(nul + 1);
  try {
    surecover::validate::parse_claimed_plan(plan, ccr, "plan.json", "ccr.wkt");
  } catch (const surecover::io::InputError&) {
  }
  return 0;
}
