// The `teleop:` modes inside a Session: neutral defaults give the same records as no section at
// all, the feedback scale reaches the device, motion scale halves the robot's travel, a run-time
// change is logged at the tick boundary, the alignment gate holds the robot until aligned.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "builtin_registry.h"
#include "press_rig.h"
#include "teleop/engine/session.h"

namespace teleop {
namespace {

const std::string kPressYaml = test::press_yaml(8);

std::vector<TickRecord> run(const std::vector<std::string>& sets, int ticks = 8000) {
  const BlockRegistry reg =
      test::builtin_registry([](double t) { return test::press_at(t, -0.04); });
  const Scenario sc = load_scenario_text(kPressYaml, "press.yaml", "/", sets, reg);
  Session s(sc, reg);
  std::vector<TickRecord> out;
  TickRecord rec;
  while (!s.finished() && static_cast<int>(out.size()) < ticks) {
    s.tick(rec);
    out.push_back(rec);
  }
  return out;
}

TEST(TeleopSession, NeutralSectionChangesNothing) {
  const auto a = run({});
  const auto b = run({"teleop.motion_scale=1", "teleop.feedback_scale=1",
                      "teleop.align_tolerance=0", "teleop.lock_rotation=false"});
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(std::memcmp(a[i].p_h.data(), b[i].p_h.data(), sizeof(V3)), 0) << i;
    ASSERT_EQ(std::memcmp(a[i].f_h.data(), b[i].f_h.data(), sizeof(V3)), 0) << i;
  }
}

// The scripted stylus ignores the force, so both runs move alike; below the device's 3.3 N cap
// the rendered force is exactly halved.
TEST(TeleopSession, FeedbackScaleHalvesTheRenderedForce) {
  const auto full = run({"safety.render_force_rate=1e7"});
  const auto half = run({"teleop.feedback_scale=0.5", "safety.render_force_rate=1e7"});
  ASSERT_EQ(full.size(), half.size());
  int compared = 0;
  for (size_t i = 0; i < full.size(); ++i) {
    if (std::abs(full[i].f_h[2]) > 3.0 || std::abs(full[i].f_h[2]) < 0.01) continue;
    ASSERT_NEAR(half[i].f_h[2], 0.5 * full[i].f_h[2], 1e-9) << i;
    ++compared;
  }
  EXPECT_GT(compared, 100);
  const auto none = run({"teleop.feedback_scale=0"});
  for (const TickRecord& r : none) ASSERT_EQ(r.f_h[2], 0.0);
}

TEST(TeleopSession, MotionScaleHalvesTheTravel) {
  const auto one = run({}, 1500);
  const auto half = run({"teleop.motion_scale=0.5"}, 1500);
  const double d1 = one.back().p_h[2] - one.front().p_h[2];
  const double d2 = half.back().p_h[2] - half.front().p_h[2];
  ASSERT_LT(d1, -1e-3);
  EXPECT_NEAR(d2, 0.5 * d1, 1e-3 * std::abs(d1));
}

TEST(TeleopSession, RunTimeChangeIsLoggedAtTheTickBoundary) {
  const BlockRegistry reg =
      test::builtin_registry([](double t) { return test::press_at(t, -0.04); });
  const Scenario sc = load_scenario_text(kPressYaml, "press.yaml", "/", {}, reg);
  Session s(sc, reg);
  TickRecord rec;
  for (int i = 0; i < 100; ++i) s.tick(rec);
  TeleopModes::Params p = s.teleop_params();
  p.motion_scale = 0.25;
  s.set_teleop(p);
  s.tick(rec);
  EXPECT_TRUE(rec.events & kEventTeleopSettings);
  bool logged = false;
  for (int i = 0; i < s.event_count(); ++i)
    if (s.event(i).kind == kEventTeleopSettings) {
      logged = true;
      EXPECT_EQ(s.event(i).tick, 100);
      EXPECT_DOUBLE_EQ(s.event(i).value, 0.25);
    }
  EXPECT_TRUE(logged);
  s.tick(rec);
  EXPECT_FALSE(rec.events & kEventTeleopSettings);
}

TEST(TeleopSession, GateHoldsTheRobotUntilAligned) {
  // The tool is turned 90 degrees from the stylus: with no catch-up the robot never follows.
  const auto held =
      run({"teleop.align_tolerance=5", "teleop.tool_rotation=[[0,-1,0],[1,0,0],[0,0,1]]"}, 3000);
  for (const TickRecord& r : held) {
    ASSERT_NE(r.teleop_phase, static_cast<std::uint8_t>(TeleopPhase::kFollowing));
    ASSERT_EQ(r.engaged, 0);
  }
  EXPECT_NEAR(held.back().p_h[2], held.front().p_h[2], 1e-12);  // no travel
  // With a 90 deg/s catch-up the gate opens after about 1 s and the press goes ahead.
  const auto caught = run({"teleop.align_tolerance=5", "teleop.align_rate=90",
                           "teleop.tool_rotation=[[0,-1,0],[1,0,0],[0,0,1]]"},
                          4000);
  int first = -1;
  for (size_t i = 0; i < caught.size(); ++i)
    if (caught[i].teleop_phase == static_cast<std::uint8_t>(TeleopPhase::kFollowing)) {
      first = static_cast<int>(i);
      break;
    }
  ASSERT_GT(first, 0);
  EXPECT_TRUE(caught[static_cast<size_t>(first)].events & kEventAligned);
  EXPECT_LT(caught.back().p_h[2], caught.front().p_h[2] - 1e-3);
}

}  // namespace
}  // namespace teleop
