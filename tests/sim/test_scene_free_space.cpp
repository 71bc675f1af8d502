// Free space: holding still, slow circle tracking, tool gravity compensation of the F/T sensor.
#include <gtest/gtest.h>

#include <cmath>

#include "sim_test_util.h"

namespace teleop::sim {
namespace {

SceneConfig quiet_config() {
  SceneConfig c = test::default_config();
  c.sensor.noise_std = 0.0;
  c.sensor.torque_noise_std = 0.0;
  return c;
}

TEST(FreeSpace, HoldsStartPoseAgainstGravity) {
  test::StartedScene run(quiet_config());
  auto& [scene, s0, s, cmd] = run;
  for (int i = 0; i < 1000; ++i) scene.step(cmd, s);
  EXPECT_LT((s.ee.p - s0.ee.p).norm(), 1e-5);
  EXPECT_LT((scene.joint_positions() - scene.config().q0).norm(), 1e-5);
  EXPECT_EQ(s.events, 0u);
  EXPECT_FALSE(s.in_contact);
}

TEST(FreeSpace, SlowCircleTrackingErrorBelow1mm) {
  test::StartedScene run(quiet_config());
  auto& [scene, s0, s, cmd] = run;
  const Vec3 centre = s0.ee.p;
  const double r = 0.05, period = 8.0;  // 3.9 cm/s, in the plane parallel to the board
  double max_err = 0.0, sum_err = 0.0;
  int n = 0;
  for (int k = 1; k <= 10000; ++k) {
    const double t = k * 1e-3;
    const double ramp = std::min(1.0, t / 2.0);  // radius ramps in over 2 s
    const double a = 2 * M_PI * t / period;
    cmd.pose.p = centre + ramp * r * Vec3(0, std::sin(a), 1 - std::cos(a));
    scene.step(cmd, s);
    ASSERT_EQ(s.events, 0u) << "tick " << k;
    const double e = (s.ee.p - cmd.pose.p).norm();
    max_err = std::max(max_err, e);
    sum_err += e;
    ++n;
  }
  RecordProperty("max_error_mm", std::to_string(max_err * 1e3));
  std::printf("circle tracking: max %.4f mm, mean %.4f mm\n", max_err * 1e3, sum_err / n * 1e3);
  EXPECT_LT(max_err, 1e-3);
}

// The controller's compensation f - m R^T g (and torque) must leave ~0 in free space, at rest
// and moving slowly, for several tool orientations.
TEST(FreeSpace, GravityCompensatedSensorReadsZero) {
  const Vec6 q0s[] = {(Vec6() << 0.0, -M_PI / 2, -0.7 * M_PI, 0.2 * M_PI, M_PI / 2, 0).finished(),
                      (Vec6() << 0.0, -M_PI / 2, M_PI / 2, -M_PI / 2, -M_PI / 2, 0).finished(),
                      (Vec6() << 0.5, -1.2, 1.3, -1.0, 0.4, 0.8).finished()};
  for (const Vec6& q0 : q0s) {
    SceneConfig c = quiet_config();
    c.q0 = q0;
    c.board.point = Vec3(50, 0, 0);
    c.tool.mass = 0.6;
    c.tool.com = Vec3(0.01, -0.005, -0.08);
    test::StartedScene run(c);
    auto& [scene, s0, s, cmd] = run;
    double max_f = 0.0, max_t = 0.0, static_f = 0.0, static_t = 0.0, raw = 0.0;
    for (int k = 1; k <= 3000; ++k) {
      const double t = k * 1e-3 - 0.5;
      // starts at rest; peak speed 4 cm/s, peak acceleration 8 cm/s^2
      if (t > 0) cmd.pose.p = s0.ee.p + 0.02 * (1 - std::cos(2 * t)) * Vec3(1.0, 0.5, -0.5);
      scene.step(cmd, s);
      const Wrench w = test::compensate(s.sensor, s.ee.q, c.tool, c.gravity);
      if (k > 200 && k <= 500) {
        static_f = std::max(static_f, w.force.norm());
        static_t = std::max(static_t, w.torque.norm());
      }
      if (k > 200) {
        max_f = std::max(max_f, w.force.norm());
        max_t = std::max(max_t, w.torque.norm());
      }
      raw = s.sensor.force.norm();
    }
    EXPECT_NEAR(raw, c.tool.mass * 9.81, 0.05);  // the sensor does see the tool's weight
    EXPECT_LT(static_f, 1e-3);                   // at rest: exactly the weight
    EXPECT_LT(static_t, 1e-4);
    // Moving (peak 8 cm/s^2): what is left is the tool's true inertia force, m a ~ 0.05 N,
    // which a real sensor reads too.
    EXPECT_LT(max_f, 0.1);
    EXPECT_LT(max_t, 0.01);
  }
}

TEST(FreeSpace, SensorNoiseBiasAndRate) {
  SceneConfig c = test::default_config();
  c.sensor.noise_std = 0.2;
  c.sensor.bias = Vec3(1.0, -2.0, 0.5);
  c.sensor.rate_hz = 100.0;
  ArmScene scene(c);
  RemoteState s0, s, prev;
  scene.initial_state(s0);
  RemoteCommand cmd;
  cmd.pose = s0.ee;
  Vec3 mean = Vec3::Zero();
  double var = 0.0;
  int changes = 0;
  const int n = 4000;
  for (int k = 1; k <= n; ++k) {
    scene.step(cmd, s);
    const Vec3 f = test::compensate(s.sensor, s.ee.q, c.tool, c.gravity).force;
    mean += f / n;
    var += (f - c.sensor.bias).squaredNorm() / (3.0 * n);
    if (k > 1 && s.sensor.force != prev.sensor.force) ++changes;
    prev = s;
  }
  EXPECT_LT((mean - c.sensor.bias).norm(), 0.05);
  EXPECT_NEAR(std::sqrt(var), 0.2, 0.02);
  EXPECT_NEAR(changes, n / 10, 2);  // a new sample every 10 ticks
}

}  // namespace
}  // namespace teleop::sim
