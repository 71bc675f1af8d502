// The safety supervisor inside the session, driven by the fault injection of the `faults:`
// section on the ideal point remote: each fault ends in the safe state docs/safety.md documents.
#include <gtest/gtest.h>

#include <cmath>

#include "builtin_registry.h"
#include "press_rig.h"
#include "teleop/engine/session.h"

namespace teleop {
namespace {

// Scripted stylus: approach and press into a wall at z = 0 (reached at t = 3.5 s), then slide
// along x at 50 mm/s from t = 5 s.
Vec3 press_and_slide(double t) {
  const double x = t > 5.0 ? 0.05 * (t - 5.0) : 0.0;
  return test::press_at(t, -0.04) + Vec3(x, 0, 0);
}

const std::string kYaml = test::press_yaml(7);

struct FaultRun {
  std::vector<TickRecord> records;
  std::vector<SessionEventRecord> events;
  Outcome outcome = Outcome::kRunning;

  bool has(std::uint32_t kind, SafetyCheck check) const {
    for (const auto& e : events)
      if (e.kind == kind && e.detail == static_cast<std::uint8_t>(check)) return true;
    return false;
  }
  int count(SafetyCheck check) const {
    int n = 0;
    for (const auto& e : events)
      n += e.detail == static_cast<std::uint8_t>(check) && e.kind != kEventFaultStart &&
           e.kind != kEventFaultEnd;
    return n;
  }
  double max_abs(V3 TickRecord::*field, size_t from = 0) const {
    double m = 0;
    for (size_t i = from; i < records.size(); ++i)
      for (double x : records[i].*field) m = std::max(m, std::abs(x));
    return m;
  }
};

FaultRun run(const std::vector<std::string>& sets, bool reset_after_stop = false) {
  const BlockRegistry reg = test::builtin_registry(press_and_slide);
  const Scenario sc = load_scenario_text(kYaml, "faults.yaml", "/", sets, reg);
  Session s(sc, reg);
  FaultRun r;
  TickRecord rec;
  while (!s.finished() || (reset_after_stop && s.outcome() == Outcome::kSafetyStop)) {
    if (s.finished()) {
      s.reset_safety();
      reset_after_stop = false;
    }
    s.tick(rec);
    r.records.push_back(rec);
  }
  r.outcome = s.outcome();
  for (int i = 0; i < s.event_count(); ++i) r.events.push_back(s.event(i));
  return r;
}

bool all_finite(const TickRecord& r) {
  for (const V3& v : {r.stylus, r.p_h, r.p_d, r.p_c, r.p_ee, r.f_e, r.f_ee, r.f_h})
    for (double x : v)
      if (!std::isfinite(x)) return false;
  return true;
}

TEST(SafetySession, NoFaultRunsClean) {
  const FaultRun r = run({});
  EXPECT_EQ(r.outcome, Outcome::kSuccess);
  EXPECT_EQ(r.records.size(), 7000u);
  for (const auto& e : r.events) EXPECT_EQ(e.kind, kEventEngaged) << e.kind << " at " << e.tick;
  EXPECT_GT(r.records[4000].f_h[2], 0.5);  // pressing: force rendered
}

TEST(SafetySession, DeviceDropoutZeroesTheForceHoldsTheReferenceAndLatches) {
  const FaultRun r = run({"faults.device_dropout.start=4", "faults.device_dropout.duration=0.2"});
  EXPECT_EQ(r.outcome, Outcome::kSuccess);
  ASSERT_EQ(r.records.size(), 7000u);
  EXPECT_GT(r.records[3999].f_h[2], 0.5);
  EXPECT_EQ(r.records[4001].engaged, 1);  // two missed periods are tolerated
  for (size_t k = 4002; k < 7000; ++k) {
    ASSERT_EQ(r.records[k].engaged, 0) << k;  // latched: the scripted device never releases
    ASSERT_EQ(r.records[k].f_h[0] + r.records[k].f_h[1] + r.records[k].f_h[2], 0.0) << k;
    ASSERT_NEAR(r.records[k].p_h[2], r.records[4000].p_h[2], 1e-4) << k;  // reference held
    ASSERT_NEAR(r.records[k].p_h[0], r.records[4000].p_h[0], 1e-4) << k;  // no slide
  }
  EXPECT_TRUE(r.has(kEventDeviceFault, SafetyCheck::kDeviceStale));
  EXPECT_EQ(r.count(SafetyCheck::kDeviceStale), 1);
  EXPECT_TRUE(r.has(kEventFaultStart, static_cast<SafetyCheck>(FaultKind::kDeviceDropout)));
  EXPECT_LT(r.max_abs(&TickRecord::f_e, 4000), 25.0);  // contact force stays bounded
}

TEST(SafetySession, ShortNanBurstIsHeldALongOneLatches) {
  const FaultRun a = run({"faults.device_nan.start=4", "faults.device_nan.duration=0.002"});
  EXPECT_TRUE(a.has(kEventDeviceFault, SafetyCheck::kDeviceNonFinite));
  EXPECT_FALSE(a.has(kEventDeviceFault, SafetyCheck::kDeviceStale));
  EXPECT_EQ(a.records[6000].engaged, 1);
  const FaultRun b = run({"faults.device_nan.start=4", "faults.device_nan.duration=0.1"});
  EXPECT_TRUE(b.has(kEventDeviceFault, SafetyCheck::kDeviceStale));
  EXPECT_EQ(b.records[6000].engaged, 0);
  EXPECT_EQ(b.records[6000].f_h[2], 0.0);
  for (const FaultRun* r : {&a, &b})
    for (const TickRecord& t : r->records) ASSERT_TRUE(all_finite(t)) << t.tick;
}

TEST(SafetySession, ForceSpikeIsAProtectiveStop) {
  const FaultRun r = run({"faults.ft_spike.start=4", "faults.ft_spike.duration=0.01"});
  EXPECT_EQ(r.outcome, Outcome::kSafetyStop);
  EXPECT_EQ(r.records.back().tick, 4001);  // the remote's reading reaches the next tick
  EXPECT_TRUE(r.records.back().events & kEventSafetyStop);
  EXPECT_TRUE(r.has(kEventSafetyStop, SafetyCheck::kForceLimit));
  EXPECT_EQ(r.records.back().f_h[2], 0.0);
  const FaultRun big = run({"faults.ft_spike.start=4", "faults.ft_spike.duration=0.01",
                            "faults.ft_spike.force=[0, 0, 900]"});
  EXPECT_TRUE(big.has(kEventSafetyStop, SafetyCheck::kSensorSaturated));
}

TEST(SafetySession, FrozenAndNonFiniteSensorAreProtectiveStops) {
  const FaultRun frozen = run({"faults.ft_freeze.start=4", "faults.ft_freeze.duration=1",
                               "remote.sensor.noise_std=0.05", "safety.ft_frozen_ticks=100"});
  EXPECT_EQ(frozen.outcome, Outcome::kSafetyStop);
  EXPECT_TRUE(frozen.has(kEventSafetyStop, SafetyCheck::kSensorFrozen));
  EXPECT_EQ(frozen.records.back().tick, 4100);  // the 100th identical reading
  const FaultRun nan = run({"faults.ft_nan.start=4", "faults.ft_nan.duration=0.005"});
  EXPECT_EQ(nan.outcome, Outcome::kSafetyStop);
  EXPECT_TRUE(nan.has(kEventSafetyStop, SafetyCheck::kSensorNonFinite));
  for (const TickRecord& t : nan.records) ASSERT_TRUE(all_finite(t)) << t.tick;
}

TEST(SafetySession, BiasDriftOutOfContactIsAProtectiveStop) {
  // Far from the wall; a 0.28 N bias stays below the contact classifier's release threshold.
  const FaultRun r = run({"remote.sensor.bias=[0.28, 0, 0]", "remote.sensor.noise_std=0.02",
                          "remote.initial_position=[0, 0, 0.2]"});
  EXPECT_EQ(r.outcome, Outcome::kSafetyStop);
  EXPECT_TRUE(r.has(kEventSafetyStop, SafetyCheck::kSensorBiasDrift));
  EXPECT_NEAR(static_cast<double>(r.records.back().tick), 1000 * std::log(0.28 / 0.03), 60);
}

TEST(SafetySession, RemoteStallThenCatchUpIsRateLimited) {
  const FaultRun r = run(
      {"faults.remote_stall.start=5", "faults.remote_stall.duration=0.5", "safety.max_speed=0.02"});
  ASSERT_EQ(r.records.size(), 7000u);
  for (size_t k = 5001; k < 5500; ++k)
    ASSERT_EQ(r.records[k].p_ee[0], r.records[5000].p_ee[0]) << k;
  double max_step = 0;
  for (size_t k = 5500; k < 7000; ++k)
    max_step = std::max(max_step, std::abs(r.records[k].p_ee[0] - r.records[k - 1].p_ee[0]));
  EXPECT_LE(max_step, 0.02 * 0.001 + 1e-12);  // no jump to the 25 mm the reference moved on
  EXPECT_TRUE(r.has(kEventPoseLimited, SafetyCheck::kCommandRate));
  EXPECT_TRUE(r.has(kEventCommandRejected, SafetyCheck::kRemoteStale));
}

TEST(SafetySession, ClockOverrunBeyondThreePeriodsIsADeviceFault) {
  const FaultRun short_one =
      run({"faults.clock_overrun.start=4", "faults.clock_overrun.duration=0.002"});
  EXPECT_FALSE(short_one.has(kEventDeviceFault, SafetyCheck::kDeviceStale));
  const FaultRun long_one =
      run({"faults.clock_overrun.start=4", "faults.clock_overrun.duration=0.05"});
  EXPECT_TRUE(long_one.has(kEventDeviceFault, SafetyCheck::kDeviceStale));
  EXPECT_EQ(long_one.records[4100].f_h[2], 0.0);
  EXPECT_EQ(long_one.outcome, Outcome::kSuccess);
}

TEST(SafetySession, ExplicitResetClearsTheStopAndTheRunContinuesWithoutAJump) {
  const FaultRun r = run({"faults.ft_spike.start=4", "faults.ft_spike.duration=0.001"}, true);
  EXPECT_EQ(r.outcome, Outcome::kSuccess);
  ASSERT_EQ(r.records.size(), 7000u);
  EXPECT_TRUE(r.has(kEventSafetyReset, SafetyCheck::kReset));
  EXPECT_EQ(r.records[4001].engaged, 1);  // re-engaged at once (offsets captured anew)
  for (size_t k = 4001; k < 4200; ++k)
    ASSERT_LT(std::abs(r.records[k].p_c[2] - r.records[k - 1].p_c[2]), 1e-3) << k;
}

TEST(SafetySession, RenderedForceStaysUnderTheSupervisorCap) {
  const FaultRun r = run({"safety.render_force_limit=1.5", "feedback.device_force_limit=50"});
  EXPECT_LE(r.max_abs(&TickRecord::f_h), 1.5 + 1e-12);
  EXPECT_TRUE(r.has(kEventForceLimited, SafetyCheck::kForceCap));
}

TEST(SafetySession, WorkspaceBoxClampsTheCommand) {
  const FaultRun r = run({"safety.workspace_min=[-1, -1, 0.01]"});
  double min_z = 1;
  for (const auto& t : r.records) min_z = std::min(min_z, t.p_ee[2]);
  EXPECT_GE(min_z, 0.01 - 1e-12);
  EXPECT_TRUE(r.has(kEventPoseLimited, SafetyCheck::kWorkspace));
}

}  // namespace
}  // namespace teleop
