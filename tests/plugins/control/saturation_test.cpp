// ReferenceSaturation: activation at f_th, hold, chatter-free release, bounded steady force.
#include <gtest/gtest.h>

#include <random>

#include "teleop/admittance/reference_saturation.h"
#include "test_util.h"

namespace teleop::test {
namespace {

using admittance::make_controller;
using admittance::ReferenceSaturation;

constexpr double kKp = 500.0;
constexpr double kKe = 1e4;
constexpr double kTh = 12.0;
constexpr double kDt = 1e-3;

// Closed loop: point robot on the wall, p_h(t) given, optional Gaussian noise on the sensor.
struct PressRun {
  std::vector<double> force, p_h, p_d, limit;
  std::vector<bool> saturated;
  int activations = 0;
  int rising_edges = 0;
};

template <class Profile>
PressRun run_press(Profile p_h_z, int ticks, bool saturation, double noise_sigma = 0.0) {
  Wall wall;
  wall.ke = kKe;
  ParamValues v = admittance_values(saturation);
  v.set_vec3("saturation.env_stiffness", Vec3::Constant(kKe));
  auto ctrl = make_controller(v, BlockContext{});
  const Quat q = tool_down();
  Vec3 p_robot(0.3, 0.0, p_h_z(0.0));
  ctrl->reset({p_robot, q});
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, noise_sigma > 0.0 ? noise_sigma : 1.0);
  ControllerInputs in;
  in.q_h = in.q_e = q;
  ControllerOutputs out;
  PressRun run;
  bool was = false;
  for (int i = 0; i < ticks; ++i) {
    in.p_h = Vec3(0.3, 0.0, p_h_z(i * kDt));
    in.sensor = wall.sensor(p_robot, q);
    if (noise_sigma > 0.0) in.sensor.force.z() += noise(rng);
    ctrl->step(in, out);
    p_robot = out.p_c;
    run.force.push_back(out.force_base.z());
    run.p_h.push_back(in.p_h.z());
    run.p_d.push_back(out.p_d.z());
    run.saturated.push_back(out.saturated[2]);
    run.activations += out.activations;
    if (out.saturated[2] && !was) ++run.rising_edges;
    was = out.saturated[2];
    EXPECT_FALSE(out.saturated[0] || out.saturated[1]);
  }
  return run;
}

// Ramp from 1 cm above the wall to 10 cm inside at 2 cm/s, then hold.
double ramp(double t) { return std::max(0.01 - 0.02 * t, -0.10); }

TEST(ReferenceSaturation, ActivatesWhenTheForceExceedsTheThreshold) {
  const PressRun run = run_press(ramp, 8000, true);
  EXPECT_EQ(run.activations, 1);
  size_t first = 0;
  while (first < run.saturated.size() && !run.saturated[first]) ++first;
  ASSERT_LT(first, run.saturated.size());
  EXPECT_GT(std::abs(run.force[first]), kTh);
  EXPECT_LE(std::abs(run.force[first - 1]), kTh);
}

TEST(ReferenceSaturation, HoldsAndBoundsTheSteadyForce) {
  const PressRun sat = run_press(ramp, 10000, true);
  const PressRun free = run_press(ramp, 10000, false);
  // Without saturation the force follows K_eq * depth (~ 48 N at 10 cm).
  const double k_eq = kKp * kKe / (kKp + kKe);
  EXPECT_NEAR(free.force.back(), k_eq * 0.10, 1e-3);
  // With it the reference stays on p_bar and the force settles at f_th (1 + K_P / (K_P + K_e)):
  // the paper's p_e ~ p_c approximation places p_bar one f_th / K_e deeper than the true surface.
  const double bound = kTh * (1.0 + kKp / (kKp + kKe));
  EXPECT_NEAR(sat.force.back(), bound, 0.02 * bound);
  double peak = 0.0;
  for (double f : sat.force) peak = std::max(peak, f);
  // The admittance overshoots briefly when the clamp stops the reference (~10% at 2 cm/s).
  EXPECT_LT(peak, 1.15 * bound);
  EXPECT_TRUE(sat.saturated.back());
  EXPECT_GT(sat.p_d.back(), sat.p_h.back() + 0.05);  // the reference is held well above p_h
}

// Slow oscillating press: 1 cm above the wall down to 5 cm inside, period 4 s, 5 cycles.
double oscillation(double t) {
  return 0.01 - 0.06 * 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * t / 4.0));
}

void expect_one_activation_per_press(const PressRun& run) {
  EXPECT_EQ(run.activations, 5);
  EXPECT_EQ(run.rising_edges, 5);
  for (size_t i = 1; i < run.p_d.size(); ++i) {  // no jumps: p_d moves at most as p_h does
    ASSERT_LE(std::abs(run.p_d[i] - run.p_d[i - 1]), std::abs(run.p_h[i] - run.p_h[i - 1]) + 1e-12)
        << "tick " << i;
  }
  EXPECT_FALSE(run.saturated.back());  // released at the top of the last cycle
}

TEST(ReferenceSaturation, ReleasesOncePerPressWithoutChatter) {
  expect_one_activation_per_press(run_press(oscillation, 20000, true));
}

TEST(ReferenceSaturation, NoisyForceDoesNotToggle) {
  expect_one_activation_per_press(run_press(oscillation, 20000, true, 0.5));
}

TEST(ReferenceSaturation, ForceNoiseAroundThresholdActivatesOnce) {
  ReferenceSaturation::Params p;
  ReferenceSaturation sat(p);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> noise(-2.0, 2.0);
  ReferenceSaturation::Inputs in;
  in.R_e_to_b = tool_down().toRotationMatrix();
  in.p_h = Vec3(0.0, 0.0, -0.02);
  in.p_c_last = Vec3(0.0, 0.0, -0.001);
  ReferenceSaturation::Outputs out;
  int activations = 0, toggles = 0;
  bool was = false;
  for (int i = 0; i < 20000; ++i) {
    in.force_base.z() = kTh + noise(rng);
    sat.step(in, out);
    activations += out.activations;
    toggles += out.saturated[2] != was;
    was = out.saturated[2];
  }
  EXPECT_EQ(activations, 1);
  EXPECT_EQ(toggles, 1);
}

TEST(ReferenceSaturation, LimitUsesRotatedStiffnessAndDirectionIntoTheSurface) {
  ReferenceSaturation::Params p;
  p.admittance_stiffness = Vec3(100.0, 500.0, 900.0);  // R_e axes
  p.env_stiffness = Vec3(2e3, 3e3, 4e3);
  ReferenceSaturation sat(p);
  ReferenceSaturation::Inputs in;
  // 90 deg about z: base x is along -e_y, base y along e_x -> |R| K_P = (500, 100, 900).
  in.R_e_to_b = rot(std::numbers::pi / 2, Vec3::UnitZ()).toRotationMatrix();
  in.p_c_last = Vec3(1.0, 2.0, 3.0);
  in.p_h = in.p_c_last;
  in.force_base = Vec3(13.0, -13.0, 0.0);  // reactions along +x and -y
  ReferenceSaturation::Outputs out;
  sat.step(in, out);
  EXPECT_EQ(out.activations, 2);
  const auto keq = [](double kp, double ke) { return kp * ke / (kp + ke); };
  EXPECT_NEAR(out.limit.x(), 1.0 - 12.0 / keq(500.0, 2e3), 1e-12);  // into the surface: -x
  EXPECT_NEAR(out.limit.y(), 2.0 + 12.0 / keq(100.0, 3e3), 1e-12);  // into the surface: +y
  EXPECT_EQ(out.saturated, (AxisFlags{true, true, false}));
  // p_h beyond the limit is clamped one-sidedly; on the free side it passes through.
  in.p_h = Vec3(0.0, 3.0, 3.0);
  sat.step(in, out);
  EXPECT_DOUBLE_EQ(out.p_d.x(), out.limit.x());
  EXPECT_DOUBLE_EQ(out.p_d.y(), out.limit.y());
  in.p_h = Vec3(1.5, 1.5, 3.0);
  sat.step(in, out);
  EXPECT_EQ(out.p_d, in.p_h);
  EXPECT_EQ(out.activations, 0);
}

TEST(ReferenceSaturation, DisabledPassesTheReferenceThrough) {
  const PressRun run = run_press(ramp, 6000, false);
  EXPECT_EQ(run.activations, 0);
  for (size_t i = 0; i < run.p_d.size(); ++i) ASSERT_EQ(run.p_d[i], run.p_h[i]);
}

}  // namespace
}  // namespace teleop::test
