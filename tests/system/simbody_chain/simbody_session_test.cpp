#include <gtest/gtest.h>

#include <cstring>

#include "builtin_registry.h"
#include "session_run.h"
#include "teleop/engine/session.h"
#include "teleop/remote_simbody_arm/remote_simbody_arm.h"

namespace teleop {
namespace {

const std::string kDemo = TELEOP_SOURCE_DIR "/resources/scenarios/simbody-wall-demo.yaml";

struct Result {
  std::vector<TickRecord> records;
  Outcome outcome;
  MetricsSummary metrics;
  int events_safety = 0;
};

// Runs the Simbody demo scenario with the stylus replaced by `script` (device frame: z is the
// board normal toward the operator, so pushing into the board is -z).
Result run(test::StylusScript script, std::vector<std::string> sets) {
  BlockRegistry reg = test::builtin_registry(std::move(script));
  reg.add(remote_simbody_arm::block_info(), RemoteFactoryFn(remote_simbody_arm::create));
  sets.insert(sets.begin(), "device={plugin: scripted}");
  const Scenario sc = load_scenario(kDemo, sets, reg);
  Session s(sc, reg);
  Result r;
  r.records = test::tick_to_end(s);
  r.outcome = s.outcome();
  r.metrics = s.metrics().summary();
  for (int i = 0; i < s.event_count(); ++i) r.events_safety += s.event(i).kind == kEventSafetyStop;
  return r;
}

test::StylusScript push(double depth, double ramp_s) {
  return [=](double t) {
    const double u = std::clamp((t - 0.5) / ramp_s, 0.0, 1.0);
    return Vec3(0, 0, -depth * u);
  };
}

TEST(SimbodySession, GravityCompensatedForceIsNearZeroInFreeSpace) {
  const Result r =
      run([](double t) { return Vec3(0.01 * std::sin(t), 0.01 * std::cos(t) - 0.01, 0); },
          {"duration=3", "remote.sensor.noise_std=0"});
  // After the arm settles (the first ticks carry the servo's start-up transient, which a real
  // sensor would feel as tool inertia) the reading is the tool's inertia only: well under 0.2 N.
  double worst = 0;
  int contacts = 0;
  for (const auto& rec : r.records) {
    if (rec.t < 0.5) continue;
    worst = std::max(worst, std::sqrt(rec.f_e[0] * rec.f_e[0] + rec.f_e[1] * rec.f_e[1] +
                                      rec.f_e[2] * rec.f_e[2]));
    contacts += rec.contact_state != 0;
  }
  EXPECT_LT(worst, 0.2) << "tool weight (2.9 N) not removed";
  EXPECT_EQ(contacts, 0);
}

TEST(SimbodySession, QuasiStaticPressMatchesTheSeriesSpring) {
  // tip starts 23 mm in front of the board; push the reference 33 mm: p_d is 10 mm behind it
  const Result r = run(push(0.033, 3.0), {"duration=7", "controller.saturation.enabled=false",
                                          "remote.sensor.noise_std=0"});
  const double k_eq = 500.0 * 2.0e4 / (500.0 + 2.0e4);
  const TickRecord& last = r.records.back();
  // board surface at x = 0.59 (normal -x): the reference is last.p_d.x - 0.59 behind it
  const double expected = k_eq * (last.p_d[0] - 0.59);
  EXPECT_NEAR(-last.f_ee[2], expected, 0.05 * expected);
  EXPECT_EQ(r.outcome, Outcome::kSuccess);
}

TEST(SimbodySession, DeepPushTripsTheProtectiveStopBelow160N) {
  // The default chalk survives a push along its axis up to the stop (the paper's B: 149 N).
  // The paper's lateral admittance (5000 N/m): the demo's soft 500 N/m yields to the friction
  // force and sets off a friction-induced lateral oscillation above ~135 N (chalk squeal,
  // docs/remote-simbody.md), which snaps the stick in bending before the stop.
  const std::vector<std::string> sets{"duration=6", "controller.saturation.enabled=false",
                                      "controller.stiffness=[5000, 5000, 500]",
                                      "controller.damping=[200, 200, 80]"};
  const Result r = run(push(0.6, 3.0), sets);
  EXPECT_EQ(r.outcome, Outcome::kSafetyStop);
  EXPECT_EQ(r.events_safety, 1);
  EXPECT_LT(r.metrics.max_force_norm_N, 160.0);
  EXPECT_GT(r.metrics.max_force_norm_N, 140.0);
  EXPECT_LT(r.records.size(), 6000u);  // the run ended at the stop
}

TEST(SimbodySession, AWeakChalkCrushesAndEndsTheRun) {
  // sigma_c = 0.76 MPa: a 10 mm stick crushes at 60 N along its axis.
  const Result r = run(push(0.6, 3.0), {"duration=6", "controller.saturation.enabled=false",
                                        "remote.chalk.compressive_strength=0.764e6"});
  EXPECT_EQ(r.outcome, Outcome::kChalkBroken);
  EXPECT_LT(r.metrics.max_force_norm_N, 100.0);
}

// A 3.3 cm/s press that would settle at K_eq * 77 mm = 37.6 N without saturation.
TEST(SimbodySession, SaturationKeepsAHumanSpeedPressNearTheThreshold) {
  const Result r = run(push(0.1, 3.0), {"duration=6"});
  EXPECT_EQ(r.outcome, Outcome::kSuccess);
  EXPECT_LT(r.metrics.max_force_norm_N, 25.0);
  EXPECT_GE(r.metrics.saturation_activations, 1);
}

TEST(SimbodySession, SameSeedSameRecords) {
  auto once = [] { return run(push(0.04, 1.0), {"duration=2", "seed=5"}).records; };
  const auto a = once(), b = once();
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(TickRecord)), 0);
}

}  // namespace
}  // namespace teleop
