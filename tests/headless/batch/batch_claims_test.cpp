// Claims files (app/headless/batch_claims.h): parsing with errors naming file, line and key, and
// each statistic and comparison against hand-computed values.
#include "batch_claims.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <utility>

namespace teleop::app {
namespace {

namespace fs = std::filesystem;

// One file per test and call: ctest runs the tests of this binary as parallel processes.
std::string write_file(const std::string& name, const std::string& text) {
  static int count = 0;
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path p =
      fs::path(::testing::TempDir()) / ("claims_" + std::string(info->name()) + "_" + name + "_" +
                                        std::to_string(++count) + ".yaml");
  std::ofstream(p) << text;
  return p.string();
}

TrialResult trial(const std::string& scenario, std::uint64_t seed, const std::string& outcome,
                  double md, double rms) {
  TrialResult r;
  r.scenario = scenario;
  r.seed = seed;
  r.trial = static_cast<int>(seed) - 1;
  r.outcome = outcome;
  r.metrics = {{"md_N", md}, {"hw_rms_distance_m", rms}};
  return r;
}

// B: md 30, 40, 10 (seeds 1-3), one chalk broken; C: md 4, 5, 12.
std::vector<TrialResult> batch() {
  return {trial("B-x", 1, "success", 30, 1.0), trial("B-x", 2, "chalk_broken", 40, 3.0),
          trial("B-x", 3, "success", 10, 2.0), trial("C-x", 1, "success", 4, 0.5),
          trial("C-x", 2, "success", 5, 0.6),  trial("C-x", 3, "success", 12, 0.7)};
}

const char* kHeader = "name: test\nscenarios: {B: B-x, C: C-x}\nreference: {B: {md_N: 54.88}}\n";

std::vector<ClaimResult> evaluate(const std::string& claims) {
  static std::vector<ClaimSet> keep;  // results point into the set
  keep.push_back(load_claims(write_file("eval", kHeader + std::string("claims:\n") + claims)));
  return evaluate_claims(keep.back(), batch());
}

TEST(Claims, MedianQuantileSpreadAndFraction) {
  const auto r = evaluate(
      "  - {text: med, value: {scenario: B, metric: md_N}, at_least: 30}\n"
      "  - {text: q, value: {scenario: B, metric: md_N, stat: quantile, q: 0.25}, below: 21}\n"
      "  - {text: spread, value: {scenario: C, metric: md_N, stat: spread, q: [0, 1]}, "
      "between: [8, 8]}\n"
      "  - {text: frac, value: {scenario: B, stat: fraction, outcomes: [chalk_broken, "
      "safety_stop]}, at_least: 0.34}\n");
  ASSERT_EQ(r.size(), 4u);
  EXPECT_DOUBLE_EQ(r[0].value, 30.0);  // median of 10, 30, 40
  EXPECT_TRUE(r[0].met);
  EXPECT_DOUBLE_EQ(r[1].value, 20.0);  // type-7 quantile 0.25 of 10, 30, 40
  EXPECT_TRUE(r[1].met);
  EXPECT_DOUBLE_EQ(r[2].value, 8.0);  // 12 - 4
  EXPECT_TRUE(r[2].met);
  EXPECT_NEAR(r[3].value, 1.0 / 3.0, 1e-12);
  EXPECT_FALSE(r[3].met);  // 0.333 < 0.34
  EXPECT_EQ(r[3].n, 3);
}

TEST(Claims, PairedByOperatorAndBoundsFromAnotherScenario) {
  const auto r = evaluate(
      "  - {text: paired, value: {scenario: C, metric: md_N, stat: paired, other: B}, "
      "at_least: 1}\n"
      "  - {text: rms, value: {scenario: C, metric: hw_rms_distance_m, successful: true}, "
      "at_most: {scenario: B, metric: hw_rms_distance_m, successful: true}}\n");
  // Seed 3: C 12 > B 10, so C is below B for 2 of 3 operators.
  EXPECT_NEAR(r[0].value, 2.0 / 3.0, 1e-12);
  EXPECT_FALSE(r[0].met);
  EXPECT_DOUBLE_EQ(r[1].value, 0.6);
  EXPECT_DOUBLE_EQ(r[1].bound, 1.5);  // B's successful trials: 1.0 and 2.0
  EXPECT_TRUE(r[1].met);
}

TEST(Claims, ApplyOnlyToBatchesRunningEveryScenario) {
  const ClaimSet set = load_claims(
      write_file("apply", kHeader + std::string("claims:\n  - {value: {scenario: B, metric: md_N}, "
                                                "at_least: 0}\n")));
  EXPECT_TRUE(claims_apply(set, {"C-x", "B-x", "freehand"}));
  EXPECT_FALSE(claims_apply(set, {"B-x"}));
  EXPECT_EQ(set.reference.at("B-x").at("md_N"), 54.88);
  const std::string js = claims_json(set, evaluate_claims(set, batch()));
  EXPECT_NE(js.find("\"met\": true"), std::string::npos);
  EXPECT_NE(js.find("\"B-x\": {\"md_N\": 54.88}"), std::string::npos);
}

void expect_error(const std::string& text, const std::string& where) {
  const std::string path = write_file("bad", text);
  try {
    load_claims(path);
    FAIL() << "accepted: " << text;
  } catch (const ClaimsError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find(where), std::string::npos) << msg;
  }
}

TEST(Claims, BadFilesNameTheLineAndKey) {
  // A file of kHeader and one claim, and what its error must name.
  const std::pair<const char*, const char*> bad_claims[] = {
      {"{value: {scenario: D, metric: md_N}, at_least: 1}", ":5:"},
      {"{value: {scenario: D, metric: md_N}, at_least: 1}", "claims[0].value.scenario"},
      {"{value: {scenario: B, metric: md_N}, at_lest: 1}", "claims[0].at_lest"},
      {"{value: {scenario: B, metric: md_N}}", "missing a comparison"},
      {"{value: {scenario: B, metric: md_N, stat: mode}, at_least: 1}", "claims[0].value.stat"},
      {"{value: {scenario: B, stat: fraction}, at_least: x}", "claims[0].value.outcomes"},
  };
  for (const auto& [claim, where] : bad_claims)
    expect_error(kHeader + std::string("claims:\n  - ") + claim + "\n", where);
  expect_error("name: [unclosed\n", ":1:");
  EXPECT_THROW(load_claims("/nonexistent/claims.yaml"), ClaimsError);
}

}  // namespace
}  // namespace teleop::app
