// The freehand scenario's small blocks: passthrough controller, direct feedback, and the
// simulated operator's freehand mode.
#include <gtest/gtest.h>

#include <cmath>

#include "alloc_guard.h"
#include "teleop/direct_feedback/direct_feedback.h"
#include "teleop/operator/hand_operator.h"
#include "teleop/operator/simulated_operator.h"
#include "teleop/passthrough/passthrough.h"

namespace teleop {
namespace {

BlockContext ctx() { return BlockContext{}; }

Quat tool_down() { return Quat(Eigen::AngleAxisd(M_PI, Vec3::UnitX())); }

TEST(Passthrough, CommandsTheOperatorPoseAndReportsTheCompensatedForce) {
  ParamValues v;
  v.set_scalar("tool.mass", 0.5);
  auto c = passthrough::make_controller(v, ctx());
  c->reset({Vec3(0, 0, 0.01), tool_down()});
  ControllerInputs in;
  in.p_h = Vec3(0.01, 0.02, -0.003);
  in.q_h = tool_down();
  in.q_e = tool_down();
  // Board pushes up (+z base) with 8 N; tool weight 0.5 kg * 9.81 along -z base.
  const Mat3 R = tool_down().toRotationMatrix();
  in.sensor.force = R.transpose() * Vec3(0, 0, 8.0) + R.transpose() * Vec3(0, 0, -0.5 * 9.81);
  ControllerOutputs out;
  {
    test::AllocGuard guard;
    c->step(in, out);
    EXPECT_EQ(guard.count(), 0u);
  }
  EXPECT_EQ(out.p_c, in.p_h);
  EXPECT_EQ(out.p_d, in.p_h);
  EXPECT_TRUE(out.q_c.isApprox(in.q_h));
  EXPECT_NEAR(out.force_ee.z(), -8.0, 1e-12);  // pressing reads negative on EE z
  EXPECT_NEAR(out.force_base.z(), 8.0, 1e-12);
  EXPECT_EQ(out.error_ee, Vec3::Zero());
  EXPECT_FALSE(out.saturated[2]);
}

TEST(Passthrough, RejectsUnknownKeysByName) {
  ParamValues v;
  v.set_scalar("tool.mas", 0.5);
  try {
    passthrough::make_controller(v, ctx());
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("'tool.mas'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("did you mean 'tool.mass'"), std::string::npos);
  }
}

TEST(DirectFeedback, RendersTheMeasuredReactionInTheDeviceFrame) {
  auto f = direct_feedback::make_feedback({}, ctx());
  FeedbackInputs in;
  in.q_e = tool_down();
  in.force_ee = Vec3(0, 0, -30.0);  // 30 N pressing: the reaction is +z in the base frame
  FeedbackOutputs out;
  {
    test::AllocGuard guard;
    f->step(in, out);
    EXPECT_EQ(guard.count(), 0u);
  }
  EXPECT_NEAR(out.force_device.z(), 30.0, 1e-12);  // unclamped by default
  EXPECT_FALSE(out.clamped);
  in.device_force_limit = 3.3;  // the device's own limit is honoured
  f->step(in, out);
  EXPECT_NEAR(out.force_device.norm(), 3.3, 1e-12);
  EXPECT_TRUE(out.clamped);
}

TEST(DirectFeedback, ScaleAndLimitParameters) {
  ParamValues v;
  v.set_scalar("scale", 0.5);
  v.set_scalar("force_limit", 2.0);
  auto f = direct_feedback::make_feedback(v, ctx());
  FeedbackInputs in;
  in.force_ee = Vec3(0, 0, 3.0);
  FeedbackOutputs out;
  f->step(in, out);
  EXPECT_NEAR(out.force_device.z(), 1.5, 1e-12);
  in.force_ee = Vec3(0, 0, 10.0);
  f->step(in, out);
  EXPECT_NEAR(out.force_device.z(), 2.0, 1e-12);
  in.force_ee = Vec3(NAN, 0, 0);
  f->step(in, out);
  EXPECT_EQ(out.force_device, Vec3::Zero());
  ParamValues bad;
  bad.set_scalar("scale", -1.0);
  EXPECT_THROW(direct_feedback::make_feedback(bad, ctx()), ConfigError);
}

ParamValues operator_values(const char* mode) {
  ParamValues v = ParamValues::defaults(op::block_info().params);
  v.set_text("mode", mode);
  return v;
}

TEST(OperatorFreehandMode, NoDeviceLimitsEncoderOrHold) {
  auto dev = op::create_device(operator_values("freehand"), ctx());
  EXPECT_GE(dev->force_limit(), 1e9);
  dev->write(Vec3(0, 0, 40.0));  // far above the Touch's 3.3 N: rendered as is
  const auto& sim = static_cast<const op::SimulatedOperatorDevice&>(*dev);
  EXPECT_EQ(sim.rendered_force(), Vec3(0, 0, 40.0));
  EXPECT_FALSE(sim.clamped());
  DeviceSample s;
  dev->read(0, s);
  dev->read(1, s);
  EXPECT_EQ(s.stylus.p, sim.hand().position());  // exact, sampled every tick
}

TEST(OperatorFreehandMode, DeviceModeStillClamps) {
  auto dev = op::create_device(operator_values("device"), ctx());
  EXPECT_DOUBLE_EQ(dev->force_limit(), 3.3);
  dev->write(Vec3(0, 0, 40.0));
  EXPECT_NEAR(static_cast<const op::SimulatedOperatorDevice&>(*dev).rendered_force().norm(), 3.3,
              1e-12);
}

// The late-force correction gives exactly the step that had the amended force from the start.
TEST(OperatorFreehandMode, AmendingTheLastForceEqualsSteppingWithIt) {
  const op::OperatorParams p = op::parse_operator_params(operator_values("freehand"));
  const op::TrialDraw d = op::draw_trial(p, 4);
  const op::TextLayout t = op::layout_hershey_text("A", p.writing.font, d.letter_height);
  op::HandOperator a(p, d, t, 0.0, d.target_force, 1e-3), b(p, d, t, 0.0, d.target_force, 1e-3);
  for (int i = 0; i < 500; ++i) {
    const Vec3 guess(0, 0, 0.01 * i), actual(0.1, 0, 0.02 * i);
    a.step(guess);
    {
      test::AllocGuard guard;
      a.amend_last_force(actual);
      EXPECT_EQ(guard.count(), 0u);
    }
    b.step(actual);
    ASSERT_NEAR((a.position() - b.position()).norm(), 0.0, 1e-12) << i;
    ASSERT_NEAR((a.velocity() - b.velocity()).norm(), 0.0, 1e-12) << i;
  }
}

TEST(OperatorFreehandMode, RejectsAnUnknownMode) {
  try {
    op::create_device(operator_values("pen"), ctx());
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("'mode'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace teleop
