// The `openhaptics` adapter, built from plugins/device_openhaptics against the fake HD API.
#include <gtest/gtest.h>

#include <cmath>

#include "adapter_test.h"
#include "fake_hd_control.h"
#include "manual_clock.h"
#include "teleop/openhaptics/openhaptics_device.h"

namespace teleop {
namespace {

using openhaptics::create_device;

struct OpenHapticsSdk {
  static void reset() {
    fake_hd::reset();
    fake_hd::edit([](fake_hd::Script& s) { s.manual = true; });
  }
  static std::unique_ptr<Device> open(ParamValues v) {
    openhaptics::Hooks hooks;
    hooks.clock = &test::manual_now;
    return create_device(v, BlockContext{}, hooks);
  }
  static void cycle(Device&) { fake_hd::run_cycles(1); }
  static fake_hd::Observed observed() { return fake_hd::observed(); }
};
using OpenHaptics = test::AdapterTest<OpenHapticsSdk>;
using test::config_error;

TEST_F(OpenHaptics, OpensEnablesForcesSchedulesAndClosesCleanly) {
  {
    auto d = open();
    const fake_hd::Observed o = fake_hd::observed();
    EXPECT_TRUE(o.initialized);
    EXPECT_TRUE(o.force_output);
    EXPECT_TRUE(o.clamping);
    EXPECT_TRUE(o.scheduler_running);
    EXPECT_EQ(o.scheduled, 1);
    EXPECT_DOUBLE_EQ(d->force_limit(), 3.3);  // HD_NOMINAL_MAX_FORCE of the Touch
    EXPECT_TRUE(d->live());
    d->write(Vec3(1, 0, 0));
    fake_hd::run_cycles(1);
    EXPECT_EQ(fake_force(), Vec3(1, 0, 0));
  }
  const fake_hd::Observed o = fake_hd::observed();
  EXPECT_TRUE(o.disabled);
  EXPECT_FALSE(o.scheduler_running);
  EXPECT_EQ(o.scheduled, 0);
  EXPECT_EQ(o.calls_outside_frame, 0);
}

TEST_F(OpenHaptics, AnAbsentDeviceFailsWithTheSdksText) {
  fake_hd::edit([](fake_hd::Script& s) { s.present = false; });
  const std::string msg = config_error([&] { open(); });
  EXPECT_NE(msg.find("device.openhaptics: cannot open the default device"), std::string::npos)
      << msg;
  EXPECT_NE(msg.find("fake HD: no device configured or found"), std::string::npos) << msg;
}

TEST_F(OpenHaptics, BadParametersNameTheKey) {
  ParamValues v;
  v.set_scalar("force_limt", 2.0);
  EXPECT_NE(config_error([&] { open(v); }).find("force_limt"), std::string::npos);
  ParamValues w;
  w.set_text("engage_mode", "sometimes");
  EXPECT_NE(config_error([&] { open(w); }).find("engage_mode"), std::string::npos);
}

TEST_F(OpenHaptics, PositionInMetresAndTheRotationOfTheTransform) {
  // 90 deg about z, column-major, translation (10, -20, 30) mm.
  fake_hd::edit([](fake_hd::Script& s) {
    s.transform = {0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 10, -20, 30, 1};
  });
  auto d = open();
  const DeviceSample s = cycle_and_read(*d);
  EXPECT_TRUE(s.valid);
  EXPECT_NEAR((s.stylus.p - Vec3(0.010, -0.020, 0.030)).norm(), 0.0, 1e-12);
  const Quat expect(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()));
  EXPECT_NEAR(s.stylus.q.angularDistance(expect), 0.0, 1e-9);
  EXPECT_NEAR((s.stylus.q * Vec3::UnitX() - Vec3::UnitY()).norm(), 0.0, 1e-12);
}

TEST_F(OpenHaptics, Button1TogglesEngageButton2IsTheClutch) {
  auto d = open();
  EXPECT_FALSE(cycle_and_read(*d).engaged);
  fake_hd::edit([](fake_hd::Script& s) { s.buttons = HD_DEVICE_BUTTON_1; });
  EXPECT_TRUE(cycle_and_read(*d).engaged);
  fake_hd::edit([](fake_hd::Script& s) { s.buttons = 0; });
  EXPECT_TRUE(cycle_and_read(*d).engaged);
  fake_hd::edit([](fake_hd::Script& s) { s.buttons = HD_DEVICE_BUTTON_2; });
  EXPECT_FALSE(cycle_and_read(*d).engaged);  // repositioning
  fake_hd::edit([](fake_hd::Script& s) { s.buttons = 0; });
  EXPECT_TRUE(cycle_and_read(*d).engaged);
  fake_hd::edit([](fake_hd::Script& s) { s.buttons = HD_DEVICE_BUTTON_1; });
  EXPECT_FALSE(cycle_and_read(*d).engaged);
}

TEST_F(OpenHaptics, HoldModeOnButton2) {
  ParamValues v;
  v.set("engage_button", ParamValue{ParamType::kInt, {2}, ""});
  v.set("clutch_button", ParamValue{ParamType::kInt, {0}, ""});
  v.set_text("engage_mode", "hold");
  auto d = open(v);
  fake_hd::edit([](fake_hd::Script& s) { s.buttons = HD_DEVICE_BUTTON_2; });
  EXPECT_TRUE(cycle_and_read(*d).engaged);
  fake_hd::edit([](fake_hd::Script& s) { s.buttons = 0; });
  EXPECT_FALSE(cycle_and_read(*d).engaged);
}

TEST_F(OpenHaptics, ForceClampedToTheDeviceAndToTheParameter) {
  {
    auto d = open();
    d->write(Vec3(0, 8, 6));  // 10 N on a 3.3 N device
    fake_hd::run_cycles(1);
    EXPECT_NEAR(fake_force().norm(), 3.3, 1e-12);
    EXPECT_NEAR(fake_force().y() / fake_force().z(), 8.0 / 6.0, 1e-12);
    d->write(Vec3(std::nan(""), 0, 0));
    fake_hd::run_cycles(1);
    EXPECT_EQ(fake_force(), Vec3::Zero());
  }
  ParamValues v;
  v.set_scalar("force_limit", 2.0);
  auto d = open(v);
  EXPECT_DOUBLE_EQ(d->force_limit(), 2.0);
  d->write(Vec3(0, 0, -5));
  fake_hd::run_cycles(1);
  EXPECT_NEAR((fake_force() - Vec3(0, 0, -2)).norm(), 0.0, 1e-12);
  ParamValues big;
  big.set_scalar("force_limit", 20.0);  // never above the device's own limit
  d.reset();
  EXPECT_DOUBLE_EQ(open(big)->force_limit(), 3.3);
  EXPECT_LE(fake_hd::observed().max_force_norm, 3.3 + 1e-12);
}

TEST_F(OpenHaptics, AStalledServoLoopMakesSamplesStaleAStalledConsoleRampsTheForce) {
  auto d = open();
  EXPECT_FALSE(cycle_and_read(*d).engaged);
  fake_hd::edit([](fake_hd::Script& s) { s.buttons = HD_DEVICE_BUTTON_1; });
  EXPECT_TRUE(cycle_and_read(*d).engaged);
  // Servo stalls: no cycle for 6 ms > stale_timeout (5 ms).
  test::advance(0.006);
  DeviceSample s;
  d->read(1, s);
  EXPECT_FALSE(s.valid);
  EXPECT_FALSE(s.engaged);
  ASSERT_NE(d->error_text(), nullptr);
  EXPECT_NE(std::string(d->error_text()).find("servo loop stalled"), std::string::npos);
  // Console stalls: the servo runs on without new commands.
  d->write(Vec3(0, 0, 2));
  fake_hd::run_cycles(1);
  EXPECT_EQ(fake_force(), Vec3(0, 0, 2));
  test::advance(0.025);  // 5 ms into the ramp after command_timeout (20 ms)
  fake_hd::run_cycles(1);
  EXPECT_NEAR(fake_force().z(), 1.0, 1e-6);
  test::advance(0.010);
  fake_hd::run_cycles(1);
  EXPECT_EQ(fake_force(), Vec3::Zero());
  // Both resume: valid again, the operator re-engages.
  d->write(Vec3(0, 0, 1));
  s = cycle_and_read(*d, 2);
  EXPECT_TRUE(s.valid);
  EXPECT_FALSE(s.engaged);  // held button does not re-toggle
  EXPECT_EQ(fake_force(), Vec3(0, 0, 1));
}

TEST_F(OpenHaptics, AnSdkErrorInTheServoLoopZeroesTheForceAndReportsItsText) {
  auto d = open();
  d->write(Vec3(1, 0, 0));
  fake_hd::run_cycles(1);
  EXPECT_EQ(fake_force(), Vec3(1, 0, 0));
  fake_hd::edit([](fake_hd::Script& s) {
    s.frame_error = HD_COMM_ERROR;  // unplugged
    s.frame_error_internal = 42;
  });
  d->write(Vec3(1, 0, 0));
  DeviceSample s = cycle_and_read(*d, 1);
  EXPECT_FALSE(s.valid);
  ASSERT_NE(d->error_text(), nullptr);
  const std::string text = d->error_text();
  EXPECT_NE(text.find("fake HD: communication error (device unplugged?)"), std::string::npos);
  EXPECT_NE(text.find("internal 42"), std::string::npos);
  EXPECT_EQ(fake_force(), Vec3::Zero());        // the zero frame after the error
  EXPECT_EQ(fake_hd::observed().scheduled, 0);  // HD_CALLBACK_DONE
  // It stays latched even if the device came back: the Session has to be rebuilt.
  fake_hd::edit([](fake_hd::Script& sc) { sc.frame_error = HD_SUCCESS; });
  s = cycle_and_read(*d, 2);
  EXPECT_FALSE(s.valid);
}

TEST_F(OpenHaptics, CalibrationStateAtStartAndWhileRunning) {
  fake_hd::edit([](fake_hd::Script& s) { s.calibration = HD_CALIBRATION_NEEDS_MANUAL_INPUT; });
  const std::string msg = config_error([&] { open(); });
  EXPECT_NE(msg.find("the Touch is not calibrated"), std::string::npos) << msg;
  EXPECT_NE(msg.find("inkwell"), std::string::npos) << msg;
  EXPECT_TRUE(fake_hd::observed().disabled);  // the refused device was closed again

  fake_hd::reset();
  fake_hd::edit([](fake_hd::Script& s) {
    s.manual = true;
    s.calibration = HD_CALIBRATION_NEEDS_UPDATE;
    s.calibration_styles = HD_CALIBRATION_AUTO;
  });
  auto d = open();  // auto calibration: the servo updates it, no operator action
  EXPECT_GE(fake_hd::observed().calibration_updates, 1);
  EXPECT_TRUE(cycle_and_read(*d).valid);
  fake_hd::edit([](fake_hd::Script& s) { s.calibration = HD_CALIBRATION_NEEDS_MANUAL_INPUT; });
  const DeviceSample s = cycle_and_read(*d, 1);
  EXPECT_FALSE(s.valid);
  EXPECT_NE(std::string(d->error_text()).find("calibration needed"), std::string::npos);
}

TEST_F(OpenHaptics, ReadAndWriteNeverCallTheSdkNorAllocate) {
  auto d = open();
  fake_hd::run_cycles(1);
  const long before = fake_hd::observed().frames;
  EXPECT_EQ(tick_allocations(*d), 0u);
  EXPECT_EQ(fake_hd::observed().frames, before);  // no servo cycle ran from the tick side
  EXPECT_EQ(fake_hd::observed().calls_outside_frame, 0);
}

TEST_F(OpenHaptics, ASecondDeviceSharesTheOpenConnection) {
  auto first = open();
  auto second = open();  // the GUI builds the new Session before it drops the old one
  EXPECT_EQ(fake_hd::observed().scheduled, 1);
  first.reset();
  EXPECT_FALSE(fake_hd::observed().disabled);
  EXPECT_TRUE(cycle_and_read(*second).valid);
  ParamValues other;
  other.set_text("device_name", "Right Touch");
  EXPECT_NE(config_error([&] { open(other); }).find("already open"), std::string::npos);
  second.reset();
  EXPECT_TRUE(fake_hd::observed().disabled);
}

// The SDK's scheduler thread at 4 kHz, the tick at ~1 kHz on this thread: every read is fresh,
// the servo renders the newest command (zero-order hold between ticks) and runs ~4x as often.
TEST_F(OpenHaptics, AFasterServoThreadRendersTheNewestCommand) {
  fake_hd::reset();
  fake_hd::edit([](fake_hd::Script& s) { s.rate_hz = 4000; });
  openhaptics::Hooks real_clock;
  ParamValues v;
  v.set_scalar("stale_timeout", 0.05);  // the shared test machine is noisy
  auto d = create_device(v, BlockContext{}, real_clock);
  const long frames0 = fake_hd::observed().frames;
  EXPECT_EQ(ramp_against_the_servo_thread(*d, 2, 2), 0);
  EXPECT_GT(fake_hd::observed().frames - frames0, 2 * 200);
}

}  // namespace
}  // namespace teleop
