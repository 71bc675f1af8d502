// Contact with the blackboard: quasi-static admittance press vs K_eq (p_d - p_e), chalk trace,
// chalk break.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim_test_util.h"

namespace teleop::sim {
namespace {

/// A minimal 3D admittance (paper eq. admittance-model, f_d = 0) in the base frame:
/// M x'' + D x' + K x = f_measured, p_c = p_d + x; semi-implicit Euler at dt.
struct Admittance {
  double m = 2.0, k = 1000.0, d = 2.0 * std::sqrt(1000.0 * 2.0);
  Vec3 x = Vec3::Zero(), v = Vec3::Zero();
  Vec3 step(const Vec3& p_d, const Vec3& f, double dt) {
    v += dt * (f - d * v - k * x) / m;
    x += dt * v;
    return p_d + x;
  }
};

TEST(Contact, QuasiStaticPressMatchesSeriesSpring) {
  const double depths[] = {0.005, 0.01, 0.015};  // p_d beyond the board surface
  for (const double depth : depths) {
    SceneConfig c = test::default_config();
    test::StartedScene run(c);
    auto& [scene, s0, s, cmd] = run;
    const Vec3 n = c.board.normal;
    // Tool axis is perpendicular to the board: the tip touches when it reaches the plane.
    const double gap = (s0.ee.p - c.board.point).dot(n);
    const Vec3 p_e = s0.ee.p - gap * n;  // environment rest position
    const Vec3 p_target = p_e - depth * n;
    Admittance adm;
    Vec3 p_d = s0.ee.p;
    double f_sensor = 0.0, f_truth = 0.0;
    int samples = 0;
    const int ticks = 6000;
    for (int k = 1; k <= ticks; ++k) {
      const double a = std::min(1.0, k / 3000.0);  // approach over 3 s, then settle
      p_d = s0.ee.p + a * (p_target - s0.ee.p);
      const Wrench w = test::compensate(s.sensor, s.ee.q, c.tool, c.gravity);
      const Vec3 f_base = s.ee.q.toRotationMatrix() * w.force;
      cmd.pose.p = k == 1 ? p_d : adm.step(p_d, f_base, 1e-3);
      scene.step(cmd, s);
      if (k > ticks - 1000) {
        f_sensor += f_base.dot(n);
        f_truth += s.normal_force;
        ++samples;
      }
    }
    f_sensor /= samples;
    f_truth /= samples;
    const double k_eq = adm.k * c.board.stiffness / (adm.k + c.board.stiffness);
    const double expected = k_eq * depth;
    std::printf("press %.0f mm: expected %.3f N, ground truth %.3f N, sensor %.3f N\n", depth * 1e3,
                expected, f_truth, f_sensor);
    EXPECT_NEAR(f_truth, expected, 0.05 * expected);
    EXPECT_NEAR(f_sensor, expected, 0.05 * expected);
    EXPECT_TRUE(s.in_contact);
    EXPECT_EQ(s.events & kEventChalkBroken, 0u);
  }
}

TEST(Contact, TraceFollowsWritingOnTheBoard) {
  SceneConfig c = test::default_config();
  test::StartedScene run(c);
  auto& [scene, s0, s, cmd] = run;
  const Vec3 n = c.board.normal;
  const double gap = (s0.ee.p - c.board.point).dot(n);
  Admittance adm;
  int in_contact = 0;
  double max_off_plane = 0.0;
  for (int k = 1; k <= 5000; ++k) {
    const double t = k * 1e-3;
    Vec3 p_d = s0.ee.p - std::min(1.0, t) * (gap + 0.01) * n;      // press ~9.5 N
    if (t > 1.5) p_d += 0.05 * std::sin(t - 1.5) * Vec3(0, 1, 0);  // write sideways
    const Wrench w = test::compensate(s.sensor, s.ee.q, c.tool, c.gravity);
    cmd.pose.p = adm.step(p_d, s.ee.q.toRotationMatrix() * w.force, 1e-3);
    scene.step(cmd, s);
    ASSERT_TRUE(s.ee.p.allFinite());
    if (s.in_contact) {
      ++in_contact;
      max_off_plane = std::max(max_off_plane, std::abs((s.tip_position - c.board.point).dot(n)));
      // friction opposes sliding and stays below mu * Fn
      const Vec3 ft = s.contact_force_base - s.contact_force_base.dot(n) * n;
      EXPECT_LE(ft.norm(), c.board.friction * s.normal_force + 1e-9);
    }
  }
  EXPECT_GT(in_contact, 3000);
  EXPECT_LT(max_off_plane, 1e-3);  // the tip stays on the board surface (depth ~0.5 mm)
}

TEST(Contact, DeepPushCrushesAWeakChalkAtItsAxialBreakForce) {
  SceneConfig c = test::default_config();
  // A weak stick: crushes at 40 N along its axis (sigma_c pi d^2 / 4).
  c.chalk.compressive_strength =
      40.0 / (std::numbers::pi * c.chalk.diameter * c.chalk.diameter / 4.0);
  ASSERT_NEAR(c.chalk.axial_break_force(), 40.0, 1e-9);
  test::StartedScene run(c);
  auto& [scene, s0, s, cmd] = run;
  const Vec3 n = c.board.normal;
  bool broken = false;
  double force_at_break = 0.0;
  for (int k = 1; k <= 3000 && !broken; ++k) {
    cmd.pose.p = s0.ee.p - 0.02 * k * 1e-3 * n;  // 2 cm/s straight into the board
    scene.step(cmd, s);
    if (s.events & kEventChalkBroken) {
      broken = true;
      force_at_break = s.contact_force_base.norm();
    }
  }
  ASSERT_TRUE(broken);
  EXPECT_GT(force_at_break, 40.0);
  EXPECT_LT(force_at_break, 42.0);  // 2 cm/s * 2e4 N/m = 0.4 N per tick
}

// The paper's B run peaked at 149 N and its chalk survived: a stick pressed along its axis
// holds far beyond the 150 N protective stop; dragged across the board it snaps in bending
// once the friction load at the jaws' lever arm reaches the modulus of rupture.
TEST(Contact, DefaultChalkSurvivesAxialLoadAndSnapsWhenDraggedHard) {
  const SceneConfig c = test::default_config();
  test::StartedScene run(c);
  auto& [scene, s0, s, cmd] = run;
  const Vec3 n = c.board.normal;
  double peak = 0.0;
  const double gap = (s0.tip_position - c.board.point).dot(n);
  for (int k = 1; k <= 6000; ++k) {  // 9 mm past the surface at 6 mm/s, then hold
    cmd.pose.p = s0.ee.p - std::min(0.006 * k * 1e-3, gap + 0.009) * n;
    scene.step(cmd, s);
    ASSERT_FALSE(s.events & kEventChalkBroken) << "tick " << k << " force " << s.normal_force;
    peak = std::max(peak, s.normal_force);
  }
  EXPECT_GT(peak, 150.0);
  // Now drag along the board: friction mu Fn ~ 0.35 * 180 N is above the stick's lateral
  // break force (49 N), so it snaps within the first millimetres of sliding.
  bool broken = false;
  const Vec3 along = Vec3::UnitZ();
  const Vec3 held = cmd.pose.p;
  for (int k = 1; k <= 500 && !broken; ++k) {
    cmd.pose.p = held + 0.05 * k * 1e-3 * along;
    scene.step(cmd, s);
    broken = (s.events & kEventChalkBroken) != 0;
  }
  EXPECT_TRUE(broken);
}

}  // namespace
}  // namespace teleop::sim
