// The `dhd` adapter, built from plugins/device_dhd against the fake DHD/DRD API.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <thread>

#include "adapter_test.h"
#include "fake_dhd_control.h"
#include "manual_clock.h"
#include "teleop/dhd/dhd_device.h"

namespace teleop {
namespace {

struct DhdSdk {
  static void reset() { fake_dhd::reset(); }
  static std::unique_ptr<Device> open(ParamValues v) {
    dhd::Hooks hooks;
    hooks.clock = &test::manual_now;
    hooks.manual_servo = true;
    return dhd::create_device(v, BlockContext{}, hooks);
  }
  static void cycle(Device& d) { EXPECT_TRUE(dhd::run_servo_cycles(d, 1)); }
  static fake_dhd::Observed observed() { return fake_dhd::observed(); }
};
using Dhd = test::AdapterTest<DhdSdk>;
using test::config_error;

TEST_F(Dhd, OpensEnablesForcesAndUsesTheDatasheetLimitWhenTheSdkHasNone) {
  {
    auto d = open();
    const fake_dhd::Observed o = fake_dhd::observed();
    EXPECT_TRUE(o.open);
    EXPECT_TRUE(o.forces_enabled);
    EXPECT_DOUBLE_EQ(d->force_limit(), 12.0);  // omega.x, dhdGetMaxForce < 0
    EXPECT_TRUE(d->live());
  }
  const fake_dhd::Observed o = fake_dhd::observed();
  EXPECT_TRUE(o.closed);
  EXPECT_FALSE(o.forces_enabled);
  EXPECT_EQ(fake_force(), Vec3::Zero());
}

TEST_F(Dhd, TheForceLimitParameterIsSetInTheSdkAndReadBack) {
  ParamValues v;
  v.set_scalar("force_limit", 5.0);
  auto d = open(v);
  EXPECT_DOUBLE_EQ(fake_dhd::observed().max_force_set, 5.0);
  EXPECT_DOUBLE_EQ(d->force_limit(), 5.0);
  d->write(Vec3(0, 30, 40));  // 50 N in H_b
  dhd::run_servo_cycles(*d, 1);
  EXPECT_NEAR(fake_force().norm(), 5.0, 1e-12);
  d.reset();
  fake_dhd::reset();
  fake_dhd::edit([](fake_dhd::Script& s) { s.max_force = 8.0; });  // the SDK's own limit
  EXPECT_DOUBLE_EQ(open()->force_limit(), 8.0);
}

TEST_F(Dhd, NoDeviceFailsWithTheSdksText) {
  fake_dhd::edit([](fake_dhd::Script& s) { s.present = false; });
  const std::string msg = config_error([&] { open(); });
  EXPECT_NE(msg.find("device.dhd: cannot open a Force Dimension device"), std::string::npos) << msg;
  EXPECT_NE(msg.find("fake DHD: no device found"), std::string::npos) << msg;
}

TEST_F(Dhd, CalibrationRequiredAutomaticOrByHand) {
  fake_dhd::edit([](fake_dhd::Script& s) { s.initialized = false; });
  std::string msg = config_error([&] { open(); });
  EXPECT_NE(msg.find("the omega.7 is not calibrated"), std::string::npos) << msg;
  EXPECT_FALSE(fake_dhd::observed().auto_init_called);
  EXPECT_TRUE(fake_dhd::observed().closed);

  ParamValues autocal;
  autocal.set_text("calibration", "auto");
  fake_dhd::edit([](fake_dhd::Script& s) { s.auto_init_fails = true; });
  msg = config_error([&] { open(autocal); });
  EXPECT_NE(msg.find("auto-calibration failed: fake DHD: timeout"), std::string::npos) << msg;

  fake_dhd::edit([](fake_dhd::Script& s) { s.auto_init_fails = false; });
  EXPECT_TRUE(open(autocal) != nullptr);
  EXPECT_TRUE(fake_dhd::observed().auto_init_called);
  EXPECT_TRUE(fake_dhd::observed().regulation_stopped);

  fake_dhd::reset();
  fake_dhd::edit([](fake_dhd::Script& s) {
    s.type = DHD_DEVICE_FALCON;
    s.name = "Falcon";
    s.initialized = false;
  });
  msg = config_error([&] { open(autocal); });
  EXPECT_NE(msg.find("the Falcon is not homed"), std::string::npos) << msg;
}

TEST_F(Dhd, DhdFrameToTheDeviceBaseFrame) {
  // DHD: x towards the user, y right, z up. H_b: x right, y up, z towards the user.
  fake_dhd::edit([](fake_dhd::Script& s) {
    s.position = {0.01, 0.02, 0.03};
    // End effector turned 90 deg about DHD's z (up): its x axis points along DHD's y.
    s.frame = {{{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}};
  });
  auto d = open();
  const DeviceSample s = cycle_and_read(*d);
  ASSERT_TRUE(s.valid);
  EXPECT_NEAR((s.stylus.p - Vec3(0.02, 0.03, 0.01)).norm(), 0.0, 1e-15);
  // The same physical rotation expressed in H_b: 90 deg about "up", which is H_b's y.
  const Quat expect(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitY()));
  EXPECT_NEAR(s.stylus.q.angularDistance(expect), 0.0, 1e-9);
  // Forces: H_b (1, 2, 3) = 1 N right, 2 N up, 3 N towards the user.
  d->write(Vec3(1, 2, 3));
  dhd::run_servo_cycles(*d, 1);
  EXPECT_EQ(fake_force(), Vec3(3, 1, 2));
}

TEST_F(Dhd, AFrameConversionIsAProperRotation) {
  const double p[3] = {0.1, -0.2, 0.3};
  const double r[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const Pose pose = dhd::pose_from_dhd(p, r);
  EXPECT_NEAR(pose.q.angularDistance(Quat::Identity()), 0.0, 1e-15);
  // A force along the position vector stays along it: f_dhd = P^T f_Hb inverts p_Hb = P p.
  const Vec3 f_dhd = dhd::force_to_dhd(pose.p);
  EXPECT_NEAR((f_dhd - Vec3(0.1, -0.2, 0.3)).norm(), 0.0, 1e-15);
}

TEST_F(Dhd, ADeviceWithoutAWristReportsTheIdentityOrientation) {
  fake_dhd::edit([](fake_dhd::Script& s) {
    s.type = DHD_DEVICE_OMEGA3;
    s.name = "omega.3";
    s.wrist = false;
    s.frame = {{{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}};  // ignored: no wrist
  });
  auto d = open();
  EXPECT_NEAR(cycle_and_read(*d).stylus.q.angularDistance(Quat::Identity()), 0.0, 1e-15);
}

TEST_F(Dhd, ButtonsAsEngageAndClutch) {
  ParamValues v;
  v.set("clutch_button", ParamValue{ParamType::kInt, {1}, ""});
  auto d = open(v);
  EXPECT_FALSE(cycle_and_read(*d).engaged);
  fake_dhd::edit([](fake_dhd::Script& s) { s.buttons = 0b01; });
  EXPECT_TRUE(cycle_and_read(*d).engaged);
  fake_dhd::edit([](fake_dhd::Script& s) { s.buttons = 0b10; });
  EXPECT_FALSE(cycle_and_read(*d).engaged);
  fake_dhd::edit([](fake_dhd::Script& s) { s.buttons = 0b00; });
  EXPECT_TRUE(cycle_and_read(*d).engaged);
}

TEST_F(Dhd, AnUnpluggedDeviceZeroesTheForceAndReportsTheSdksText) {
  auto d = open();
  EXPECT_FALSE(cycle_and_read(*d).engaged);
  fake_dhd::edit([](fake_dhd::Script& s) { s.buttons = 1; });
  EXPECT_TRUE(cycle_and_read(*d).engaged);
  d->write(Vec3(0, 0, 2));
  dhd::run_servo_cycles(*d, 1);
  EXPECT_EQ(fake_force(), Vec3(2, 0, 0));
  fake_dhd::edit([](fake_dhd::Script& s) { s.fail = DHD_ERROR_COM; });
  const DeviceSample s = cycle_and_read(*d, 1);
  EXPECT_FALSE(s.valid);
  EXPECT_FALSE(s.engaged);
  ASSERT_NE(d->error_text(), nullptr);
  EXPECT_NE(std::string(d->error_text()).find("fake DHD: USB communication error"),
            std::string::npos)
      << d->error_text();
  const long calls = fake_dhd::observed().set_force_calls;
  dhd::run_servo_cycles(*d, 5);  // the servo loop stopped: no more device calls
  EXPECT_EQ(fake_dhd::observed().set_force_calls, calls);
}

TEST_F(Dhd, ReadAndWriteNeverCallTheSdkNorAllocate) {
  auto d = open();
  const long positions = fake_dhd::observed().position_calls;
  EXPECT_EQ(tick_allocations(*d), 0u);
  EXPECT_EQ(fake_dhd::observed().position_calls, positions);
}

/// Polls `pred` for up to 2 s.
bool eventually(const std::function<bool()>& pred) {
  for (int i = 0; i < 2000; ++i) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

// The adapter's own servo thread hangs inside an SDK call (a USB transfer that does not return):
// the tick never blocks, the samples go stale with the stall text, and recover after.
TEST_F(Dhd, AStalledServoThreadNeverBlocksTheTick) {
  ParamValues v;
  v.set_scalar("stale_timeout", 0.02);
  auto d = dhd::create_device(v, BlockContext{});
  DeviceSample s;
  ASSERT_TRUE(eventually([&] {
    d->read(0, s);
    return s.valid;
  }));
  fake_dhd::edit([](fake_dhd::Script& sc) { sc.stalled = true; });
  ASSERT_TRUE(eventually([&] {
    d->read(1, s);  // returns at once although the servo thread is stuck
    return !s.valid;
  }));
  EXPECT_NE(std::string(d->error_text()).find("servo loop stalled"), std::string::npos);
  fake_dhd::edit([](fake_dhd::Script& sc) { sc.stalled = false; });
  EXPECT_TRUE(eventually([&] {
    d->read(2, s);
    return s.valid;
  }));
}

// The servo thread at 4 kHz against a ~1 kHz tick: fresh samples, the newest force rendered.
TEST_F(Dhd, AFasterServoThreadRendersTheNewestCommand) {
  ParamValues v;
  v.set("servo_rate", ParamValue{ParamType::kInt, {4000}, ""});
  v.set_scalar("stale_timeout", 0.05);
  auto d = dhd::create_device(v, BlockContext{});
  const long calls0 = fake_dhd::observed().set_force_calls;
  EXPECT_EQ(ramp_against_the_servo_thread(*d, 0, 1), 0);  // H_b x = DHD y
  EXPECT_GT(fake_dhd::observed().set_force_calls - calls0, 2 * 200);
}

}  // namespace
}  // namespace teleop
