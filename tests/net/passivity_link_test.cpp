// Time-domain passivity across the link: off changes nothing, the energies travel with the
// packets through a lossy delayed channel, implausible energies are dropped, the tick stays
// allocation-free.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "net_test_util.h"
#include "teleop/core/passivity.h"
#include "teleop/engine/channel.h"
#include "teleop/engine/local_link.h"

namespace teleop {
namespace {

using test::kPressYaml;

const std::vector<std::string> kDelayedLossy = {"transport.delay_ms=50", "transport.loss=0.1"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

TEST(PassivityLink, OffIsBitIdenticalToNoPassivitySection) {
  const BlockRegistry reg = test::builtin_registry(test::press_profile);
  const auto a = test::run_yaml(kPressYaml, reg, kDelayedLossy);
  const auto b = test::run_yaml(kPressYaml, reg, with(kDelayedLossy, {"passivity.mode=off"}));
  ASSERT_EQ(a.records.size(), b.records.size());
  EXPECT_EQ(std::memcmp(a.records.data(), b.records.data(), a.records.size() * sizeof(TickRecord)),
            0);
  EXPECT_EQ(b.records.back().e_in, 0.0);
}

// The press rig over 50 ms + 50 ms with 10% loss: both schemes keep their observers
// non-negative (po_pc to rounding; tdpa within one tick's prediction error) and the press still
// reaches the series-spring force.
TEST(PassivityLink, PressOverADelayedLossyLinkStaysPassiveAndReachesTheForce) {
  const BlockRegistry reg = test::builtin_registry(test::press_profile);
  const double k_eq = 500.0 * 2.0e4 / (500.0 + 2.0e4);
  for (const char* mode : {"po_pc", "tdpa"}) {
    SCOPED_TRACE(mode);
    const auto r = test::run_yaml(
        kPressYaml, reg,
        with(kDelayedLossy, {std::string("passivity.mode=") + mode, "passivity.power_scale=3.33"}));
    EXPECT_EQ(r.outcome, Outcome::kSuccess);
    double min_obs = 0.0, min_remote = 0.0, max_f = 0.0;
    for (const TickRecord& t : r.records) {
      min_obs = std::min(min_obs, t.e_obs);
      min_remote = std::min(min_remote, t.e_obs_remote);
      max_f = std::max(max_f, std::abs(t.f_e[2]));
    }
    const TickRecord& last = r.records.back();
    EXPECT_GT(last.e_in, 0.0);
    EXPECT_GE(min_obs, -1e-3 * last.e_in);
    EXPECT_GE(min_remote, -1e-3 * last.e_in * 3.33);
    EXPECT_NEAR(last.f_e[2], k_eq * 0.02, 0.05 * k_eq * 0.02);
    EXPECT_LT(max_f, 1.2 * k_eq * 0.02);
  }
}

// The remote port's budget can only come from master packets that arrived: through a channel
// losing 30% of them with a 20-tick delay, at every tick the budget is at most kappa times the
// master's input 20 ticks earlier, the remote never outputs more than its budget, and the
// cumulative energy makes up for the lost packets as soon as one arrives.
TEST(PassivityLink, TdpaThroughALossyChannelNeverOutputsMoreThanItReceived) {
  ParamValues v = ParamValues::defaults(Passivity::param_table());
  v.set_text("mode", "tdpa");
  v.set_scalar("power_scale", 2.0);
  const auto p = Passivity::configure(v, 1000, Passivity::Side::kRemote);
  ChannelParams cp;
  cp.delay_ticks = 20;
  cp.loss = 0.3;
  Channel<MasterPacket> ch(cp, 42);
  Passivity::State s = Passivity::make_state();
  std::vector<double> sent;
  Vec3 ref = Vec3(0, 0, 0);
  const double K = 5000.0;
  MasterPacket in, out;
  double e_master = 0.0;
  for (int k = 0; k < 4000; ++k) {
    // The master puts energy in at a varying rate; the reference presses and releases a spring.
    out.seq = static_cast<std::uint64_t>(k) + 1;
    e_master += 1e-3 * (1.0 + 0.9 * std::sin(0.01 * k));
    out.energy_in = e_master;
    out.p_h = Vec3(0, 0, -0.004 * (1.0 - std::cos(2 * M_PI * k / 1000.0)));
    sent.push_back(out.energy_in);
    ch.push(k, out.seq, out);
    if (ch.pop(k, in)) Passivity::receive(p, s, in.energy_in);
    const Vec3 f(0, 0, -K * std::max(0.0, -ref.z()));
    ref = Passivity::step_remote(p, s, out.p_h, f);
    const double allowed = k >= 20 ? 2.0 * sent[static_cast<size_t>(k - 20)] : 0.0;
    ASSERT_LE(s.budget, allowed + 1e-15) << k;
    // The trapezoidal booking uses the force at the end of a step, which the limiter predicts
    // from the force at its start: allow that second-order term.
    ASSERT_LE(s.e_out, s.budget + 1e-6) << k;
  }
  EXPECT_GT(ch.stats().lost, 1000);
  EXPECT_GT(s.e_diss, 0.0);  // the budget did limit some steps
  EXPECT_GT(s.budget, 0.9 * 2.0 * sent[4000 - 21]);
}

TEST(PassivityLink, PacketsWithImplausibleEnergyAreDropped) {
  MasterPacket m;
  EXPECT_TRUE(plausible(m));
  for (double e : {-1e-3, std::nan(""), HUGE_VAL, 2 * kMaxPacketEnergy}) {
    m.energy_in = e;
    EXPECT_FALSE(plausible(m)) << e;
  }
  RemotePacket r;
  EXPECT_TRUE(plausible(r));
  r.energy_obs = -0.5;  // a remote observer may be slightly negative: still plausible
  EXPECT_TRUE(plausible(r));
  for (double RemotePacket::*f :
       {&RemotePacket::energy_in, &RemotePacket::energy_obs, &RemotePacket::energy_diss}) {
    RemotePacket bad;
    bad.*f = std::nan("");
    EXPECT_FALSE(plausible(bad));
    bad.*f = 1e7;
    EXPECT_FALSE(plausible(bad));
  }
}

// tdpa through a jittery, lossy channel: no allocation in the tick, no packet judged implausible,
// energy booked.
TEST(PassivityLink, TickNeverAllocatesWithTdpaThroughAnEmulatedChannel) {
  const BlockRegistry reg = test::builtin_registry(test::press_profile);
  const Scenario sc = load_scenario_text(
      kPressYaml, "net.yaml", "/",
      with(kDelayedLossy, {"transport.jitter_ms=10", "passivity.mode=tdpa"}), reg);
  Session s(sc, reg);
  EXPECT_EQ(test::allocations_after_warm_up(s), 0u);
  EXPECT_EQ(s.link_bad_packets(), 0);
  EXPECT_GT(s.passivity_state().e_in, 0.0);
}

TEST(PassivityLink, ScenarioErrorsNameThePassivityKey) {
  const BlockRegistry reg = test::builtin_registry();
  try {
    load_scenario_text(kPressYaml, "p.yaml", "/", {"passivity.mode=wave"}, reg);
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("passivity.mode"), std::string::npos) << e.what();
  }
  try {
    load_scenario_text(kPressYaml, "p.yaml", "/", {"passivity.max_dampin=3"}, reg);
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'max_damping'"), std::string::npos)
        << e.what();
  }
  const Scenario a = load_scenario_text(kPressYaml, "p.yaml", "/", {"passivity.mode=tdpa"}, reg);
  const Scenario b = load_scenario_text(to_yaml(a), "r.yaml", "/", {}, reg);
  EXPECT_EQ(b.passivity.text("mode"), "tdpa");
}

}  // namespace
}  // namespace teleop
