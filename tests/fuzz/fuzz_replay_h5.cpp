// libFuzzer target: the replay device's HDF5 episode reader; the generator and the property are
// in fuzz_replay_h5.h. Any failed property, crash or sanitizer report is a finding.
#include "fuzz_replay_h5.h"

#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // A file in memory (/dev/shm) where there is one: the reader opens a path.
  static const std::string path = std::string(access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp") +
                                  "/fuzz_replay_h5." + std::to_string(getpid()) + ".h5";
  const std::string why = teleop::fuzz::check_replay_h5_input(data, size, path);
  if (!why.empty()) {
    std::fprintf(stderr, "fuzz_replay_h5: %s\n", why.c_str());
    std::abort();
  }
  return 0;
}
