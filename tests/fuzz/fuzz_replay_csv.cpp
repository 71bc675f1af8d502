// libFuzzer target: the replay device's stylus CSV reader. Properties: fuzz_checks.h. Any failed
// property, crash or sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "fuzz_checks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string why =
      teleop::fuzz::check_replay_csv_text(std::string(reinterpret_cast<const char*>(data), size));
  if (!why.empty()) {
    std::fprintf(stderr, "fuzz_replay_csv: %s\n", why.c_str());
    std::abort();
  }
  return 0;
}
