// Every input the fuzzers ever crashed on (tests/fuzz/regressions/<target>/) still holds the
// fuzz targets' properties (tests/fuzz/fuzz_checks.h). docs/reliability.md.
#include <gtest/gtest.h>

#include <filesystem>

#include "builtin_registry.h"
#include "file_text.h"
#include "fuzz_checks.h"

namespace teleop {
namespace {

namespace fs = std::filesystem;
using test::file_text;

std::vector<fs::path> inputs(const char* target) {
  std::vector<fs::path> out;
  const fs::path dir = fs::path(TELEOP_SOURCE_DIR) / "tests/fuzz/regressions" / target;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().filename() != "README.md") out.push_back(e.path());
  return out;
}

TEST(FuzzRegressions, Scenario) {
  const BlockRegistry reg = test::builtin_registry();
  for (const auto& p : inputs("scenario"))
    EXPECT_EQ(fuzz::check_scenario_text(file_text(p), reg), "") << p;
}

TEST(FuzzRegressions, ReplayCsv) {
  for (const auto& p : inputs("replay_csv"))
    EXPECT_EQ(fuzz::check_replay_csv_text(file_text(p)), "") << p;
}

}  // namespace
}  // namespace teleop
