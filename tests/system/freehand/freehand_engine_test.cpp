// resources/scenarios/freehand.yaml through teleop::Session: the paper's human figures, and the
// same figures as the operator library's own run_freehand() reference.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "alloc_guard.h"
#include "freehand_registry.h"
#include "session_run.h"
#include "teleop/engine/session.h"
#include "teleop/operator/freehand.h"
#include "teleop/operator/simulated_operator.h"

namespace teleop {
namespace {

const std::string kScenario = TELEOP_SOURCE_DIR "/resources/scenarios/freehand.yaml";
constexpr double kHumanMean = -7.25;  // paper, freehand A-C-G, board-normal force (N)
constexpr double kHumanPeak = -12.16;

struct EngineRun {
  MetricsSummary m;
  Outcome outcome = Outcome::kRunning;
  double min_f_ee_z = 0.0;  ///< most negative EE z force
  double max_f_ee_z = 0.0;  ///< most positive EE z force (the board only pushes: <= 0)
  bool any_saturated = false;
};

EngineRun run_engine(std::uint64_t seed, std::vector<std::string> sets = {}) {
  const BlockRegistry reg = test::freehand_registry();
  sets.push_back("seed=" + std::to_string(seed));
  const Scenario sc = load_scenario(kScenario, sets, reg);
  Session s(sc, reg);
  EngineRun r;
  test::tick_to_end(s, [&](const TickRecord& rec) {
    r.min_f_ee_z = std::fmin(r.min_f_ee_z, rec.f_ee[2]);
    r.max_f_ee_z = std::fmax(r.max_f_ee_z, rec.f_ee[2]);
    r.any_saturated = r.any_saturated || rec.sat[0] || rec.sat[1] || rec.sat[2];
  });
  r.m = s.metrics().summary();
  r.outcome = s.outcome();
  return r;
}

op::FreehandResult run_reference(std::uint64_t seed) {
  ParamValues v = ParamValues::defaults(op::block_info().params);
  return op::run_freehand(v, seed);
}

class FreehandEngine : public ::testing::TestWithParam<std::uint64_t> {};

// Every operator of the population writes a finished, physical freehand trial through the
// engine (the population's median against the human is checked by tests/plugins/simulated_operator
// and by the batch's claims, resources/claims/paper.yaml).
TEST_P(FreehandEngine, EveryOperatorWritesOnTheBoard) {
  const EngineRun r = run_engine(GetParam());
  std::printf("seed %llu: engine mean %.3f N peak %.3f N over %lld contact samples\n",
              static_cast<unsigned long long>(GetParam()), r.m.mean_force_N, r.m.peak_force_N,
              static_cast<long long>(r.m.contact_samples));
  EXPECT_EQ(r.outcome, Outcome::kSuccess);
  ASSERT_GT(r.m.contact_samples, 3000);  // several seconds of writing at 1 kHz
  EXPECT_LT(r.m.mean_force_N, -3.0);     // within the population's pressing range
  EXPECT_GT(r.m.mean_force_N, -14.0);
  EXPECT_LE(r.max_f_ee_z, 0.0);  // pressing reads negative on EE z; the board never pulls
  EXPECT_FALSE(r.any_saturated);
  EXPECT_EQ(r.m.saturation_activations, 0);
}

// The typical operator (every trait at its most likely value) is the paper's human.
TEST(FreehandEngineRun, TheTypicalOperatorMatchesTheHumanWithinTenPercent) {
  std::vector<std::string> pin;
  for (const op::TraitSpec& t : op::trait_table()) {
    pin.push_back("device.population." + std::string(t.name) + "=[" + std::to_string(t.likely) +
                  ", " + std::to_string(t.likely) + ", " + std::to_string(t.likely) + "]");
  }
  const EngineRun r = run_engine(1, pin);
  EXPECT_NEAR(r.m.mean_force_N, kHumanMean, 0.1 * std::abs(kHumanMean));
  EXPECT_NEAR(r.m.peak_force_N, kHumanPeak, 0.1 * std::abs(kHumanPeak));
}

// The engine composition reproduces the library's own freehand loop (same operator, same board).
// The engine delivers the board force one tick late; the operator's freehand mode corrects its last
// step with it (docs/operator.md), leaving O((w dt)^2) and the tremor offset captured at
// engagement.
TEST_P(FreehandEngine, AgreesWithRunFreehand) {
  const EngineRun e = run_engine(GetParam());
  const op::FreehandResult f = run_reference(GetParam());
  std::printf(
      "seed %llu: run_freehand mean %.3f N peak %.3f N; engine - reference: %+.3f / %+.3f N\n",
      static_cast<unsigned long long>(GetParam()), f.mean_contact, f.peak,
      e.m.mean_force_N - f.mean_contact, e.m.peak_force_N - f.peak);
  EXPECT_NEAR(e.m.mean_force_N, f.mean_contact, 0.02 * std::abs(f.mean_contact));
  EXPECT_NEAR(e.m.peak_force_N, f.peak, 0.05 * std::abs(f.peak));
  EXPECT_NEAR(static_cast<double>(e.m.contact_samples), static_cast<double>(f.contact_samples),
              0.02 * static_cast<double>(f.contact_samples));
}

INSTANTIATE_TEST_SUITE_P(Seeds, FreehandEngine, ::testing::Values(1, 2, 3, 7, 42, 1234));

TEST(FreehandEngineRun, SameSeedSameFigures) {
  const EngineRun a = run_engine(9), b = run_engine(9), c = run_engine(10);
  EXPECT_EQ(a.m.mean_force_N, b.m.mean_force_N);
  EXPECT_EQ(a.m.peak_force_N, b.m.peak_force_N);
  EXPECT_NE(a.m.mean_force_N, c.m.mean_force_N);
}

TEST(FreehandEngineRun, TickNeverAllocates) {
  const BlockRegistry reg = test::freehand_registry();
  const Scenario sc = load_scenario(kScenario, {}, reg);
  Session s(sc, reg);
  TickRecord rec;
  std::size_t allocations = 0;
  while (!s.finished()) {
    test::AllocGuard guard;
    s.tick(rec);
    allocations += guard.count();
  }
  EXPECT_EQ(allocations, 0u);
}

}  // namespace
}  // namespace teleop
