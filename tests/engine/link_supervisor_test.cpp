// The master's link watchdog on a scripted sequence of fresh and missing packets.
#include "teleop/engine/link_supervisor.h"

#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "teleop/engine/remote_link.h"

namespace teleop {
namespace {

struct Watch {
  SupervisionParams p;  // stale 3, stop 20, disconnect 200 ticks
  std::unique_ptr<EventLog> log = std::make_unique<EventLog>();
  LinkSupervisor sup{p, TickClock{1000}};
  std::int64_t tick = 0;

  std::uint32_t step(bool fresh, bool clutch = true, bool bad = false) {
    std::uint32_t events = 0;
    log->set_tick(tick++);
    sup.update(fresh, bad, clutch, *log, events);
    return events;
  }
  std::vector<std::uint32_t> kinds() const {
    std::vector<std::uint32_t> k;
    for (int i = 0; i < log->count(); ++i) k.push_back(log->at(i).kind);
    return k;
  }
};

TEST(LinkSupervisor, NothingIsSupervisedBeforeTheFirstPacket) {
  Watch w;
  for (int i = 0; i < 500; ++i) EXPECT_EQ(w.step(false), 0u);
  EXPECT_FALSE(w.sup.up());
  EXPECT_FALSE(w.sup.feedback_ok());
  EXPECT_EQ(w.log->count(), 0);
}

TEST(LinkSupervisor, StaleThenStopThenDisconnectedEachOnceThenRestored) {
  Watch w;
  w.step(true);
  EXPECT_TRUE(w.sup.feedback_ok());
  for (int i = 1; i <= 3; ++i) EXPECT_EQ(w.step(false), 0u) << i;  // tolerated
  EXPECT_TRUE(w.sup.feedback_ok());
  EXPECT_EQ(w.step(false), kEventLinkStale);  // the 4th miss
  EXPECT_FALSE(w.sup.feedback_ok());
  for (int i = 5; i <= 20; ++i) EXPECT_EQ(w.step(false), 0u) << i;
  EXPECT_FALSE(w.sup.blocked());
  EXPECT_EQ(w.step(false), kEventLinkStop);  // the 21st
  EXPECT_TRUE(w.sup.blocked());
  for (int i = 22; i <= 200; ++i) w.step(false);
  EXPECT_EQ(w.step(false), kEventLinkDisconnected);  // the 201st: > 200 ms
  EXPECT_EQ(w.log->at(0).value, 0.004);              // the age in seconds
  EXPECT_EQ(w.step(true), kEventLinkRestored);
  EXPECT_EQ(w.sup.age(), 0);
  EXPECT_EQ(w.kinds(), (std::vector<std::uint32_t>{kEventLinkStale, kEventLinkStop,
                                                   kEventLinkDisconnected, kEventLinkRestored}));
  // Still blocked: the operator holds the clutch; released with the link back, unblocked.
  EXPECT_TRUE(w.sup.blocked());
  w.step(true, false);
  EXPECT_FALSE(w.sup.blocked());
}

TEST(LinkSupervisor, BadPacketsAreCountedAndLoggedOncePerOutage) {
  Watch w;
  w.step(true);
  EXPECT_EQ(w.step(false, true, true), kEventLinkBadPacket);
  EXPECT_EQ(w.step(false, true, true), kEventLinkBadPacket);  // the bit, not the event
  EXPECT_EQ(w.sup.bad_packets(), 2);
  EXPECT_EQ(w.log->count(), 1);
  w.step(true);
  w.step(false, true, true);
  EXPECT_EQ(w.log->count(), 2);  // a new outage
}

}  // namespace
}  // namespace teleop
