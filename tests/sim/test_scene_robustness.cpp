// Determinism, protective hold, and no NaN near singularities / outside the workspace.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "sim_test_util.h"

namespace teleop::sim {
namespace {

std::vector<double> run_log(std::uint64_t seed) {
  SceneConfig c = test::default_config(test::default_values(), seed);
  test::StartedScene run(c);
  auto& [scene, s0, s, cmd] = run;
  std::vector<double> log;
  for (int k = 1; k <= 3000; ++k) {
    const double t = k * 1e-3;
    cmd.pose.p = s0.ee.p + Vec3(0.03 * t, 0.02 * std::sin(3 * t), 0.0);  // into the board
    scene.step(cmd, s);
    const double row[] = {s.ee.p.x(),         s.ee.p.y(),
                          s.ee.p.z(),         s.ee.q.w(),
                          s.sensor.force.x(), s.sensor.force.y(),
                          s.sensor.force.z(), s.sensor.torque.x(),
                          s.normal_force,     static_cast<double>(s.events)};
    log.insert(log.end(), std::begin(row), std::end(row));
  }
  return log;
}

TEST(Robustness, SameSeedGivesByteIdenticalOutputs) {
  const std::vector<double> a = run_log(7), b = run_log(7), c = run_log(8);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
  EXPECT_NE(std::memcmp(a.data(), c.data(), a.size() * sizeof(double)), 0);
}

TEST(Robustness, HoldFreezesTheReference) {
  test::StartedScene run(test::default_config());
  auto& [scene, s0, s, cmd] = run;
  cmd.pose.p += Vec3(0, 0.05, 0);
  for (int k = 0; k < 200; ++k) scene.step(cmd, s);
  const Vec6 frozen = scene.joint_reference();
  const Vec3 p_hold = s.ee.p;
  cmd.hold = true;
  cmd.pose.p += Vec3(0, 0.2, 0.2);
  for (int k = 0; k < 1000; ++k) scene.step(cmd, s);
  EXPECT_EQ(scene.joint_reference(), frozen);
  EXPECT_LT((s.ee.p - p_hold).norm(), 2e-3);  // settles where the reference stopped
}

TEST(Robustness, OutOfReachAndSingularCommandsStayFinite) {
  SceneConfig c = test::default_config();
  c.board.point = Vec3(50, 0, 0);
  test::StartedScene run(c);
  auto& [scene, s0, s, cmd] = run;
  // 1) far outside the ~1 m reach; 2) straight above the base (wrist/shoulder singular);
  // 3) through the base axis; 4) a flipped orientation.
  const Vec3 targets[] = {Vec3(3.0, 0.0, 0.5), Vec3(0.0, -0.13, 1.2), Vec3(0.0, 0.0, 0.4),
                          Vec3(0.4, 0.3, 0.3)};
  int limited = 0;
  for (const Vec3& p : targets) {
    cmd.pose.p = p;
    cmd.pose.q = cmd.pose.q * Quat(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitX()));
    for (int k = 0; k < 3000; ++k) {
      scene.step(cmd, s);
      ASSERT_TRUE(s.ee.p.allFinite() && s.ee.q.coeffs().allFinite());
      ASSERT_TRUE(s.sensor.force.allFinite() && s.sensor.torque.allFinite());
      ASSERT_TRUE(scene.joint_reference().allFinite());
      if (s.events & kEventWorkspaceLimit) ++limited;
    }
    for (int i = 0; i < kJoints; ++i) {
      const JointSpec& j = c.model.joints[static_cast<size_t>(i)];
      EXPECT_GE(scene.joint_reference()[i], j.lower);
      EXPECT_LE(scene.joint_reference()[i], j.upper);
    }
  }
  EXPECT_GT(limited, 0);
  EXPECT_LT((s.ee.p - Vec3(0.4, 0.3, 0.3)).norm(), 0.01);  // the reachable one is reached
}

TEST(Robustness, NonFiniteCommandIsRejected) {
  test::StartedScene run(test::default_config());
  auto& [scene, s0, s, cmd] = run;
  cmd.pose.p.x() = std::numeric_limits<double>::quiet_NaN();
  scene.step(cmd, s);
  EXPECT_TRUE(s.events & kEventNonFinite);
  EXPECT_TRUE(s.ee.p.allFinite());
  EXPECT_EQ(scene.joint_reference(), scene.config().q0);
}

TEST(Robustness, RungeKuttaMersonAgreesWithSemiExplicitEuler) {
  // Same press with both integrators: the fixed-step default must agree with the
  // error-controlled reference.
  double force[2] = {0, 0};
  double tip[2] = {0, 0};
  for (int m = 0; m < 2; ++m) {
    SceneConfig c = test::default_config();
    c.sensor.noise_std = 0;
    c.integrator = m == 0 ? IntegratorKind::kSemiExplicitEuler : IntegratorKind::kRungeKuttaMerson;
    c.accuracy = 1e-4;
    test::StartedScene run(c);
    auto& [scene, s0, s, cmd] = run;
    for (int k = 1; k <= 2000; ++k) {
      cmd.pose.p = s0.ee.p + std::min(1.0, k / 1000.0) * Vec3(0.0245, 0.01, 0.0);
      scene.step(cmd, s);
    }
    force[m] = s.normal_force;
    tip[m] = s.ee.p.y();
  }
  std::printf("SEE %.4f N, RKM %.4f N\n", force[0], force[1]);
  EXPECT_NEAR(force[0], force[1], 0.02 * std::max(1.0, force[1]));
  EXPECT_NEAR(tip[0], tip[1], 1e-4);
}

}  // namespace
}  // namespace teleop::sim
