// The two safety halves: the remote's events and stop reach the master through the report,
// in order, across lost packets; the master's stop and resets reach the remote.
#include <gtest/gtest.h>

#include "teleop/core/master_safety.h"
#include "teleop/core/remote_safety.h"

namespace teleop {
namespace {

SafetySupervisor::Params params() {
  return SafetySupervisor::configure(ParamValues::defaults(SafetySupervisor::param_table()), 1000);
}

Wrench force(double fz) {
  Wrench w;
  w.force = Vec3(0, 0, fz);
  return w;
}

// One remote tick with the sensor reading `fz` and a command `p_c`.
void remote_tick(const SafetySupervisor::Params& p, RemoteSafety::State& r, double fz,
                 const Vec3& p_c) {
  RemoteSafety::begin_tick(r);
  RemoteSafety::check_sensor(p, r, force(fz));
  RemoteSafety::check_command(p, r, p_c, Quat::Identity(), Pose{});
  RemoteSafety::end_tick(r);
}

TEST(SafetyHalves, RemoteForceStopReachesTheMasterWithItsEvent) {
  const auto p = params();
  RemoteSafety::State r = RemoteSafety::make_state(Pose{});
  MasterSafety::State m = MasterSafety::make_state(Pose{});
  remote_tick(p, r, 200.0, Vec3::Zero());  // above the 150 N force limit
  EXPECT_TRUE(RemoteSafety::hold(r));
  EXPECT_EQ(r.report.count, 1u);
  EXPECT_EQ(r.report.stop_cause, static_cast<std::uint8_t>(SafetyCheck::kForceLimit));

  MasterSafety::begin_tick(m);
  MasterSafety::receive(m, r.report, true);
  EXPECT_TRUE(MasterSafety::stopped(m));
  EXPECT_EQ(m.checks.stop_cause, SafetyCheck::kForceLimit);
  ASSERT_EQ(m.checks.event_count, 1);
  EXPECT_EQ(m.checks.events[0].check, SafetyCheck::kForceLimit);
  EXPECT_DOUBLE_EQ(m.checks.events[0].value, 200.0);
  // The mirrored stop zeroes the rendered force on the master.
  EXPECT_EQ(MasterSafety::limit_force(p, m, Vec3(0, 0, 3)), Vec3::Zero());
  // The same report again (a repeated packet) adds no event.
  MasterSafety::begin_tick(m);
  MasterSafety::receive(m, r.report, true);
  EXPECT_EQ(m.checks.event_count, 0);
}

TEST(SafetyHalves, EventsBetweenTwoReceivedPacketsArriveInOrder) {
  const auto p = params();
  RemoteSafety::State r = RemoteSafety::make_state(Pose{});
  MasterSafety::State m = MasterSafety::make_state(Pose{});
  // Three onsets on three ticks, the master receives only the last packet.
  remote_tick(p, r, 0.0, Vec3(0, 0, 0.5));  // command rate limit
  remote_tick(p, r, 0.0, Vec3(0, 0, 0.0));  // back inside: no event
  remote_tick(p, r, 0.0, Vec3(0, 0, 2.0));  // rate limit again and outside the box
  ASSERT_EQ(r.report.count, 3u);
  MasterSafety::begin_tick(m);
  MasterSafety::receive(m, r.report, false);
  ASSERT_EQ(m.checks.event_count, 3);
  EXPECT_EQ(m.checks.events[0].check, SafetyCheck::kCommandRate);
  EXPECT_EQ(m.checks.events[1].check, SafetyCheck::kWorkspace);
  EXPECT_EQ(m.checks.events[2].check, SafetyCheck::kCommandRate);
  EXPECT_FALSE(MasterSafety::stopped(m));
  EXPECT_EQ(m.remote_missed, 0);
}

TEST(SafetyHalves, MoreEventsThanSlotsBetweenPacketsAreCounted) {
  const auto p = params();
  RemoteSafety::State r = RemoteSafety::make_state(Pose{});
  MasterSafety::State m = MasterSafety::make_state(Pose{});
  // Onsets on every other tick (rate limit, then the stalled-remote watchdog too).
  for (int i = 0; r.report.count < 12u; ++i) remote_tick(p, r, 0.0, Vec3(0, 0, i % 2 ? 0.0 : 0.5));
  const std::uint32_t n = r.report.count;
  MasterSafety::begin_tick(m);
  MasterSafety::receive(m, r.report, false);
  EXPECT_EQ(m.checks.event_count, SafetyReport::kSlots);
  EXPECT_EQ(m.remote_missed, static_cast<std::int64_t>(n) - SafetyReport::kSlots);
  EXPECT_EQ(m.remote_seen, n);
  // The newest event is the last one the master received.
  EXPECT_EQ(m.checks.events[SafetyReport::kSlots - 1].check,
            r.report.recent[(n - 1) % SafetyReport::kSlots].check);
}

TEST(SafetyHalves, MasterStopHoldsTheRemoteAndResetClearsBothHalves) {
  const auto p = params();
  RemoteSafety::State r = RemoteSafety::make_state(Pose{});
  MasterSafety::State m = MasterSafety::make_state(Pose{});
  // Bias drift latched on the master (a 1 N out-of-contact mean, long enough).
  for (int i = 0; i < 5000 && !MasterSafety::stopped(m); ++i)
    MasterSafety::check_bias(p, m, Vec3(1.0, 0, 0), false);
  ASSERT_TRUE(MasterSafety::stopped(m));
  ASSERT_EQ(MasterSafety::stop_request(m),
            static_cast<std::uint8_t>(SafetyCheck::kSensorBiasDrift));
  RemoteSafety::begin_tick(r);
  RemoteSafety::apply_master_stop(r, MasterSafety::stop_request(m));
  EXPECT_TRUE(RemoteSafety::hold(r));
  EXPECT_EQ(r.checks.event_count, 0);  // silent: the master logged it

  MasterSafety::begin_tick(m);
  MasterSafety::reset(m);
  EXPECT_FALSE(MasterSafety::stopped(m));
  EXPECT_EQ(m.reset_epoch, 1u);
  ASSERT_EQ(m.checks.event_count, 1);
  EXPECT_EQ(m.checks.events[0].check, SafetyCheck::kReset);
  // A packet sent before the remote saw the reset still says "stopped": not latched again.
  RemoteSafety::end_tick(r);
  MasterSafety::receive(m, r.report, true);
  EXPECT_FALSE(MasterSafety::stopped(m));
  // The remote applies the reset from the next command, silently.
  EXPECT_TRUE(RemoteSafety::apply_reset(r, m.reset_epoch, Pose{}));
  EXPECT_FALSE(RemoteSafety::apply_reset(r, m.reset_epoch, Pose{}));
  RemoteSafety::begin_tick(r);
  EXPECT_FALSE(RemoteSafety::hold(r));
  EXPECT_EQ(r.checks.event_count, 0);
  EXPECT_EQ(r.report.reset_epoch, 1u);
}

}  // namespace
}  // namespace teleop
