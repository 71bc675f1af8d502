#include "teleop/core/safety_supervisor.h"

#include <gtest/gtest.h>

#include <limits>

#include "alloc_guard.h"

namespace teleop {
namespace {

using SS = SafetySupervisor;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

SS::Params params(void (*edit)(ParamValues&) = nullptr) {
  ParamValues v = ParamValues::defaults(SS::param_table());
  if (edit) edit(v);
  return SS::configure(v, 1000);
}

DeviceSample sample(const Vec3& p, bool engaged = true, bool valid = true) {
  DeviceSample s;
  s.stylus.p = p;
  s.engaged = engaged;
  s.valid = valid;
  return s;
}

bool raised(const SS::State& s, SafetyCheck c) {
  for (int i = 0; i < s.event_count; ++i)
    if (s.events[static_cast<size_t>(i)].check == c) return true;
  return false;
}

TEST(SafetySupervisor, DefaultsMatchTheTableAndBadBoxIsRejected) {
  const SS::Params p = params();
  EXPECT_EQ(p.force_limit, 150.0);
  EXPECT_EQ(p.device_timeout, 3);
  EXPECT_NEAR(p.ft_bias_alpha, 1.0 - std::exp(-0.001), 1e-15);
  ParamValues v = ParamValues::defaults(SS::param_table());
  v.set_vec3("workspace_min", Vec3(0, 0, 2));
  EXPECT_THROW(SS::configure(v, 1000), ConfigError);
}

TEST(SafetySupervisor, NonFiniteDeviceSampleIsRejectedAndTheLastOneHeld) {
  const SS::Params p = params();
  SS::State s = SS::make_state(Pose{});
  bool fresh = false;
  SS::begin_tick(s);
  SS::check_device(p, s, sample(Vec3(0.1, 0, 0)), fresh);
  EXPECT_TRUE(fresh);
  SS::begin_tick(s);
  const DeviceSample out = SS::check_device(p, s, sample(Vec3(kNaN, 0, 0)), fresh);
  EXPECT_FALSE(fresh);
  EXPECT_EQ(out.stylus.p, Vec3(0.1, 0, 0));
  EXPECT_TRUE(out.engaged);  // one bad sample: held, no fault yet
  EXPECT_TRUE(raised(s, SafetyCheck::kDeviceNonFinite));
  EXPECT_FALSE(s.device_fault);
}

TEST(SafetySupervisor, StaleDeviceLatchesAfterThreePeriodsUntilTheClutchIsReleased) {
  const SS::Params p = params();
  SS::State s = SS::make_state(Pose{});
  bool fresh = false;
  // Not armed before the first fresh sample: a device that has not started is no fault.
  for (int i = 0; i < 10; ++i) {
    SS::begin_tick(s);
    SS::check_device(p, s, sample(Vec3::Zero(), false, false), fresh);
  }
  EXPECT_FALSE(s.device_fault);
  SS::begin_tick(s);
  SS::check_device(p, s, sample(Vec3::Zero()), fresh);
  for (int i = 1; i <= 3; ++i) {
    SS::begin_tick(s);
    const DeviceSample out = SS::check_device(p, s, sample(Vec3::Zero(), true, false), fresh);
    EXPECT_EQ(s.device_fault, i == 3) << i;
    EXPECT_EQ(out.engaged, i < 3) << i;
    EXPECT_EQ(raised(s, SafetyCheck::kDeviceStale), i == 3) << i;
  }
  // Fresh again but still engaged: the fault stays latched and the clutch stays open.
  SS::begin_tick(s);
  EXPECT_FALSE(SS::check_device(p, s, sample(Vec3::Zero()), fresh).engaged);
  EXPECT_TRUE(s.device_fault);
  EXPECT_FALSE(raised(s, SafetyCheck::kDeviceStale));  // reported once
  // The force is zero while faulted.
  EXPECT_EQ(SS::limit_force(p, s, Vec3(1, 0, 0)), Vec3::Zero());
  // Clutch released: cleared; the next engaged sample engages again.
  SS::begin_tick(s);
  SS::check_device(p, s, sample(Vec3::Zero(), false), fresh);
  EXPECT_FALSE(s.device_fault);
  EXPECT_TRUE(raised(s, SafetyCheck::kDeviceRecovered));
  SS::begin_tick(s);
  EXPECT_TRUE(SS::check_device(p, s, sample(Vec3::Zero()), fresh).engaged);
}

TEST(SafetySupervisor, ReferenceJumpIsRateLimitedAndReportedOnce) {
  const SS::Params p = params();  // 1 m/s => 1 mm per tick
  SS::State s = SS::make_state(Pose{});
  int events = 0;
  Vec3 ref = Vec3::Zero();
  for (int i = 0; i < 150; ++i) {
    SS::begin_tick(s);
    Vec3 asked(0.1, 0, 0);
    Quat q = Quat::Identity();
    SS::limit_reference(p, s, asked, q);
    EXPECT_LE((asked - ref).norm(), 1e-3 + 1e-15);
    ref = asked;
    events += raised(s, SafetyCheck::kReferenceRate);
  }
  EXPECT_NEAR(ref.x(), 0.1, 1e-12);  // reached after 100 ticks
  EXPECT_EQ(events, 1);
  // Orientation: 6 rad/s => 6 mrad per tick.
  SS::begin_tick(s);
  Vec3 pr = ref;
  Quat q(Eigen::AngleAxisd(1.0, Vec3::UnitZ()));
  SS::limit_reference(p, s, pr, q);
  EXPECT_NEAR(Quat::Identity().angularDistance(q), 0.006, 1e-9);
}

TEST(SafetySupervisor, NonFiniteCommandIsRejectedAsAWhole) {
  const SS::Params p = params();
  SS::State s = SS::make_state(Pose{Vec3(0.1, 0.2, 0.3), Quat::Identity()});
  SS::begin_tick(s);
  // Only the orientation is bad: the position is not taken either.
  const Pose out = SS::check_command(p, s, Vec3(0.1005, 0.2, 0.3), Quat(kNaN, 0, 0, 1), s.last_cmd);
  EXPECT_EQ(out.p, Vec3(0.1, 0.2, 0.3));
  EXPECT_TRUE(out.q.coeffs().allFinite());
  EXPECT_TRUE(raised(s, SafetyCheck::kCommandNonFinite));
}

TEST(SafetySupervisor, CommandIsClampedIntoTheWorkspaceBox) {
  const SS::Params p = params([](ParamValues& v) {
    v.set_vec3("workspace_min", Vec3(-0.1, -0.1, 0.0));
    v.set_vec3("workspace_max", Vec3(0.1, 0.1, 0.2));
  });
  SS::State s = SS::make_state(Pose{Vec3(0.1, 0, 0.0), Quat::Identity()});
  SS::begin_tick(s);
  const Pose out = SS::check_command(p, s, Vec3(0.1004, 0, -0.0003), Quat::Identity(), s.last_cmd);
  EXPECT_EQ(out.p, Vec3(0.1, 0, 0.0));
  EXPECT_TRUE(raised(s, SafetyCheck::kWorkspace));
}

TEST(SafetySupervisor, RenderedForceIsCappedInNormAndRate) {
  const SS::Params p = params([](ParamValues& v) {
    v.set_scalar("render_force_limit", 4.0);
    v.set_scalar("render_force_rate", 1000.0);  // 1 N per tick
  });
  SS::State s = SS::make_state(Pose{});
  Vec3 f = Vec3::Zero();
  for (int i = 0; i < 10; ++i) {
    SS::begin_tick(s);
    const Vec3 out = SS::limit_force(p, s, Vec3(30, 40, 0));
    EXPECT_LE((out - f).norm(), 1.0 + 1e-12);
    EXPECT_LE(out.norm(), 4.0 + 1e-12);
    f = out;
  }
  EXPECT_NEAR(f.norm(), 4.0, 1e-12);
  EXPECT_NEAR(f.x() / f.y(), 0.75, 1e-12);  // direction kept
  SS::begin_tick(s);
  EXPECT_EQ(SS::limit_force(p, s, Vec3(kNaN, 0, 0)).allFinite(), true);
}

TEST(SafetySupervisor, SensorFaultsLatchTheProtectiveStopUntilReset) {
  const SS::Params p = params();
  struct Case {
    const char* name;
    SafetyCheck check;
    Wrench w;
  };
  Wrench nan_w, sat_w, big_w;
  nan_w.force = Vec3(kNaN, 0, 0);
  sat_w.torque = Vec3(0, 25.0, 0);
  big_w.force = Vec3(0, 100, 120);  // |f| = 156 N > 150
  for (const Case& c : {Case{"nan", SafetyCheck::kSensorNonFinite, nan_w},
                        Case{"saturated", SafetyCheck::kSensorSaturated, sat_w},
                        Case{"force_limit", SafetyCheck::kForceLimit, big_w}}) {
    SS::State s = SS::make_state(Pose{});
    SS::begin_tick(s);
    Wrench good;
    good.force = Vec3(1, 2, 3);
    SS::check_sensor(p, s, good);
    EXPECT_FALSE(SS::hold(s)) << c.name;
    SS::begin_tick(s);
    const Wrench used = SS::check_sensor(p, s, c.w);
    EXPECT_TRUE(used.force.allFinite()) << c.name;
    EXPECT_TRUE(SS::hold(s)) << c.name;
    EXPECT_TRUE(raised(s, c.check)) << c.name;
    SS::begin_tick(s);
    SS::check_sensor(p, s, good);
    EXPECT_TRUE(SS::hold(s)) << c.name << ": latched";
    EXPECT_FALSE(raised(s, c.check)) << c.name << ": reported once";
    SS::reset(s);
    EXPECT_FALSE(SS::hold(s));
    EXPECT_TRUE(raised(s, SafetyCheck::kReset));
  }
}

TEST(SafetySupervisor, FrozenReadingIsAFaultButAnExactZeroIsNot) {
  EXPECT_EQ(params().ft_frozen_ticks, 0);  // off by default (noiseless simulated sensors)
  const SS::Params p = params([](ParamValues& v) {
    v.set("ft_frozen_ticks", ParamValue{ParamType::kInt, {100.0}, ""});
  });
  SS::State s = SS::make_state(Pose{});
  for (int i = 0; i < 500; ++i) {
    SS::begin_tick(s);
    SS::check_sensor(p, s, Wrench{});
  }
  EXPECT_FALSE(SS::hold(s));  // the noiseless simulated sensor out of contact reads exactly 0

  Wrench w;
  w.force = Vec3(0.3, -0.1, 2.0);
  int ticks = 0;
  while (!SS::hold(s) && ticks < 1000) {
    SS::begin_tick(s);
    SS::check_sensor(p, s, w);
    ++ticks;
  }
  EXPECT_EQ(ticks, 101);  // the first reading, then 100 identical ones
  EXPECT_EQ(s.stop_cause, SafetyCheck::kSensorFrozen);
}

TEST(SafetySupervisor, BiasDriftOutOfContactIsAFault) {
  const SS::Params p = params();  // 0.25 N, 1 s
  SS::State s = SS::make_state(Pose{});
  // In contact: large forces are no bias.
  for (int i = 0; i < 5000; ++i) SS::check_bias(p, s, Vec3(0, 0, 20), true);
  EXPECT_FALSE(SS::hold(s));
  // Out of contact, a constant offset of 0.28 N: the mean passes 0.25 N after ~2.2 s.
  int ticks = 0;
  while (!SS::hold(s) && ticks < 10000) {
    SS::check_bias(p, s, Vec3(0.28, 0, 0), false);
    ++ticks;
  }
  EXPECT_NEAR(ticks, 1000 * std::log(0.28 / 0.03), 2);
  EXPECT_EQ(s.stop_cause, SafetyCheck::kSensorBiasDrift);
}

TEST(SafetySupervisor, StepsNeverAllocate) {
  const SS::Params p = params();
  SS::State s = SS::make_state(Pose{});
  test::AllocGuard guard;
  bool fresh = false;
  for (int i = 0; i < 1000; ++i) {
    SS::begin_tick(s);
    SS::check_device(p, s, sample(Vec3(0.001 * i, 0, 0), true, i % 7 != 0), fresh);
    Vec3 r(0.002 * i, 0, 0);
    Quat q = Quat::Identity();
    SS::limit_reference(p, s, r, q);
    Wrench w;
    w.force = Vec3(0, 0, 0.01 * i);
    SS::check_sensor(p, s, w);
    SS::check_bias(p, s, w.force, i > 500);
    SS::check_command(p, s, r, q, Pose{r, q});
    SS::limit_force(p, s, Vec3(0.1 * i, 0, 0));
  }
  EXPECT_EQ(guard.count(), 0u);
}

}  // namespace
}  // namespace teleop
