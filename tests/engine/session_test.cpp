#include "teleop/engine/session.h"

#include <gtest/gtest.h>

#include <cstring>

#include "alloc_guard.h"
#include "builtin_registry.h"
#include "press_rig.h"
#include "session_run.h"

namespace teleop {
namespace {

const std::string kDemo = TELEOP_SOURCE_DIR "/resources/scenarios/ideal-wall-demo.yaml";

// Stylus: hold 0.5 s, ramp down to `depth` (device z) over 3 s, hold.
test::StylusScript press(double depth) {
  return [depth](double t) { return test::press_at(t, depth); };
}

const std::string kPressYaml = test::press_yaml(8);

struct RunResult {
  std::vector<TickRecord> records;
  Outcome outcome;
  MetricsSummary metrics;
};

RunResult run(const std::string& yaml, test::StylusScript script,
              const std::vector<std::string>& sets = {}) {
  const BlockRegistry reg = test::builtin_registry(std::move(script));
  const Scenario sc = load_scenario_text(yaml, "press.yaml", "/", sets, reg);
  Session s(sc, reg);
  RunResult r;
  r.records = test::tick_to_end(s);
  r.outcome = s.outcome();
  r.metrics = s.metrics().summary();
  return r;
}

// p_d ends 20 mm behind the wall surface (p_e = 0): f = K_eq (p_e - p_d), K_eq = KP Ke / (KP + Ke).
TEST(Session, QuasiStaticContactMatchesTheSeriesSpring) {
  const RunResult r = run(kPressYaml, press(-0.04));
  const TickRecord& last = r.records.back();
  const double k_eq = 500.0 * 2.0e4 / (500.0 + 2.0e4);
  EXPECT_NEAR(last.p_d[2], -0.02, 1e-9);
  EXPECT_NEAR(last.f_e[2], k_eq * 0.02, 1e-3 * k_eq * 0.02);
  EXPECT_LT(last.f_ee[2], 0.0);  // the board pushes back along -z of the tool-down EE frame
  EXPECT_EQ(last.contact_state, static_cast<int>(ContactState::kPenetration));
  EXPECT_EQ(r.outcome, Outcome::kSuccess);
  // the rendered force pushes the stylus back up, clamped to the device limit (3.3 N)
  EXPECT_GT(last.f_h[2], 0.0);
  EXPECT_LE(last.f_h[2], 3.3 + 1e-12);
}

TEST(Session, SaturationBoundsTheSteadyForceNearTheThreshold) {
  const RunResult r = run(kPressYaml, press(-0.07), {"controller.saturation.enabled=true"});
  const TickRecord& last = r.records.back();
  // Unsaturated this press would settle at K_eq * 0.05 = 24.4 N. With p_e taken as p_c at
  // activation (the paper's approximation) the bound is f_th (1 + K_eq / Ke) = 12.29 N.
  EXPECT_GT(last.f_e[2], 11.9);
  EXPECT_LT(last.f_e[2], 12.7);
  EXPECT_EQ(last.sat[2], 1);
  EXPECT_EQ(last.contact_state, static_cast<int>(ContactState::kSaturation));
  EXPECT_GE(r.metrics.saturation_activations, 1);
}

TEST(Session, SafetyStopHoldsTheRobotAndEndsTheRun) {
  const RunResult r = run(kPressYaml, press(-0.3), {"safety.force_limit=40"});
  EXPECT_EQ(r.outcome, Outcome::kSafetyStop);
  const TickRecord& last = r.records.back();
  EXPECT_TRUE(last.events & kEventSafetyStop);
  EXPECT_LT(r.records.size(), 8000u);
  EXPECT_LE(r.metrics.max_force_norm_N,
            40.0 + 487.8 * 0.3 / 3000.0 * 50);              // at most a few ticks past
  EXPECT_EQ(last.f_h[0] + last.f_h[1] + last.f_h[2], 0.0);  // no force rendered after the stop
}

TEST(Session, SameSeedSameLogDifferentSeedDifferentNoise) {
  const std::vector<std::string> noisy = {"remote.sensor.noise_std=0.2", "duration=2"};
  auto with_seed = [&](int seed) {
    auto sets = noisy;
    sets.push_back("seed=" + std::to_string(seed));
    return run(kPressYaml, press(-0.04), sets).records;
  };
  const auto a = with_seed(3), b = with_seed(3), c = with_seed(4);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(TickRecord)), 0);
  EXPECT_NE(std::memcmp(a.data(), c.data(), a.size() * sizeof(TickRecord)), 0);
}

// The whole chain -- replay device, mapping, both filters, admittance with saturation,
// virtualised feedback, ideal remote -- runs without a single heap allocation per tick.
TEST(Session, TickNeverAllocates) {
  const BlockRegistry reg = test::builtin_registry();
  for (const char* fb : {"virtual_spring_damper", "measured_cosh", "none"}) {
    const Scenario sc = load_scenario(kDemo, {std::string("feedback={plugin: ") + fb + "}"}, reg);
    Session s(sc, reg);
    TickRecord rec;
    for (int i = 0; i < 100; ++i) s.tick(rec);  // warm-up is allowed to touch lazily-init state
    test::AllocGuard guard;
    while (!s.finished()) s.tick(rec);
    EXPECT_EQ(guard.count(), 0u) << fb;
  }
}

TEST(Session, RejectedPluginParametersNameTheSection) {
  const BlockRegistry reg = test::builtin_registry();
  try {
    const Scenario sc = load_scenario_text("device: { plugin: replay }\n", "x.yaml", "/", {}, reg);
    Session s(sc, reg);
    FAIL() << "accepted a replay device without a file";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("device"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("file"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace teleop
