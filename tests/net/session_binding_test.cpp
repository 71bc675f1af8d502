// One master per remote, one remote per master (session_binding.h): binding, rejection of a
// second master, replayed and out-of-order packets, release and disconnect, a restarted remote.
#include "teleop/net/session_binding.h"

#include <gtest/gtest.h>

namespace teleop::net {
namespace {

using MV = MasterBinding::Verdict;
using RV = RemoteBinding::Verdict;

constexpr std::uint64_t kRemote = 0xabc;
const MasterSession kA{0x1111, 7}, kB{0x2222, 1};

MasterOffer cmd(MasterSession s, std::uint64_t seq, std::uint32_t engage = 100,
                std::uint64_t target = kRemote) {
  return {s, target, MasterRequest::kCommand, seq, engage};
}
MasterOffer join(MasterSession s) { return {s, 0, MasterRequest::kJoin, 0, 0}; }

TEST(MasterBinding, BindsTheFirstMasterAndRejectsASecondOneByName) {
  MasterBinding b(kRemote, 200);
  EXPECT_EQ(b.offer(0, join(kA)), MV::kBound);
  EXPECT_EQ(b.bound(), kA);
  EXPECT_EQ(b.offer(1, join(kB)), MV::kRejected);
  EXPECT_EQ(b.last_rejected(), kB);  // the second master is named in the feedback
  EXPECT_EQ(b.offer(2, cmd(kA, 1)), MV::kAccept);
  for (std::uint64_t s = 1; s <= 50; ++s) EXPECT_EQ(b.offer(2, cmd(kB, s, 5, 0)), MV::kRejected);
  EXPECT_EQ(b.offer(3, cmd(kA, 2)), MV::kAccept);
  EXPECT_EQ(b.bound(), kA);
  EXPECT_EQ(b.rejected_count(), 51);
  EXPECT_EQ(b.replayed_count(), 0);
}

TEST(MasterBinding, ReplayedAndOutOfOrderCommandsAreDroppedAndCounted) {
  MasterBinding b(kRemote, 200);
  EXPECT_EQ(b.offer(0, cmd(kA, 1, 100)), MV::kBound);  // a command can bind a free remote
  EXPECT_EQ(b.offer(1, cmd(kA, 2, 100)), MV::kAccept);
  EXPECT_EQ(b.offer(2, cmd(kA, 2, 100)), MV::kReplayed);  // the same seq again
  EXPECT_EQ(b.offer(2, cmd(kA, 1, 100)), MV::kReplayed);  // an older one
  EXPECT_EQ(b.offer(3, cmd(kA, 3, 101)), MV::kAccept);    // a new engagement
  EXPECT_EQ(b.offer(4, cmd(kA, 9, 100)), MV::kReplayed);  // newer seq, older engagement epoch
  EXPECT_EQ(b.offer(5, cmd(kA, 4, 101)), MV::kAccept);
  // An older session of the bound station (a recording of an earlier run) is a replay too.
  EXPECT_EQ(b.offer(6, cmd({kA.id, kA.epoch - 1}, 50, 101)), MV::kReplayed);
  EXPECT_EQ(b.replayed_count(), 4);
  EXPECT_EQ(b.rejected_count(), 0);
  // Engagement epochs are salted and compared modulo 2^32.
  MasterBinding w(kRemote, 200);
  EXPECT_EQ(w.offer(0, cmd(kA, 1, 0xffffffffu)), MV::kBound);
  EXPECT_EQ(w.offer(1, cmd(kA, 2, 0)), MV::kAccept);  // wrapped: newer
  EXPECT_EQ(w.offer(2, cmd(kA, 3, 0xfffffffeu)), MV::kReplayed);
}

TEST(MasterBinding, ANewerSessionOfTheSameStationTakesOver) {
  MasterBinding b(kRemote, 200);
  EXPECT_EQ(b.offer(0, cmd(kA, 500)), MV::kBound);
  const MasterSession reset{kA.id, kA.epoch + 1};  // the GUI's Reset: a new link, seq from 1
  EXPECT_EQ(b.offer(1, join(reset)), MV::kKeep);   // joining: the old session still runs
  EXPECT_EQ(b.offer(1, cmd(kA, 501)), MV::kAccept);
  EXPECT_EQ(b.bound(), kA);
  // A newer session that is dropped before it runs releases nothing it did not hold.
  EXPECT_EQ(b.offer(2, {reset, kRemote, MasterRequest::kRelease, 0, 0}), MV::kKeep);
  EXPECT_EQ(b.offer(2, cmd(kA, 502)), MV::kAccept);
  // Its first command takes over; the old link's last commands are replays.
  EXPECT_EQ(b.offer(3, cmd(reset, 1)), MV::kBound);
  EXPECT_EQ(b.offer(3, cmd(reset, 2)), MV::kAccept);
  EXPECT_EQ(b.offer(4, cmd(kA, 503)), MV::kReplayed);
  EXPECT_EQ(b.bound(), reset);
}

TEST(MasterBinding, FreeAgainAfterReleaseOrDisconnect) {
  MasterBinding b(kRemote, 200);
  EXPECT_EQ(b.offer(0, cmd(kA, 1)), MV::kBound);
  EXPECT_EQ(b.offer(1, cmd(kA, 2)), MV::kAccept);
  // A release older than the newest command (a replayed release) does not free the remote.
  EXPECT_EQ(b.offer(2, {kA, kRemote, MasterRequest::kRelease, 1, 0}), MV::kReplayed);
  EXPECT_EQ(b.offer(3, {kA, kRemote, MasterRequest::kRelease, 2, 0}), MV::kReleased);
  EXPECT_EQ(b.bound().id, 0u);
  EXPECT_EQ(b.offer(4, join(kB)), MV::kBound);
  // Disconnect: silent for more than 200 ticks. Joins keep the binding alive.
  EXPECT_FALSE(b.expire(204));
  EXPECT_EQ(b.offer(150, join(kB)), MV::kKeep);
  EXPECT_FALSE(b.expire(350));
  EXPECT_TRUE(b.expire(351));
  EXPECT_EQ(b.bound().id, 0u);
  EXPECT_EQ(b.offer(352, join(kA)), MV::kBound);
}

TEST(MasterBinding, AReleasedSessionCannotBeReplayedIntoAFreeRemote) {
  MasterBinding b(kRemote, 200);
  EXPECT_EQ(b.offer(0, cmd(kA, 1, 100)), MV::kBound);
  EXPECT_EQ(b.offer(1, cmd(kA, 2, 100)), MV::kAccept);
  EXPECT_EQ(b.offer(2, {kA, kRemote, MasterRequest::kRelease, 2, 0}), MV::kReleased);
  // The free remote: the released session's old, and even newer, packets are replays.
  EXPECT_EQ(b.offer(3, cmd(kA, 1, 100)), MV::kReplayed);
  EXPECT_EQ(b.offer(3, cmd(kA, 3, 100)), MV::kReplayed);
  EXPECT_EQ(b.offer(3, join(kA)), MV::kReplayed);
  EXPECT_EQ(b.offer(3, cmd({kA.id, kA.epoch - 1}, 9, 100)), MV::kReplayed);
  EXPECT_EQ(b.bound().id, 0u);
  EXPECT_EQ(b.offer(4, join({kA.id, kA.epoch + 1})), MV::kBound);  // a new session of it may
  // After a disconnect the same session may come back, with newer commands only.
  MasterBinding d(kRemote, 10);
  EXPECT_EQ(d.offer(0, cmd(kA, 5, 100)), MV::kBound);
  EXPECT_TRUE(d.expire(11));
  EXPECT_EQ(d.offer(12, cmd(kA, 5, 100)), MV::kReplayed);
  EXPECT_EQ(d.offer(12, cmd(kA, 6, 100)), MV::kBound);
  // A session bound by its join, silent until its first command (a GUI not started yet): the
  // join's engagement epoch (0) is no reference for the salted epochs that follow.
  MasterBinding g(kRemote, 10);
  EXPECT_EQ(g.offer(0, join(kA)), MV::kBound);
  EXPECT_TRUE(g.expire(11));
  EXPECT_EQ(g.offer(500, cmd(kA, 1, 0x90000000u)), MV::kBound);
  EXPECT_EQ(g.offer(501, cmd(kA, 2, 0x90000000u)), MV::kAccept);
}

TEST(MasterBinding, CommandsForAnotherRemoteAndMalformedOnesAreRejected) {
  MasterBinding b(kRemote, 200);
  EXPECT_EQ(b.offer(0, cmd(kA, 1, 100, 0x999)), MV::kRejected);  // meant for another remote
  EXPECT_EQ(b.offer(0, cmd({0, 1}, 1)), MV::kRejected);          // no identity
  EXPECT_EQ(b.offer(0, cmd(kA, 0)), MV::kRejected);              // a command without seq
  EXPECT_EQ(b.offer(0, {kA, 0, static_cast<MasterRequest>(9), 1, 0}), MV::kRejected);
  EXPECT_EQ(b.bound().id, 0u);
  EXPECT_EQ(b.rejected_count(), 4);
}

TEST(RemoteBinding, AcceptsOneRemoteServingThisSessionAndReportsBusy) {
  RemoteBinding m(kA, 200);
  EXPECT_EQ(m.target(0), 0u);
  // A remote serving another master that turned this one away: busy.
  EXPECT_EQ(m.offer(0, {kRemote, kB, kA, 10}), RV::kBusy);
  // It turned away another session of this station while it serves another one: busy too.
  EXPECT_EQ(m.offer(0, {kRemote, kB, {kA.id, kA.epoch - 1}, 10}), RV::kBusy);
  // A remote serving nobody yet (has not seen the join): neither busy nor usable.
  EXPECT_EQ(m.offer(0, {kRemote, {}, {}, 11}), RV::kForeign);
  EXPECT_EQ(m.offer(1, {kRemote, kA, {}, 12}), RV::kBound);
  EXPECT_EQ(m.target(1), kRemote);
  EXPECT_EQ(m.offer(2, {kRemote, kA, {}, 13}), RV::kAccept);
  EXPECT_EQ(m.offer(3, {kRemote, kA, {}, 13}), RV::kReplayed);
  EXPECT_EQ(m.offer(3, {kRemote, kA, {}, 5}), RV::kReplayed);
  // A second remote that also bound to this session (two servers on one namespace): ignored.
  EXPECT_EQ(m.offer(4, {0xdef, kA, {}, 1}), RV::kForeign);
  EXPECT_EQ(m.offer(5, {kRemote, kA, {}, 14}), RV::kAccept);
  // Serving a newer session of this station (a GUI Reset took over): still this station's.
  EXPECT_EQ(m.offer(6, {kRemote, {kA.id, kA.epoch + 1}, {}, 15}), RV::kAccept);
  EXPECT_EQ(m.foreign_count(), 2);
  EXPECT_EQ(m.replayed_count(), 2);
}

TEST(RemoteBinding, ARestartedRemoteIsAcceptedOnlyAfterTheOldOneIsDisconnected) {
  RemoteBinding m(kA, 200);
  EXPECT_EQ(m.offer(0, {kRemote, kA, {}, 1}), RV::kBound);
  EXPECT_EQ(m.offer(100, {0xdef, kA, {}, 1}), RV::kForeign);
  EXPECT_EQ(m.target(200), kRemote);
  EXPECT_EQ(m.target(201), 0u);  // declared disconnected: commands go to any free remote
  EXPECT_EQ(m.offer(300, {0xdef, kA, {}, 2}), RV::kBound);
  EXPECT_EQ(m.bound_remote(), 0xdefu);
  EXPECT_EQ(m.target(300), 0xdefu);
}

TEST(SessionIds, StationIsStableSessionsIncreaseIdsDiffer) {
  EXPECT_NE(station_id(), 0u);
  EXPECT_EQ(station_id(), station_id());
  const std::uint32_t a = next_session_epoch(), b = next_session_epoch();
  EXPECT_GT(b, a);
  EXPECT_NE(random_id(), random_id());
}

}  // namespace
}  // namespace teleop::net
