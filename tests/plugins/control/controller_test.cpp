// AdmittanceController: sign conventions, contact steady state with a linear-spring wall, reset.
#include <gtest/gtest.h>

#include <limits>

#include "test_util.h"

namespace teleop::test {
namespace {

using admittance::make_controller;

TEST(AdmittanceController, PressingOnAWallMovesTheCommandAwayByForceOverStiffness) {
  // Wall normal +z: the sensor measures +F z_b (reaction); the tool points down.
  auto ctrl = make_controller(admittance_values(false), BlockContext{});
  const Vec3 p_h(0.4, 0.1, 0.3);
  ctrl->reset({p_h, tool_down()});
  ControllerInputs in;
  in.p_h = p_h;
  in.q_h = tool_down();
  in.q_e = tool_down();
  const double f = 6.0;
  in.sensor.force = tool_down().toRotationMatrix().transpose() * Vec3(0.0, 0.0, f);
  ControllerOutputs out;
  for (int i = 0; i < 10000; ++i) ctrl->step(in, out);
  EXPECT_NEAR(out.p_c.z() - out.p_d.z(), f / 500.0, 1e-9);  // away from the wall
  EXPECT_NEAR((out.p_c - out.p_d).head<2>().norm(), 0.0, 1e-12);
  EXPECT_NEAR(out.force_base.z(), f, 1e-12);
  EXPECT_NEAR(out.force_ee.z(), -f, 1e-12);        // tool z points into the wall
  EXPECT_NEAR(out.error_ee.z(), f / 500.0, 1e-9);  // e = f_e / K_P, f_e = +F along tool z
  EXPECT_TRUE(out.q_c.isApprox(in.q_h));
  EXPECT_EQ(out.p_d, p_h);
}

// Steady state on a spring wall: f = K_eq (p_e - p_d), K_eq = K_P K_e / (K_P + K_e).
void expect_equivalent_stiffness(const Quat& q, double tool_mass) {
  Wall wall;
  wall.ke = 8000.0;
  wall.tool_mass = tool_mass;
  wall.tool_com = Vec3(0.01, -0.02, 0.08);
  ParamValues v = admittance_values(false);
  v.set_scalar("tool.mass", tool_mass);
  v.set_vec3("tool.com", wall.tool_com);
  auto ctrl = make_controller(v, BlockContext{});
  const Vec3 start(0.5, 0.0, 0.05);
  ctrl->reset({start, q});
  ControllerInputs in;
  in.q_h = in.q_e = q;
  in.p_h = Vec3(0.5, 0.0, -0.012);  // 12 mm below the wall surface
  ControllerOutputs out;
  Vec3 p_robot = start;
  for (int i = 0; i < 20000; ++i) {
    in.sensor = wall.sensor(p_robot, q);
    ctrl->step(in, out);
    p_robot = out.p_c;
  }
  const double kp = 500.0, ke = wall.ke, k_eq = kp * ke / (kp + ke);
  const double expected = k_eq * (wall.z_wall - in.p_h.z());
  EXPECT_NEAR(wall.contact_force(p_robot).z(), expected, 1e-6 * expected);
  EXPECT_NEAR(out.force_base.z(), expected, 1e-6 * expected);
  EXPECT_NEAR(out.force_base.head<2>().norm(), 0.0, 1e-9);
}

TEST(AdmittanceController, ContactSteadyStateUsesEquivalentStiffnessToolDown) {
  expect_equivalent_stiffness(tool_down(), 0.0);
}
TEST(AdmittanceController, ContactSteadyStateWithToolWeightAndTiltedTool) {
  expect_equivalent_stiffness(tool_down() * rot(0.9, Vec3(0.0, 0.0, 1.0)), 0.35);
}

TEST(AdmittanceController, ResetStartsAtRestOnThePose) {
  auto ctrl = make_controller(admittance_values(true), BlockContext{});
  ControllerInputs in;
  in.sensor.force = Vec3(0.0, 0.0, 30.0);
  ControllerOutputs out;
  for (int i = 0; i < 500; ++i) ctrl->step(in, out);
  const Pose pose{Vec3(0.1, 0.2, 0.3), rot(0.3, Vec3::UnitY())};
  ctrl->reset(pose);
  in = ControllerInputs{};
  in.p_h = pose.p;
  in.q_h = in.q_e = pose.q;
  ctrl->step(in, out);
  EXPECT_EQ(out.p_c, pose.p);
  EXPECT_EQ(out.p_d, pose.p);
  EXPECT_EQ(out.error_ee, Vec3::Zero());
  EXPECT_EQ(out.error_rate_ee, Vec3::Zero());
  EXPECT_EQ(out.saturated, (AxisFlags{false, false, false}));
  EXPECT_EQ(out.activations, 0);
}

TEST(AdmittanceController, NonFiniteInputsHoldTheLastFiniteValues) {
  auto ctrl = make_controller(admittance_values(true), BlockContext{});
  ctrl->reset({Vec3(0.1, 0.0, 0.2), Quat::Identity()});
  ControllerInputs in;
  in.p_h = Vec3(0.1, 0.0, 0.2);
  ControllerOutputs out;
  ctrl->step(in, out);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  in.p_h.x() = nan;
  in.sensor.force.z() = nan;
  in.q_e.coeffs().setConstant(nan);
  for (int i = 0; i < 10; ++i) ctrl->step(in, out);
  EXPECT_TRUE(out.p_c.allFinite());
  EXPECT_TRUE(out.p_d.allFinite());
  EXPECT_TRUE(out.error_ee.allFinite());
}

}  // namespace
}  // namespace teleop::test
