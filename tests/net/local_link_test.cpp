// The local transport: ideal channel == the single-process loop; delays shift the remote by the
// round trip; lossy runs are deterministic with the seed; no allocation in the tick.
#include "teleop/engine/local_link.h"

#include <gtest/gtest.h>

#include <optional>

#include "net_test_util.h"

namespace teleop {
namespace {

using test::kPressYaml;

bool same(const TickRecord& a, const TickRecord& b) {
  return a.p_h == b.p_h && a.p_d == b.p_d && a.p_c == b.p_c && a.p_ee == b.p_ee && a.f_e == b.f_e &&
         a.f_h == b.f_h && a.events == b.events && a.engaged == b.engaged && a.q_c == b.q_c &&
         a.m_ee == b.m_ee && a.normal_force == b.normal_force;
}

TEST(LocalLink, ExplicitIdealLocalTransportIsBitIdenticalToTheDefault) {
  const BlockRegistry reg = test::builtin_registry(test::press_profile);
  const auto a = test::run_yaml(kPressYaml, reg);
  const auto b = test::run_yaml(
      kPressYaml, reg, {"transport.plugin=local", "transport.delay_ms=0", "transport.loss=0"});
  ASSERT_EQ(a.records.size(), b.records.size());
  for (size_t i = 0; i < a.records.size(); ++i) ASSERT_TRUE(same(a.records[i], b.records[i])) << i;
  EXPECT_EQ(b.stats.to_remote_sent, 6000);
  EXPECT_EQ(b.stats.to_master_lost, 0);
}

// The registry's `local` entry (make_local_link: the remote's own blocks, built from the
// scenario) is the same link as the session's in-process one: run it under another id, so the
// session takes it from the registry like any transport, and compare the logs bit for bit.
TEST(LocalLink, TheRegistrysLocalTransportIsBitIdenticalToTheInProcessLink) {
  BlockRegistry reg = test::builtin_registry(test::press_profile);
  const BlockRegistry::Entry* local = reg.find(BlockKind::kTransport, "local");
  ASSERT_NE(local, nullptr);
  EXPECT_EQ(local->origin, "built-in");
  BlockInfo info = local->info;
  info.id = "local_from_registry";
  reg.add(info, local->factory);
  const auto a = test::run_yaml(kPressYaml, reg, {"transport.delay_ms=3", "transport.loss=0.05"});
  const auto b = test::run_yaml(
      kPressYaml, reg,
      {"transport.plugin=local_from_registry", "transport.delay_ms=3", "transport.loss=0.05"});
  ASSERT_EQ(a.records.size(), b.records.size());
  for (size_t i = 0; i < a.records.size(); ++i) ASSERT_TRUE(same(a.records[i], b.records[i])) << i;
  EXPECT_EQ(a.stats.to_master_lost, b.stats.to_master_lost);
  EXPECT_GT(b.stats.to_master_lost, 0);
}

// Remote at remote tick j runs on the master packet of j - d; the master sees it at j + d. The
// plant is time-invariant and the operator still for 0.5 s, so the delayed log is the ideal log
// shifted by the round trip.
TEST(LocalLink, ConstantDelayShiftsTheRemoteByTheRoundTrip) {
  const BlockRegistry reg = test::builtin_registry(test::press_profile);
  const auto ideal = test::run_yaml(kPressYaml, reg);
  const auto delayed = test::run_yaml(kPressYaml, reg, {"transport.delay_ms=5"});
  const size_t rt = 10;
  for (size_t k = rt; k < ideal.records.size(); ++k) {
    for (int i = 0; i < 3; ++i) {
      ASSERT_NEAR(delayed.records[k].p_ee[i], ideal.records[k - rt].p_ee[i], 1e-12) << k;
      ASSERT_NEAR(delayed.records[k].f_e[i], ideal.records[k - rt].f_e[i], 1e-8) << k;
    }
  }
  // The remote answers from its first tick; until that answer arrives (one-way delay) the
  // master renders nothing.
  for (size_t k = 0; k < rt / 2; ++k) EXPECT_EQ(delayed.records[k].f_h, (V3{0, 0, 0})) << k;
  EXPECT_NE(delayed.records[rt / 2].f_h, (V3{0, 0, 0}));
  EXPECT_TRUE(test::event_ticks(delayed, kEventLinkStale).empty());
}

TEST(LocalLink, PerDirectionDelaysAddUp) {
  const BlockRegistry reg = test::builtin_registry(test::press_profile);
  const auto ideal = test::run_yaml(kPressYaml, reg);
  const auto asym = test::run_yaml(
      kPressYaml, reg, {"transport.to_remote.delay_ms=2", "transport.to_master.delay_ms=7"});
  for (size_t k = 9; k < ideal.records.size(); k += 97)
    EXPECT_NEAR(asym.records[k].p_ee[2], ideal.records[k - 9].p_ee[2], 1e-12) << k;
}

TEST(LocalLink, LossyJitteryRunIsDeterministicWithTheSeed) {
  const BlockRegistry reg = test::builtin_registry(test::press_profile);
  const std::vector<std::string> ch = {"transport.delay_ms=20", "transport.jitter_ms=5",
                                       "transport.loss=0.1", "transport.burst.enter=0.01"};
  auto with_seed = [&](const char* s) {
    auto sets = ch;
    sets.push_back(std::string("seed=") + s);
    return test::run_yaml(kPressYaml, reg, sets);
  };
  const auto a = with_seed("4"), b = with_seed("4"), c = with_seed("5");
  ASSERT_EQ(a.records.size(), b.records.size());
  for (size_t i = 0; i < a.records.size(); ++i) ASSERT_TRUE(same(a.records[i], b.records[i])) << i;
  EXPECT_EQ(a.stats.to_master_lost, b.stats.to_master_lost);
  EXPECT_NE(a.stats.to_master_lost, c.stats.to_master_lost);
  EXPECT_GT(a.stats.to_remote_lost, 400);  // ~10% of 6000 plus bursts
  EXPECT_GT(a.stats.to_remote_stale, 0);   // jitter reorders
  // Still converges to the series-spring force: f = K_eq * 20 mm.
  const double k_eq = 500.0 * 2.0e4 / (500.0 + 2.0e4);
  EXPECT_NEAR(a.records.back().f_e[2], k_eq * 0.02, 0.01 * k_eq * 0.02);
  EXPECT_EQ(a.outcome, Outcome::kSuccess);
}

TEST(LocalLink, TickNeverAllocatesThroughAnEmulatedChannel) {
  const BlockRegistry reg = test::builtin_registry(test::press_profile);
  const Scenario sc = load_scenario_text(kPressYaml, "net.yaml", "/",
                                         {"transport.delay_ms=50", "transport.jitter_ms=10",
                                          "transport.loss=0.1", "transport.burst.enter=0.02"},
                                         reg);
  Session s(sc, reg);
  EXPECT_EQ(test::allocations_after_warm_up(s), 0u);
}

TEST(LocalLink, ScenarioErrorsNameTheTransportKey) {
  const BlockRegistry reg = test::builtin_registry();
  // The ScenarioError of the press scenario with `transport` appended (none when it loads).
  const auto error_with = [&](const char* transport) -> std::optional<ScenarioError> {
    try {
      load_scenario_text(std::string(kPressYaml) + transport, "t.yaml", "/", {}, reg);
    } catch (const ScenarioError& e) {
      return e;
    }
    return std::nullopt;
  };
  const auto misspelt = error_with("transport: { plugin: local, delay_m: 3 }\n");
  ASSERT_TRUE(misspelt);
  EXPECT_EQ(misspelt->key(), "transport.delay_m");
  EXPECT_NE(std::string(misspelt->what()).find("did you mean 'delay_ms'"), std::string::npos);
  EXPECT_EQ(misspelt->line(), 15);
  const auto unknown = error_with("transport: { plugin: carrier_pigeon }\n");
  ASSERT_TRUE(unknown);
  EXPECT_EQ(unknown->key(), "transport.plugin");
  EXPECT_NE(std::string(unknown->what()).find("available here: local"), std::string::npos)
      << unknown->what();
  EXPECT_THROW(load_scenario_text(kPressYaml, "t.yaml", "/", {"transport.loss=1.5"}, reg),
               ScenarioError);
}

TEST(LocalLink, ResolvedScenarioKeepsTheTransport) {
  const BlockRegistry reg = test::builtin_registry();
  const Scenario a = load_scenario_text(
      kPressYaml, "t.yaml", "/", {"transport.delay_ms=12.5", "transport.to_master.loss=0.2"}, reg);
  const Scenario b = load_scenario_text(to_yaml(a), "r.yaml", "/", {}, reg);
  EXPECT_EQ(b.transport.scalar("delay_ms"), 12.5);
  EXPECT_EQ(b.transport.scalar("to_master.loss"), 0.2);
  const ChannelParams down = channel_params(b.transport, 1000, false);
  EXPECT_EQ(down.delay_ticks, 13);  // 12.5 ms rounds half away from zero
  EXPECT_EQ(down.loss, 0.2);
  EXPECT_EQ(channel_params(b.transport, 1000, true).loss, 0.0);
}

}  // namespace
}  // namespace teleop
