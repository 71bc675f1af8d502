// The haptic adapters inside a Session (fake SDKs): the press rig on the ideal wall, then the
// device fails. The engine's controlled stop follows (device fault: zero rendered force,
// reference held, clutch open) and the audit log carries the SDK's error text. Also the shipped
// touch-C / dhd-C scenarios load and run on the Simbody arm with the fake devices.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>

#include "builtin_registry.h"
#include "fake_dhd_control.h"
#include "fake_hd_control.h"
#include "manual_clock.h"
#include "press_rig.h"
#include "teleop/dhd/dhd_device.h"
#include "teleop/engine/run_writer.h"
#include "teleop/engine/session.h"
#include "teleop/openhaptics/openhaptics_device.h"
#ifdef TELEOP_HAVE_SIMBODY_ARM
#include "file_text.h"
#include "teleop/remote_simbody_arm/remote_simbody_arm.h"
#endif

namespace teleop {
namespace {

namespace fs = std::filesystem;
using test::file_text;

Device* g_dhd = nullptr;  ///< the dhd device the registry made last (its servo runs manually)

/// The builtin registry plus the two adapters on the fake SDKs, servo cycles run by the test.
BlockRegistry registry() {
  BlockRegistry r = test::builtin_registry();
  r.add(openhaptics::block_info(), DeviceFactoryFn([](const ParamValues& v, const BlockContext& c) {
          openhaptics::Hooks h;
          h.clock = &test::manual_now;
          return openhaptics::create_device(v, c, h);
        }));
  r.add(dhd::block_info(), DeviceFactoryFn([](const ParamValues& v, const BlockContext& c) {
          dhd::Hooks h;
          h.clock = &test::manual_now;
          h.manual_servo = true;
          auto d = dhd::create_device(v, c, h);
          g_dhd = d.get();
          return d;
        }));
#ifdef TELEOP_HAVE_SIMBODY_ARM
  r.add(remote_simbody_arm::block_info(), RemoteFactoryFn(remote_simbody_arm::create));
#endif
  return r;
}

/// The hardware: where the operator's hand puts the stylus at time t, and the buttons.
using Hand = std::function<void(double t)>;

struct RunResult {
  std::vector<TickRecord> records;
  std::vector<SessionEventRecord> events;
  std::vector<std::string> texts;
  Outcome outcome = Outcome::kRunning;
  fs::path dir;
};

/// Runs `sc` tick by tick: the hand moves, one servo cycle (`servo`), then one tick; 1 ms of
/// manual clock per tick. Writes the run output to a temp folder.
RunResult run(const Scenario& sc, const BlockRegistry& reg, const Hand& hand,
              const std::function<void(Session&)>& servo, const std::string& name) {
  RunResult r;
  Session s(sc, reg);
  r.dir = fs::path(::testing::TempDir()) / name;
  fs::remove_all(r.dir);
  RunWriter w(r.dir.string(), sc);
  TickRecord rec;
  while (!s.finished()) {
    const double t = static_cast<double>(s.ticks_done()) / sc.rate_hz;
    hand(t);
    servo(s);
    test::advance(1.0 / sc.rate_hz);
    s.tick(rec);
    w.add(rec);
    r.records.push_back(rec);
  }
  w.finish(s, 1.0);
  r.outcome = s.outcome();
  for (int i = 0; i < s.event_count(); ++i) {
    r.events.push_back(s.event(i));
    r.texts.emplace_back(s.event_text(i));
  }
  return r;
}

/// Checks the controlled stop after the device failed at `fail_tick`.
void expect_controlled_stop(const RunResult& r, std::int64_t fail_tick,
                            const std::string& sdk_text) {
  ASSERT_GT(r.records.size(), static_cast<size_t>(fail_tick + 50));
  // Before the failure: engaged and pressing, force rendered.
  EXPECT_TRUE(r.records[static_cast<size_t>(fail_tick - 1)].engaged);
  EXPECT_GT(std::abs(r.records[static_cast<size_t>(fail_tick - 1)].f_h[2]), 0.3);
  // The event with the SDK's text, once, at the failure.
  int error_events = 0;
  bool stale = false;
  for (size_t i = 0; i < r.events.size(); ++i) {
    const SessionEventRecord& e = r.events[i];
    if (e.detail == static_cast<std::uint8_t>(SafetyCheck::kDeviceError)) {
      ++error_events;
      EXPECT_EQ(e.kind, kEventDeviceFault);
      EXPECT_GE(e.tick, fail_tick);
      EXPECT_LE(e.tick, fail_tick + 1);
      EXPECT_NE(r.texts[i].find(sdk_text), std::string::npos) << r.texts[i];
    }
    stale |= e.kind == kEventDeviceFault &&
             e.detail == static_cast<std::uint8_t>(SafetyCheck::kDeviceStale);
  }
  EXPECT_EQ(error_events, 1);
  EXPECT_TRUE(stale) << "the device watchdog latched the device fault";
  // The controlled stop: from device_timeout (3) periods on, zero force, clutch open, the
  // reference held, and it stays so (the device stays failed).
  const TickRecord& held = r.records[static_cast<size_t>(fail_tick + 4)];
  for (size_t k = static_cast<size_t>(fail_tick + 4); k < r.records.size(); ++k) {
    const TickRecord& x = r.records[k];
    ASSERT_EQ(x.f_h, (V3{0, 0, 0})) << k;
    ASSERT_FALSE(x.engaged) << k;
    ASSERT_EQ(x.p_h, held.p_h) << k;
  }
  EXPECT_EQ(r.outcome, Outcome::kSuccess);  // the run goes on, robot compliant at the reference
  const std::string events = file_text(r.dir / "events.jsonl");
  EXPECT_NE(events.find("\"check\": \"device_error\""), std::string::npos) << events;
  EXPECT_NE(events.find("\"message\": \"" + sdk_text), std::string::npos) << events;
}

TEST(DeviceSession, TouchUnpluggedMidPressIsAControlledStopWithTheSdksText) {
  fake_hd::reset();
  fake_hd::edit([](fake_hd::Script& s) { s.manual = true; });
  const BlockRegistry reg = registry();
  const Scenario sc =
      load_scenario_text(test::press_yaml(5, "openhaptics"), "touch.yaml", "/", {}, reg);
  const std::int64_t fail_tick = 4000;
  const RunResult r = run(
      sc, reg,
      [&](double t) {
        const Vec3 p = test::press_at(t, -0.04) * 1000.0;  // the SDK reports mm
        fake_hd::set_position_mm(p.x(), p.y(), p.z());
        fake_hd::edit([&](fake_hd::Script& s) {
          s.buttons = t >= 0.1 && t < 0.2 ? HD_DEVICE_BUTTON_1 : 0;  // one press: engaged
          if (t >= fail_tick / 1000.0 - 1e-9) s.frame_error = HD_COMM_ERROR;
        });
      },
      [](Session&) { fake_hd::run_cycles(1); }, "touch_unplugged");
  expect_controlled_stop(r, fail_tick, "fake HD: communication error (device unplugged?)");
  const auto f = fake_hd::observed().force;
  EXPECT_EQ(Vec3(f[0], f[1], f[2]), Vec3::Zero());  // the motors were left at zero
  fake_hd::reset();
}

TEST(DeviceSession, ForceDimensionUnpluggedMidPressIsAControlledStopWithTheSdksText) {
  fake_dhd::reset();
  const BlockRegistry reg = registry();
  const Scenario sc = load_scenario_text(test::press_yaml(5, "dhd"), "dhd.yaml", "/", {}, reg);
  const std::int64_t fail_tick = 4000;
  // The rig's stylus trajectory is in H_b; the fake reports DHD's frame (x user, y right, z up).
  const RunResult r = run(
      sc, reg,
      [&](double t) {
        const Vec3 p = test::press_at(t, -0.04);
        fake_dhd::edit([&](fake_dhd::Script& s) {
          s.position = {p.z(), p.x(), p.y()};
          s.buttons = t >= 0.1 && t < 0.2 ? 1u : 0u;
          if (t >= fail_tick / 1000.0 - 1e-9) s.fail = DHD_ERROR_COM;
        });
      },
      [](Session&) { dhd::run_servo_cycles(*g_dhd, 1); }, "dhd_unplugged");
  expect_controlled_stop(r, fail_tick, "fake DHD: USB communication error");
  EXPECT_TRUE(fake_dhd::observed().closed);
  fake_dhd::reset();
}

#ifdef TELEOP_HAVE_SIMBODY_ARM
/// The shipped scenario with the fake device held still at the start, engaged at 0.1 s: it
/// loads, runs 0.5 s on the Simbody arm, every sample valid, no device error.
void run_shipped(const std::string& file, const std::string& name, const Hand& hand,
                 const std::function<void(Session&)>& servo) {
  const BlockRegistry reg = registry();
  const Scenario sc =
      load_scenario(TELEOP_SOURCE_DIR "/resources/scenarios/" + file, {"duration=0.5"}, reg);
  EXPECT_DOUBLE_EQ(sc.feedback.values.scalar("device_force_limit"), 3.3);
  const RunResult r = run(sc, reg, hand, servo, name);
  EXPECT_EQ(r.outcome, Outcome::kSuccess);
  for (const auto& e : r.events) EXPECT_EQ(e.kind, kEventEngaged) << e.kind << " at " << e.tick;
  EXPECT_TRUE(r.records.back().engaged);
  for (const auto& x : r.records) ASSERT_EQ(x.events & kEventInvalidSample, 0u) << x.tick;
}

TEST(DeviceSession, TheShippedTouchScenarioRunsWithTheFakeTouch) {
  fake_hd::reset();
  fake_hd::edit([](fake_hd::Script& s) { s.manual = true; });
  run_shipped(
      "touch-C.yaml", "touch_c",
      [](double t) {
        fake_hd::edit([&](fake_hd::Script& s) { s.buttons = t >= 0.1 && t < 0.2 ? 1 : 0; });
      },
      [](Session&) { fake_hd::run_cycles(1); });
  fake_hd::reset();
}

TEST(DeviceSession, TheShippedForceDimensionScenarioRunsWithTheFakeOmega) {
  fake_dhd::reset();
  run_shipped(
      "dhd-C.yaml", "dhd_c",
      [](double t) {
        fake_dhd::edit([&](fake_dhd::Script& s) { s.buttons = t >= 0.1 && t < 0.2 ? 1u : 0u; });
      },
      [](Session&) { dhd::run_servo_cycles(*g_dhd, 1); });
  fake_dhd::reset();
}
#endif

}  // namespace
}  // namespace teleop
