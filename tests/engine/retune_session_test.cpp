// Live parameters at a tick boundary (Session::retune, issue #18): a retune of a live key swaps
// the new blocks in between two ticks with the state kept (no replay: the ticks before it are
// those of the un-retuned run, time goes on, the change is logged at that tick); a non-live key
// asks for a rebuild; a bad value is refused naming the key and changes nothing; the swap does
// not allocate.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "alloc_guard.h"
#include "builtin_registry.h"
#include "press_rig.h"
#include "teleop/engine/run_writer.h"
#include "teleop/engine/session.h"

namespace teleop {
namespace {

constexpr int kSwitch = 1000;  // t = 1 s: the stylus moves, the tool reaches the wall at 2 s

BlockRegistry rig_registry() {
  return test::builtin_registry([](double t) { return test::press_at(t, -0.04); });
}

Scenario rig(const BlockRegistry& reg, std::vector<std::string> sets = {}) {
  sets.push_back("safety.render_force_rate=1e7");  // the rendered force is exactly K_h-shaped
  return load_scenario_text(test::press_yaml(8), "press.yaml", "/", sets, reg);
}

// Runs `sc` to the end; at tick `at` (if >= 0) retunes to `edited` first.
std::vector<TickRecord> run(const Scenario& sc, const BlockRegistry& reg, int at = -1,
                            const Scenario* edited = nullptr, Retune* result = nullptr) {
  Session s(sc, reg);
  std::vector<TickRecord> out;
  TickRecord rec;
  while (!s.finished()) {
    if (static_cast<int>(s.ticks_done()) == at) {
      Retune r = s.retune(*edited, reg);
      if (result) *result = std::move(r);
    }
    s.tick(rec);
    out.push_back(rec);
  }
  return out;
}

bool same(const V3& a, const V3& b) { return std::memcmp(a.data(), b.data(), sizeof(V3)) == 0; }

// The motion and the force of two records are bit for bit the same.
bool same_record(const TickRecord& a, const TickRecord& b) {
  return a.tick == b.tick && a.t == b.t && same(a.p_h, b.p_h) && same(a.p_d, b.p_d) &&
         same(a.p_c, b.p_c) && same(a.p_ee, b.p_ee) && same(a.f_e, b.f_e) && same(a.f_h, b.f_h);
}

void expect_retuned_at(const std::vector<TickRecord>& log, int at) {
  for (const TickRecord& r : log)
    ASSERT_EQ((r.events & kEventParamsRetuned) != 0, r.tick == at) << r.tick;
}

// A run of `old_sc` retuned to `new_sc` at kSwitch, and the same run without the retune.
struct Switched {
  Retune retune;
  std::vector<TickRecord> retuned, before;
};

// Runs both and checks what every live retune gives: the same length, the ticks before the
// switch bit-identical to the un-retuned run, the event at the switch and nowhere else.
Switched switch_at(const Scenario& old_sc, const Scenario& new_sc, const BlockRegistry& reg) {
  Switched s;
  s.retuned = run(old_sc, reg, kSwitch, &new_sc, &s.retune);
  s.before = run(old_sc, reg);
  EXPECT_TRUE(s.retune.live) << s.retune.reason;
  EXPECT_EQ(s.retuned.size(), s.before.size());
  for (int i = 0; i < kSwitch; ++i) EXPECT_TRUE(same_record(s.retuned[i], s.before[i])) << i;
  expect_retuned_at(s.retuned, kSwitch);
  return s;
}

// K_h of the (stateless) virtual spring-damper: the scripted stylus ignores the force, so from
// tick N on the run is exactly the one that had the new K_h from the start, before N exactly
// the un-retuned one, and time runs on without a restart.
TEST(Retune, FeedbackStiffnessSwitchesExactlyAtTheTick) {
  const BlockRegistry reg = rig_registry();
  const Scenario old_sc = rig(reg);
  const Scenario new_sc = rig(reg, {"feedback.stiffness=300"});
  const auto [r, retuned, before] = switch_at(old_sc, new_sc, reg);
  const auto after = run(new_sc, reg);
  EXPECT_EQ(r.changed, std::vector<std::string>{"feedback.stiffness"});
  ASSERT_EQ(retuned.size(), after.size());
  for (size_t i = 0; i < retuned.size(); ++i) {
    ASSERT_EQ(retuned[i].tick, static_cast<std::int64_t>(i));
    ASSERT_TRUE(same_record(retuned[i], i < kSwitch ? before[i] : after[i])) << i;
  }
  // Settled: 150 N/m renders 2.9 N, 300 N/m would render 5.9 N and is capped at the device's 3.3.
  EXPECT_LT(std::abs(before.back().f_h[2]), 3.0);
  EXPECT_NEAR(std::abs(retuned.back().f_h[2]), 3.3, 1e-9);
}

// K_P of the admittance: the filter state is kept, so p_c does not jump at the switch, and the
// press settles on the new series stiffness K_P K_w / (K_P + K_w) times the 20 mm overlap.
TEST(Retune, AdmittanceStiffnessKeepsTheStateAndSettlesOnTheNewGain) {
  const BlockRegistry reg = rig_registry();
  const Scenario old_sc = rig(reg);
  const auto [r, retuned, before] = switch_at(old_sc, rig(reg, {"controller.stiffness=1000"}), reg);
  // No jump: the step of p_c across the switch is that of the un-retuned run, to 1 um.
  const auto step = [](const std::vector<TickRecord>& log) {
    return log[kSwitch].p_c[2] - log[kSwitch - 1].p_c[2];
  };
  EXPECT_NEAR(step(retuned), step(before), 1e-6);
  const auto settled = [](double kp) { return kp * 2e4 / (kp + 2e4) * 0.02; };
  EXPECT_NEAR(std::abs(before.back().f_e[2]), settled(500), 0.05 * settled(500));
  EXPECT_NEAR(std::abs(retuned.back().f_e[2]), settled(1000), 0.05 * settled(1000));
}

// f_th of the reference saturation: 50 N never trips at the rig's 9.8 N; retuned to 5 N before
// contact, it latches in contact and bounds the force near the new threshold.
TEST(Retune, SaturationThresholdTakesEffectFromTheTick) {
  const BlockRegistry reg = rig_registry();
  const Scenario old_sc =
      rig(reg, {"controller.saturation.enabled=true", "controller.saturation.threshold=50"});
  Scenario new_sc = old_sc;
  new_sc.controller.values.set_vec3("saturation.threshold", Vec3::Constant(5.0));
  const auto [r, retuned, before] = switch_at(old_sc, new_sc, reg);
  auto saturated = [](const std::vector<TickRecord>& log) {
    int n = 0;
    for (const TickRecord& t : log) n += (t.events & kEventSaturationOn) ? 1 : 0;
    return n;
  };
  EXPECT_EQ(saturated(before), 0);
  EXPECT_GE(saturated(retuned), 1);
  EXPECT_LT(std::abs(retuned.back().f_e[2]), 6.0);
  EXPECT_GT(std::abs(before.back().f_e[2]), 9.0);
}

// A key that is not live asks for a rebuild and the session goes on untouched.
TEST(Retune, NonLiveKeyAsksForARebuildAndChangesNothing) {
  const BlockRegistry reg = rig_registry();
  const Scenario old_sc = rig(reg);
  for (const char* set :
       {"controller.tool.mass=0.5", "remote.wall.stiffness=1e4", "seed=7", "rate_hz=500"}) {
    const Scenario new_sc = rig(reg, {set});
    Retune r;
    const auto retuned = run(old_sc, reg, kSwitch, &new_sc, &r);
    EXPECT_FALSE(r.live) << set;
    const std::string key = std::string(set).substr(0, std::string(set).find('='));
    EXPECT_NE(r.reason.find("'" + key + "' is not live"), std::string::npos) << r.reason;
    const auto before = run(old_sc, reg);
    ASSERT_EQ(retuned.size(), before.size());
    for (size_t i = 0; i < before.size(); ++i)
      ASSERT_TRUE(same_record(retuned[i], before[i])) << set << " " << i;
    expect_retuned_at(retuned, -1);
  }
  Scenario other_plugin = old_sc;
  other_plugin.feedback = {"none", {}};
  const Retune plugin = prepare_retune(old_sc, other_plugin, reg);
  EXPECT_FALSE(plugin.live);
  EXPECT_EQ(plugin.reason, "key 'feedback.plugin' is not live");
  // Nothing changed (the teleop modes have their own live path): nothing to do.
  const Retune none = prepare_retune(old_sc, rig(reg, {"teleop.motion_scale=0.5"}), reg);
  EXPECT_FALSE(none.live);
  EXPECT_TRUE(none.changed.empty());
  EXPECT_TRUE(none.reason.empty());
}

// Over dds the controller runs in teleop-remote: its keys rebuild, the feedback's stay live.
TEST(Retune, ControllerKeysRebuildWhenTheRemoteIsAnotherProcess) {
  const BlockRegistry reg = rig_registry();
  Scenario running = rig(reg);
  running.transport.set_text("plugin", "dds");
  Scenario edited = running;
  edited.controller.values.set_vec3("stiffness", Vec3::Constant(800.0));
  const Retune r = prepare_retune(running, edited, reg);
  EXPECT_FALSE(r.live);
  EXPECT_NE(r.reason.find("remote process"), std::string::npos) << r.reason;
  edited = running;
  edited.feedback.values.set_vec3("damping", Vec3::Constant(3.0));
  EXPECT_TRUE(prepare_retune(running, edited, reg).live);
}

// A plugin that marks a key live but cannot take a previous block's state (no RetunableBlock)
// gets a rebuild, not a change the loop would refuse.
TEST(Retune, PluginWithoutTakeStateRebuilds) {
  struct Plain final : Controller {
    void reset(const Pose&) noexcept override {}
    void step(const ControllerInputs&, ControllerOutputs&) noexcept override {}
  };
  BlockRegistry reg = rig_registry();
  BlockInfo info = reg.find(BlockKind::kController, "admittance")->info;
  info.id = "plain";
  reg.add(info, ControllerFactoryFn([](const ParamValues&, const BlockContext&) {
            return std::unique_ptr<Controller>(std::make_unique<Plain>());
          }));
  Scenario running = rig(reg);
  running.controller.plugin = "plain";
  Scenario edited = running;
  edited.controller.values.set_vec3("stiffness", Vec3::Constant(800.0));
  const Retune r = prepare_retune(running, edited, reg);
  EXPECT_FALSE(r.live);
  EXPECT_EQ(r.reason, "the plugin cannot take new parameters while running");
  EXPECT_FALSE(r.controller);
}

// A value the block rejects is refused with the key named; the run goes on as before.
TEST(Retune, InvalidValueIsRefusedNamingTheKey) {
  const BlockRegistry reg = rig_registry();
  const Scenario old_sc = rig(reg, {"controller.saturation.enabled=true"});
  Scenario zero_kp = old_sc;  // K_eq needs K_P > 0 while the saturation is on
  zero_kp.controller.values.set_vec3("stiffness", Vec3(0.0, 500.0, 500.0));
  Scenario negative = old_sc;  // below the table's range
  negative.controller.values.set_vec3("saturation.threshold", Vec3::Constant(-1.0));
  Session s(old_sc, reg);
  Session reference(old_sc, reg);
  TickRecord a, b;
  for (int i = 0; i < kSwitch; ++i) {
    s.tick(a);
    reference.tick(b);
  }
  for (const auto& [edited, key] :
       {std::pair{&zero_kp, "'stiffness'"}, std::pair{&negative, "'saturation.threshold'"}}) {
    try {
      s.retune(*edited, reg);
      ADD_FAILURE() << key << " accepted";
    } catch (const ScenarioError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(s.scenario().controller.values.vec3("stiffness"), Vec3::Constant(500.0));
  while (!s.finished()) {
    s.tick(a);
    reference.tick(b);
    ASSERT_TRUE(same_record(a, b)) << a.tick;
    ASSERT_EQ(a.events & kEventParamsRetuned, 0u);
  }
}

// The swap between two ticks and the ticks after it do not touch the heap.
TEST(Retune, ApplyDoesNotAllocate) {
  const BlockRegistry reg = rig_registry();
  const Scenario old_sc = rig(reg);
  const Scenario new_sc =
      rig(reg, {"controller.stiffness=800", "controller.damping=90", "feedback.stiffness=200"});
  Session s(old_sc, reg);
  TickRecord rec;
  for (int i = 0; i < kSwitch; ++i) s.tick(rec);
  Retune r = prepare_retune(s.scenario(), new_sc, reg);
  ASSERT_TRUE(r.live) << r.reason;
  ASSERT_TRUE(r.controller && r.feedback);
  {
    test::AllocGuard guard;
    ASSERT_TRUE(s.apply_retune(r));
    for (int i = 0; i < 100; ++i) s.tick(rec);
    EXPECT_EQ(guard.count(), 0u);
  }
  EXPECT_EQ(s.scenario().feedback.values.vec3("stiffness"), Vec3::Constant(200.0));
  EXPECT_EQ(r.scenario.feedback.values.vec3("stiffness"), Vec3::Constant(150.0));  // replaced
  EXPECT_FALSE(s.apply_retune(r));  // applied once: the replaced blocks do not go back in
}

// The change is in events.jsonl at its tick, with the keys.
TEST(Retune, EventIsWrittenToEventsJsonl) {
  namespace fs = std::filesystem;
  const BlockRegistry reg = rig_registry();
  const Scenario old_sc = rig(reg);
  const Scenario new_sc = rig(reg, {"controller.stiffness=800", "feedback.damping=3"});
  const fs::path dir = fs::path(::testing::TempDir()) / "retune_events";
  fs::remove_all(dir);
  Session s(old_sc, reg);
  RunWriter w(dir.string(), old_sc);
  TickRecord rec;
  while (!s.finished()) {
    if (s.ticks_done() == kSwitch) {
      ASSERT_TRUE(s.retune(new_sc, reg).live);
    }
    s.tick(rec);
    w.add(rec);
  }
  w.finish(s, 1.0);
  std::ifstream in(dir / "events.jsonl");
  std::string line, found;
  while (std::getline(in, line))
    if (line.find("\"params_retuned\"") != std::string::npos) found = line;
  ASSERT_FALSE(found.empty());
  EXPECT_NE(found.find("\"tick\": 1000,"), std::string::npos) << found;
  EXPECT_NE(found.find("\"value\": 2,"), std::string::npos) << found;
  EXPECT_NE(found.find("\"message\": \"controller.stiffness = [800, 800, 800]; "
                       "feedback.damping = [3, 3, 3]\""),
            std::string::npos)
      << found;
}

}  // namespace
}  // namespace teleop
