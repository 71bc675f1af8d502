// ServoLink and ButtonClutch (app/core/servo_link.h): the servo-side force rules, freshness, the
// error latch, the clutch logic, and the two slots under concurrent threads.
#include "teleop/core/servo_link.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <thread>

#include "manual_clock.h"

namespace teleop {
namespace {

using test::advance;
using test::manual_now;

ServoLinkParams params(double limit = 3.3) {
  ServoLinkParams p;
  p.force_limit = limit;
  p.command_timeout = 0.02;
  p.ramp_time = 0.01;
  return p;
}

TEST(ServoLink, ClampsToTheHardwareLimitKeepingTheDirection) {
  ServoLink link(params(3.3), &manual_now);
  link.command(Vec3(6, 8, 0));  // 10 N
  const Vec3 f = link.force_to_render();
  EXPECT_NEAR(f.norm(), 3.3, 1e-12);
  EXPECT_NEAR(f.x() / f.y(), 0.75, 1e-12);
  link.command(Vec3(1, 0, 0));
  EXPECT_EQ(link.force_to_render(), Vec3(1, 0, 0));
}

TEST(ServoLink, NothingCommandedOrNonFiniteRendersZero) {
  ServoLink link(params(), &manual_now);
  EXPECT_EQ(link.force_to_render(), Vec3::Zero());
  link.command(Vec3(std::numeric_limits<double>::quiet_NaN(), 0, 0));
  EXPECT_EQ(link.force_to_render(), Vec3::Zero());
  link.command(Vec3(std::numeric_limits<double>::infinity(), 0, 0));
  EXPECT_EQ(link.force_to_render(), Vec3::Zero());
}

TEST(ServoLink, WatchdogRampsTheForceToZeroWhenTheConsoleStops) {
  ServoLink link(params(), &manual_now);
  link.command(Vec3(0, 0, 2));
  EXPECT_EQ(link.force_to_render(), Vec3(0, 0, 2));
  advance(0.019);  // within command_timeout: zero-order hold
  EXPECT_EQ(link.force_to_render(), Vec3(0, 0, 2));
  advance(0.006);  // 5 ms into the 10 ms ramp
  EXPECT_NEAR(link.force_to_render().z(), 1.0, 1e-6);
  advance(0.006);
  EXPECT_EQ(link.force_to_render(), Vec3::Zero());
  link.command(Vec3(0, 0, 1.5));  // the console is back
  EXPECT_EQ(link.force_to_render(), Vec3(0, 0, 1.5));
}

TEST(ServoLink, FreshnessNoSampleAndStale) {
  ServoLink link(params(), &manual_now);
  ServoSample s;
  EXPECT_EQ(link.latest(s, 0.005), ServoState::kNoSample);
  ServoSample pub;
  pub.position = {0.1, 0.2, 0.3};
  link.publish(pub);
  EXPECT_EQ(link.latest(s, 0.005), ServoState::kOk);
  EXPECT_EQ(s.cycle, 1u);
  EXPECT_EQ(s.pose().p, Vec3(0.1, 0.2, 0.3));
  advance(0.006);
  EXPECT_EQ(link.latest(s, 0.005), ServoState::kStale);
  pub.calibrated = false;
  link.publish(pub);
  EXPECT_EQ(link.latest(s, 0.005), ServoState::kUncalibrated);
}

TEST(ServoLink, AnErrorLatchesZeroForceAndItsText) {
  ServoLink link(params(), &manual_now);
  link.command(Vec3(1, 0, 0));
  EXPECT_EQ(link.force_to_render(), Vec3(1, 0, 0));
  link.publish_error("SDK says: cable pulled");
  link.publish_error("a later error");  // the first text wins
  link.publish(ServoSample{});          // a later good cycle does not clear it
  ServoSample s;
  EXPECT_EQ(link.latest(s, 0.005), ServoState::kError);
  EXPECT_STREQ(s.text.data(), "SDK says: cable pulled");
  link.command(Vec3(1, 0, 0));
  EXPECT_EQ(link.force_to_render(), Vec3::Zero());
  EXPECT_TRUE(link.zero_rendered());
}

TEST(ServoLink, ShutdownRendersZero) {
  ServoLink link(params(), &manual_now);
  link.command(Vec3(1, 0, 0));
  EXPECT_FALSE(link.zero_rendered());
  link.shutdown();
  EXPECT_EQ(link.force_to_render(), Vec3::Zero());
  EXPECT_TRUE(link.zero_rendered());
}

TEST(ButtonClutch, ToggleHoldClutchAndRelease) {
  ButtonClutch toggle(0, 1, true);
  EXPECT_FALSE(toggle.step(0b00));
  EXPECT_TRUE(toggle.step(0b01));   // press: engaged
  EXPECT_TRUE(toggle.step(0b00));   // released: stays engaged
  EXPECT_FALSE(toggle.step(0b10));  // clutch held: disengaged
  EXPECT_TRUE(toggle.step(0b00));   // clutch released: engaged again
  EXPECT_FALSE(toggle.step(0b01));  // press again: off
  EXPECT_FALSE(toggle.step(0b00));
  EXPECT_TRUE(toggle.step(0b01));
  toggle.release();  // after a fault: the operator has to press again
  EXPECT_FALSE(toggle.step(0b00));

  ButtonClutch held_at_start(0, -1, true);
  EXPECT_FALSE(held_at_start.step(0b01));  // a button already held does not toggle
  EXPECT_FALSE(held_at_start.step(0b00));
  EXPECT_TRUE(held_at_start.step(0b01));

  ButtonClutch hold(2, -1, false);
  EXPECT_TRUE(hold.step(0b100));
  EXPECT_FALSE(hold.step(0b000));
}

// The servo thread publishes 200k samples whose fields agree with each other while the loop
// thread reads and commands: no torn sample, cycles only go forward, no lock on either side.
TEST(ServoLink, ConcurrentLoopsNeverSeeATornSample) {
  ServoLink link(params(100.0));
  std::atomic<bool> done{false};
  std::thread servo([&] {
    for (int i = 1; i <= 200000; ++i) {
      ServoSample s;
      s.position = {1.0 * i, 2.0 * i, 3.0 * i};
      s.buttons = static_cast<std::uint32_t>(i);
      link.publish(s);
      const Vec3 f = link.force_to_render();
      if (!(f.x() == f.y() && f.y() == f.z())) std::abort();  // a torn command
    }
    done.store(true);
  });
  std::uint64_t last = 0;
  int torn = 0, backwards = 0;
  for (int k = 0; !done.load(); ++k) {
    ServoSample s;
    link.latest(s, 1e9);
    if (s.cycle > 0) {
      const double i = static_cast<double>(s.buttons);
      torn += !(s.position == std::array<double, 3>{i, 2 * i, 3 * i} && s.cycle == s.buttons);
      backwards += s.cycle < last;
      last = s.cycle;
    }
    link.command(Vec3::Constant(k));
  }
  servo.join();
  EXPECT_EQ(torn, 0);
  EXPECT_EQ(backwards, 0);
}

}  // namespace
}  // namespace teleop
