// The two safety halves in a session over the local link: a stop latched on the remote reaches
// the master only in the remote's packet (so a to-master delay delays it on the master), a stop
// latched on the master holds the remote through the command, and a reset clears both.
#include <gtest/gtest.h>

#include "builtin_registry.h"
#include "press_rig.h"
#include "teleop/engine/local_link.h"
#include "teleop/engine/session.h"

namespace teleop {
namespace {

Vec3 press(double t) { return test::press_at(t, -0.04); }

const RemoteEndpoint& endpoint(const Session& s) {
  return dynamic_cast<const LocalLink&>(s.link()).endpoint();
}

struct SplitRun {
  std::vector<TickRecord> records;
  std::int64_t stop_event_tick = -1;  ///< tick of the first safety_stop event on the master
};

SplitRun run(Session& s, std::int64_t until) {
  SplitRun r;
  TickRecord rec;
  while (!s.finished() && s.ticks_done() < until) {
    s.tick(rec);
    r.records.push_back(rec);
  }
  for (int i = 0; i < s.event_count(); ++i)
    if (s.event(i).kind == kEventSafetyStop && r.stop_event_tick < 0)
      r.stop_event_tick = s.event(i).tick;
  return r;
}

TEST(SplitSafety, RemoteStopShowsOnTheMasterWhenItsPacketArrives) {
  const BlockRegistry reg = test::builtin_registry(press);
  const std::vector<std::string> spike{"faults.ft_spike.start=4", "faults.ft_spike.duration=0.01"};
  for (int delay : {0, 7}) {
    std::vector<std::string> sets = spike;
    sets.push_back("transport.to_master.delay_ms=" + std::to_string(delay));
    const Scenario sc = load_scenario_text(test::press_yaml(7), "split.yaml", "/", sets, reg);
    Session s(sc, reg);
    const SplitRun r = run(s, 1 << 30);
    // The remote latched on its own reading (tick 4001, see SafetySession.ForceSpike...); the
    // master learns it `delay` ticks later, from the packet: outcome, event and zero force.
    EXPECT_TRUE(endpoint(s).safety_state().stopped) << delay;
    EXPECT_EQ(endpoint(s).safety_report().stop_cause,
              static_cast<std::uint8_t>(SafetyCheck::kForceLimit));
    EXPECT_EQ(s.outcome(), Outcome::kSafetyStop) << delay;
    EXPECT_EQ(r.records.back().tick, 4001 + delay) << delay;
    EXPECT_EQ(r.stop_event_tick, 4001 + delay) << delay;
    EXPECT_TRUE(r.records.back().events & kEventSafetyStop);
    EXPECT_TRUE(s.safety_state().checks.stopped);
    EXPECT_EQ(s.safety_state().checks.stop_cause, SafetyCheck::kForceLimit);
    EXPECT_EQ(r.records.back().f_h, (V3{0, 0, 0}));
    // Delayed, the run ends before the remote's later events (holding) reach the master.
    EXPECT_GE(s.safety_state().remote_seen, 1u);
    EXPECT_LE(s.safety_state().remote_seen, endpoint(s).safety_report().count);
    if (delay == 0) {
      EXPECT_EQ(s.safety_state().remote_seen, endpoint(s).safety_report().count);
    }
  }
}

TEST(SplitSafety, RemoteStopIsLatchedOnTheMasterAcrossLostPackets) {
  // Every remote packet after the stop is lost for a while: the master keeps the zero force
  // from the one packet that arrived, and the remote's events are not lost.
  const BlockRegistry reg = test::builtin_registry(press);
  const Scenario sc = load_scenario_text(
      test::press_yaml(7), "split.yaml", "/",
      {"faults.ft_spike.start=4", "faults.ft_spike.duration=0.01", "transport.to_master.loss=0.5"},
      reg);
  Session s(sc, reg);
  run(s, 1 << 30);
  EXPECT_EQ(s.outcome(), Outcome::kSafetyStop);
  bool logged = false;
  for (int i = 0; i < s.event_count(); ++i)
    logged |= s.event(i).kind == kEventSafetyStop &&
              s.event(i).detail == static_cast<std::uint8_t>(SafetyCheck::kForceLimit);
  EXPECT_TRUE(logged);
}

TEST(SplitSafety, MasterBiasStopHoldsTheRemoteThroughTheCommand) {
  const BlockRegistry reg = test::builtin_registry(press);
  const Scenario sc =
      load_scenario_text(test::press_yaml(7), "split.yaml", "/",
                         {"remote.sensor.bias=[0.28, 0, 0]", "remote.sensor.noise_std=0.02",
                          "remote.initial_position=[0, 0, 0.2]"},
                         reg);
  Session s(sc, reg);
  run(s, 1 << 30);
  EXPECT_EQ(s.outcome(), Outcome::kSafetyStop);
  EXPECT_EQ(s.safety_state().checks.stop_cause, SafetyCheck::kSensorBiasDrift);
  EXPECT_TRUE(endpoint(s).safety_state().stopped);
  EXPECT_EQ(endpoint(s).safety_state().stop_cause, SafetyCheck::kSensorBiasDrift);
}

TEST(SplitSafety, ResetOnTheMasterClearsTheRemoteHalfWithTheNextCommand) {
  const BlockRegistry reg = test::builtin_registry(press);
  const Scenario sc =
      load_scenario_text(test::press_yaml(7), "split.yaml", "/",
                         {"faults.ft_spike.start=4", "faults.ft_spike.duration=0.001"}, reg);
  Session s(sc, reg);
  run(s, 1 << 30);
  ASSERT_EQ(s.outcome(), Outcome::kSafetyStop);
  s.reset_safety();
  EXPECT_FALSE(s.safety_state().checks.stopped);
  EXPECT_EQ(s.safety_state().reset_epoch, 1u);
  EXPECT_TRUE(endpoint(s).safety_state().stopped);  // not yet: the command carries it
  run(s, s.ticks_done() + 1);
  EXPECT_FALSE(endpoint(s).safety_state().stopped);
  EXPECT_EQ(endpoint(s).safety_report().reset_epoch, 1u);
  EXPECT_EQ(s.outcome(), Outcome::kRunning);
  run(s, 1 << 30);
  EXPECT_EQ(s.outcome(), Outcome::kSuccess);
  int resets = 0;
  for (int i = 0; i < s.event_count(); ++i) resets += s.event(i).kind == kEventSafetyReset;
  EXPECT_EQ(resets, 1);  // logged by the master only
}

}  // namespace
}  // namespace teleop
