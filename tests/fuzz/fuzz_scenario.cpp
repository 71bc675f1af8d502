// libFuzzer target: the scenario loader (YAML -> validated Scenario) with the built-in blocks.
// Properties: fuzz_checks.h. Any failed property, crash or sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "builtin_registry.h"
#include "fuzz_checks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const teleop::BlockRegistry registry = teleop::test::builtin_registry();
  const std::string why = teleop::fuzz::check_scenario_text(
      std::string(reinterpret_cast<const char*>(data), size), registry);
  if (!why.empty()) {
    std::fprintf(stderr, "fuzz_scenario: %s\n", why.c_str());
    std::abort();
  }
  return 0;
}
