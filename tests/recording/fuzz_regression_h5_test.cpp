// Every input fuzz_replay_h5 ever crashed on (tests/fuzz/regressions/replay_h5/) still holds the
// target's property, and the HDF5 reader names the dataset of a bad event value.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "fuzz_replay_h5.h"

namespace teleop {
namespace {

namespace fs = std::filesystem;

std::string temp_path() {
  return (fs::temp_directory_path() / ("fuzz_regression_h5." + std::to_string(getpid()) + ".h5"))
      .string();
}

// fuzz_replay_h5's property on the bytes of `input`: "" when it holds, else what failed.
std::string check_file(const fs::path& input) {
  std::ifstream in(input, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), {}};
  return fuzz::check_replay_h5_input(reinterpret_cast<const std::uint8_t*>(bytes.data()),
                                     bytes.size(), temp_path());
}

TEST(FuzzRegressions, ReplayH5) {
  const fs::path dir = fs::path(TELEOP_SOURCE_DIR) / "tests/fuzz/regressions/replay_h5";
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (!e.is_regular_file() || e.path().filename() == "README.md") continue;
    EXPECT_EQ(check_file(e.path()), "") << e.path();
    ++n;
  }
  EXPECT_GT(n, 0);
}

TEST(FuzzRegressions, ReplayH5SeedCorpusHoldsTheProperty) {
  const fs::path dir = fs::path(TELEOP_SOURCE_DIR) / "tests/fuzz/corpus/replay_h5";
  for (const auto& e : fs::directory_iterator(dir)) {
    EXPECT_EQ(check_file(e.path()), "") << e.path();
  }
}

}  // namespace
}  // namespace teleop
