// Link supervision: stale samples => zero force and a held reference; > 20 misses => controlled
// stop; > 200 ms => disconnected; re-engaging re-aligns both sides; bad packets are dropped.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "net_test_util.h"
#include "session_run.h"
#include "teleop/engine/local_link.h"

namespace teleop {
namespace {

// A link that loses everything in both directions during [from, to) and corrupts the reply of
// tick `corrupt` (non-finite force), around an in-process endpoint.
struct OutagePlan {
  std::int64_t from = -1, to = -1, corrupt = -1;
  const BlockRegistry* registry = nullptr;
};
OutagePlan g_plan;

class OutageLink final : public RemoteLink {
 public:
  explicit OutageLink(std::unique_ptr<RemoteEndpoint> ep) : ep_(std::move(ep)) {}
  void initial_state(RemoteState& out) override { ep_->initial_state(out); }
  bool exchange(std::int64_t tick, const MasterPacket& cmd, RemotePacket& reply) noexcept override {
    const bool out = tick >= g_plan.from && tick < g_plan.to;
    ep_->step(tick, out ? nullptr : &cmd, r_);
    if (out) return false;
    reply = r_;
    if (tick == g_plan.corrupt) reply.ctrl.force_ee.x() = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  LinkStats stats() const noexcept override { return {}; }
  const char* name() const noexcept override { return "outage"; }

 private:
  std::unique_ptr<RemoteEndpoint> ep_;
  RemotePacket r_;
};

// The test transport `outage`, registered like any transport (a registry entry).
void add_outage(BlockRegistry& reg) {
  BlockInfo info;
  info.id = "outage";
  info.kind = BlockKind::kTransport;
  reg.add(info, TransportFactoryFn([](const Scenario& sc, const TransportContext& ctx) {
            return std::unique_ptr<RemoteLink>(std::make_unique<OutageLink>(
                RemoteEndpoint::create(sc, *ctx.registry, ctx.resource_dir)));
          }));
}

const std::string kClutchedYaml =
    test::press_yaml(5, "clutched", "transport: { plugin: outage }\n");

double dist(const V3& a, const V3& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

TEST(LinkSupervision, OutageZeroForceControlledStopDisconnectAndReEngageWithoutAJump) {
  // In contact from ~2.5 s of the press; the operator releases the clutch at 3.5 s and
  // re-engages at 3.8 s, with the stylus elsewhere than where the outage left it.
  BlockRegistry reg = test::clutched_registry(
      [](double t) -> Vec3 {
        const double u = std::clamp((t - 4.0) / 0.5, 0.0, 1.0);  // presses 20 mm more after 4 s
        return test::press_profile(t) + Vec3(t > 3.6 ? 0.01 : 0.0, 0, -0.02 * u);
      },
      [](double t) { return !(t >= 3.5 && t < 3.8); });
  g_plan = {2500, 3000, -1, &reg};
  add_outage(reg);
  const auto r = test::run_yaml(kClutchedYaml, reg);
  ASSERT_EQ(r.records.size(), 5000u);
  EXPECT_EQ(r.outcome, Outcome::kSuccess);
  EXPECT_EQ(test::event_ticks(r, kEventLinkStale), std::vector<std::int64_t>{2503});
  EXPECT_EQ(test::event_ticks(r, kEventLinkStop), std::vector<std::int64_t>{2520});
  EXPECT_EQ(test::event_ticks(r, kEventLinkDisconnected), std::vector<std::int64_t>{2700});
  EXPECT_EQ(test::event_ticks(r, kEventLinkRestored), std::vector<std::int64_t>{3000});
  EXPECT_EQ(test::event_ticks(r, kEventEngaged), (std::vector<std::int64_t>{0, 3800}));

  // In contact before the outage, so force was being rendered.
  EXPECT_GT(std::abs(r.records[2499].f_h[2]), 0.5);
  // Zero force from the 4th missing period until re-engagement.
  for (size_t k = 2503; k < 3800; ++k) ASSERT_EQ(r.records[k].f_h, (V3{0, 0, 0})) << k;
  // Controlled stop: disengaged on the master from the 21st miss until the operator re-engages.
  // (The 21st miss is detected after this tick's mapping step, so from the next tick.)
  EXPECT_EQ(r.records[2520].engaged, 1);
  for (size_t k = 2521; k < 3800; ++k) ASSERT_EQ(r.records[k].engaged, 0) << k;
  // The remote stopped itself too: once the link is back it reports an unchanging pose.
  for (size_t k = 3001; k < 3800; ++k) ASSERT_EQ(r.records[k].p_ee, r.records[3000].p_ee) << k;
  // Re-engaging re-aligns: the command and the robot move continuously although the stylus
  // moved 10 mm while disengaged.
  for (size_t k = 3790; k < 3900; ++k) {
    EXPECT_LT(dist(r.records[k].p_c, r.records[k - 1].p_c), 1e-4) << k;
    EXPECT_LT(dist(r.records[k].p_ee, r.records[k - 1].p_ee), 1e-4) << k;
  }
  EXPECT_LT(dist(r.records[3800].p_h, r.records[3799].p_ee), 1e-9);
  // ... and teleoperation works again: force is rendered after re-engaging.
  EXPECT_GT(std::abs(r.records[4999].f_h[2]), 0.5);
}

TEST(LinkSupervision, ShortGapsRenderZeroForceButDoNotStop) {
  BlockRegistry reg = test::clutched_registry(test::press_profile, [](double) { return true; });
  g_plan = {3000, 3010, -1, &reg};  // 10 missing periods
  add_outage(reg);
  const auto r = test::run_yaml(kClutchedYaml, reg);
  EXPECT_EQ(test::event_ticks(r, kEventLinkStale), std::vector<std::int64_t>{3003});
  EXPECT_TRUE(test::event_ticks(r, kEventLinkStop).empty());
  EXPECT_EQ(test::event_ticks(r, kEventLinkRestored), std::vector<std::int64_t>{3010});
  // Up to 3 periods the feedback still runs on the last remote sample.
  EXPECT_NE(r.records[3002].f_h, (V3{0, 0, 0}));
  EXPECT_EQ(r.records[3005].f_h, (V3{0, 0, 0}));
  EXPECT_NE(r.records[3010].f_h, (V3{0, 0, 0}));
  for (const auto& rec : r.records) ASSERT_EQ(rec.engaged, 1);
}

// A remote in its own process logs its safety events itself; they also travel to the master in
// the feedback packet, so the master's audit log names the check (here the force limit) at the
// tick an in-process run logs it.
TEST(LinkSupervision, RemoteSafetyEventsReachTheMasterInThePacket) {
  BlockRegistry reg = test::clutched_registry(test::press_profile, [](double) { return true; });
  g_plan = {-1, -1, -1, &reg};
  add_outage(reg);
  const std::vector<std::string> sets{"safety.force_limit=5"};
  const auto remote = test::run_yaml(kClutchedYaml, reg, sets);
  const auto local = test::run_yaml(test::press_yaml(5, "clutched"), reg, sets);
  ASSERT_EQ(local.outcome, Outcome::kSafetyStop);
  EXPECT_EQ(remote.outcome, Outcome::kSafetyStop);
  const auto stops = test::event_ticks(remote, kEventSafetyStop);
  ASSERT_EQ(stops.size(), 1u);
  EXPECT_EQ(stops, test::event_ticks(local, kEventSafetyStop));
  for (const SessionEventRecord& e : remote.events) {
    if (e.kind != kEventSafetyStop) continue;
    EXPECT_EQ(e.detail, static_cast<std::uint8_t>(SafetyCheck::kForceLimit));
    EXPECT_GT(e.value, 5.0);
  }
}

TEST(LinkSupervision, NonFiniteRemotePacketIsDroppedAndCounted) {
  BlockRegistry reg = test::clutched_registry(test::press_profile, [](double) { return true; });
  g_plan = {-1, -1, 1000, &reg};
  add_outage(reg);
  const Scenario sc = load_scenario_text(kClutchedYaml, "n.yaml", "/", {}, reg);
  Session s(sc, reg);
  const std::vector<TickRecord> recs = test::tick_to_end(s);
  EXPECT_EQ(s.link_bad_packets(), 1);
  EXPECT_TRUE(recs[1000].events & kEventLinkBadPacket);
  EXPECT_EQ(recs[1000].p_ee, recs[999].p_ee);  // the master kept the last good sample
  for (const auto& x : recs) ASSERT_TRUE(std::isfinite(x.f_h[0]) && std::isfinite(x.f_e[0]));
  int bad_events = 0;
  for (int i = 0; i < s.event_count(); ++i) bad_events += s.event(i).kind == kEventLinkBadPacket;
  EXPECT_EQ(bad_events, 1);
}

// A remote-process endpoint (its own safety supervisor) on the press rig, and its robot's start.
struct PressEndpoint {
  BlockRegistry reg = test::builtin_registry();
  Scenario sc = load_scenario_text(test::kPressYaml, "e.yaml", "/", {}, reg);
  std::unique_ptr<RemoteEndpoint> ep = RemoteEndpoint::create(sc, reg, "");
  RemoteState s0 = [this] {
    RemoteState s;
    ep->initial_state(s);
    return s;
  }();
};

TEST(RemoteEndpoint, HoldsOnStaleStopsAfterMissesAndDropsBadPackets) {
  PressEndpoint rig;
  auto& ep = rig.ep;
  const RemoteState& s0 = rig.s0;
  MasterPacket m;
  m.p_h = s0.ee.p + Vec3(0.01, 0, 0);
  m.q_h = s0.ee.q;
  m.engaged = true;
  m.engage_epoch = 1;
  RemotePacket out;
  std::int64_t k = 0;
  for (; k < 500; ++k) {
    m.seq = static_cast<std::uint64_t>(k + 1);
    ep->step(k, &m, out);
  }
  EXPECT_EQ(out.status, 0u);
  EXPECT_EQ(out.master_seq, 500u);
  EXPECT_NEAR(out.state.ee.p.x(), m.p_h.x(), 1e-4);  // tracked the 10 mm step
  MasterPacket bad = m;
  bad.p_h.y() = std::numeric_limits<double>::infinity();
  ep->step(k++, &bad, out);
  EXPECT_EQ(ep->bad_packets(), 1);
  EXPECT_EQ(out.master_seq, 500u);
  for (int i = 0; i < 3; ++i) ep->step(k++, nullptr, out);
  EXPECT_EQ(out.status, static_cast<std::uint32_t>(kRemoteHolding));  // 4 missing periods
  for (int i = 0; i < 17; ++i) ep->step(k++, nullptr, out);
  EXPECT_EQ(out.status, static_cast<std::uint32_t>(kRemoteHolding | kRemoteStopped));
  EXPECT_TRUE(std::isfinite(out.state.ee.p.y()));
  // Fresh packets of the same engagement keep it stopped; a new engagement releases it.
  m.seq = 600;
  ep->step(k++, &m, out);
  EXPECT_EQ(out.status, static_cast<std::uint32_t>(kRemoteStopped));
  m.seq = 601;
  m.engage_epoch = 2;
  ep->step(k++, &m, out);
  EXPECT_EQ(out.status, 0u);
}

// A remote (re)started under a running, disengaged master must not follow the reference that
// master holds for another robot: it keeps its own pose until an engaged command arrives.
TEST(RemoteEndpoint, NewRemoteHoldsItsPoseUntilTheMasterEngages) {
  PressEndpoint rig;
  auto& ep = rig.ep;
  const RemoteState& s0 = rig.s0;
  MasterPacket m;
  m.p_h = s0.ee.p + Vec3(0, 0, -0.03);  // 30 mm away: where the previous robot was sent
  m.q_h = s0.ee.q;
  m.engaged = false;  // controlled stop on the master: clutch forced open
  m.engage_epoch = 7;
  RemotePacket out;
  std::int64_t k = 0;
  for (; k < 300; ++k) {
    m.seq = static_cast<std::uint64_t>(4000 + k);
    ep->step(k, &m, out);
  }
  EXPECT_NEAR((out.state.ee.p - s0.ee.p).norm(), 0.0, 1e-6);
  EXPECT_NEAR((out.ctrl.p_c - s0.ee.p).norm(), 0.0, 1e-6);
  // The operator re-engages (new epoch): the master's mapping starts from this robot's pose and
  // the remote follows from there, without a step.
  m.engaged = true;
  m.engage_epoch = 8;
  m.p_h = s0.ee.p;
  for (int i = 0; i < 500; ++i, ++k) {
    m.seq = static_cast<std::uint64_t>(4000 + k);
    m.p_h = s0.ee.p + Vec3(0.01 * i / 500.0, 0, 0);
    const Vec3 before = out.ctrl.p_c;
    ep->step(k, &m, out);
    ASSERT_LT((out.ctrl.p_c - before).norm(), 1e-4) << "tick " << k;
  }
  EXPECT_GT(out.state.ee.p.x() - s0.ee.p.x(), 0.005);  // it follows once engaged
}

// Lost commands are bridged at the reference's velocity (a first-order hold): the desired
// position the controller follows keeps moving through a 3-tick gap and does not step when the
// next command arrives (holding and jumping jerked the arm: inertial F/T spikes at 10 % loss).
TEST(RemoteEndpoint, BridgesLostCommandsWithoutAStep) {
  PressEndpoint rig;
  auto& ep = rig.ep;
  const RemoteState& s0 = rig.s0;
  MasterPacket m;
  m.q_h = s0.ee.q;
  m.engaged = true;
  m.engage_epoch = 1;
  RemotePacket out;
  const Vec3 v(0, 0.05e-3, 0);  // 50 mm/s along y, per 1 ms tick
  auto at = [&](std::int64_t k) { return Vec3(s0.ee.p + static_cast<double>(k) * v); };
  double largest = 0.0;
  Vec3 before = s0.ee.p;
  for (std::int64_t k = 0; k < 400; ++k) {
    const bool lost = k >= 200 && k < 203;
    m.seq = static_cast<std::uint64_t>(k + 1);
    m.send_tick = k;
    m.p_h = at(k);
    ep->step(k, lost ? nullptr : &m, out);
    if (k > 100) largest = std::max(largest, (out.ctrl.p_d - before).norm());
    before = out.ctrl.p_d;
  }
  EXPECT_LT(largest, 1.5 * v.norm());  // the reference never steps by more than one tick's motion
  EXPECT_EQ(out.status, 0u);
}

}  // namespace
}  // namespace teleop
