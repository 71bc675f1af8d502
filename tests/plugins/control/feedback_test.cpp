// Feedback strategies: cosh mapping, virtual spring-damper, none; force-limit clamping.
#include <gtest/gtest.h>

#include "teleop/measured_cosh/measured_cosh.h"
#include "teleop/no_feedback/no_feedback.h"
#include "teleop/virtual_spring_damper/virtual_spring_damper.h"
#include "test_util.h"

namespace teleop::test {
namespace {

std::unique_ptr<Feedback> cosh_feedback(const std::string& offset, double limit = 100.0) {
  ParamValues v;
  v.set_text("offset", offset);
  v.set_scalar("device_force_limit", limit);
  return measured_cosh::make_feedback(v, BlockContext{});
}

Vec3 render(Feedback& fb, const FeedbackInputs& in, bool* clamped = nullptr) {
  FeedbackOutputs out;
  fb.step(in, out);
  if (clamped != nullptr) *clamped = out.clamped;
  return out.force_device;
}

Vec3 render_ee_force(Feedback& fb, const Vec3& f_ee) {
  FeedbackInputs in;
  in.force_ee = f_ee;
  return render(fb, in);
}

TEST(MeasuredCosh, FourNewtonsAtTheMaximumExpectedForceInBothModes) {
  for (const char* mode : {"rescale", "keep"}) {
    auto fb = cosh_feedback(mode);
    EXPECT_NEAR(render_ee_force(*fb, Vec3(12.0, 0.0, 0.0)).x(), 4.0, 1e-12) << mode;
    EXPECT_NEAR(render_ee_force(*fb, Vec3(0.0, -12.0, 0.0)).y(), -4.0, 1e-12) << mode;
    EXPECT_NEAR(render_ee_force(*fb, Vec3(0.0, 0.0, 12.0)).z(), 4.0, 1e-12) << mode;
  }
}

TEST(MeasuredCosh, RescaleIsZeroAtZeroOddAndFlat) {
  auto fb = cosh_feedback("rescale");
  EXPECT_EQ(render_ee_force(*fb, Vec3::Zero()), Vec3::Zero());
  const Vec3 a = render_ee_force(*fb, Vec3(3.0, -3.0, 0.0));
  EXPECT_GT(a.x(), 0.0);
  EXPECT_DOUBLE_EQ(a.y(), -a.x());
  const double eps = 1e-4;  // C1 at zero: g(eps) / eps -> 0
  EXPECT_LT(render_ee_force(*fb, Vec3(eps, 0.0, 0.0)).x() / eps, 1e-3);
  double last = 0.0;  // monotone
  for (double f = 0.5; f <= 12.0; f += 0.5) {
    const double g = render_ee_force(*fb, Vec3(f, 0.0, 0.0)).x();
    EXPECT_GT(g, last);
    last = g;
  }
}

TEST(MeasuredCosh, KeepAppliesTheLiteralCoshAboveTheDeadband) {
  auto fb = cosh_feedback("keep");
  EXPECT_EQ(render_ee_force(*fb, Vec3(0.4, -0.4, 0.0)), Vec3::Zero());  // deadband 0.5 N
  const double k = std::log(4.0 + std::sqrt(15.0)) / 12.0;
  EXPECT_NEAR(render_ee_force(*fb, Vec3(0.6, 0.0, 0.0)).x(), std::cosh(k * 0.6), 1e-12);
  EXPECT_NEAR(render_ee_force(*fb, Vec3(-6.0, 0.0, 0.0)).x(), -std::cosh(k * 6.0), 1e-12);
}

TEST(MeasuredCosh, RotatesForceAndMaximaIntoTheDeviceFrame) {
  ParamValues v;
  v.set_vec3("max_expected_force", Vec3(6.0, 12.0, 24.0));
  v.set_scalar("device_force_limit", 100.0);
  auto fb = measured_cosh::make_feedback(v, BlockContext{});
  FeedbackInputs in;
  in.q_e = rot(0.8, Vec3(1.0, -1.0, 2.0));
  in.R_rb_to_hb = rot(-0.5, Vec3(0.0, 1.0, 1.0)).toRotationMatrix();
  const Mat3 m = in.R_rb_to_hb * in.q_e.toRotationMatrix();
  const Vec3 f_max_hb = m.cwiseAbs() * Vec3(6.0, 12.0, 24.0);
  in.force_ee = m.transpose() * Vec3(f_max_hb.x(), -f_max_hb.y(), 0.0);
  const Vec3 out = render(*fb, in);
  EXPECT_NEAR(out.x(), 4.0, 1e-9);
  EXPECT_NEAR(out.y(), -4.0, 1e-9);
  EXPECT_NEAR(out.z(), 0.0, 1e-9);
}

TEST(MeasuredCosh, ClampsToTheSmallerLimitKeepingDirection) {
  auto fb = cosh_feedback("rescale", 3.3);
  FeedbackInputs in;
  in.force_ee = Vec3(12.0, 12.0, 0.0);  // (4, 4, 0) before the clamp
  bool clamped = false;
  Vec3 out = render(*fb, in, &clamped);
  EXPECT_TRUE(clamped);
  EXPECT_NEAR(out.norm(), 3.3, 1e-12);
  EXPECT_NEAR(out.x(), out.y(), 1e-12);
  in.device_force_limit = 2.0;
  out = render(*fb, in, &clamped);
  EXPECT_TRUE(clamped);
  EXPECT_NEAR(out.norm(), 2.0, 1e-12);
  in.force_ee = Vec3(1.0, 0.0, 0.0);
  render(*fb, in, &clamped);
  EXPECT_FALSE(clamped);
  in.force_ee = Vec3(1e6, 0.0, 0.0);  // huge force stays finite and clamped
  out = render(*fb, in, &clamped);
  EXPECT_TRUE(clamped);
  EXPECT_NEAR(out.x(), 2.0, 1e-12);
}

std::unique_ptr<Feedback> vsd(const Vec3& k, const Vec3& d, double limit) {
  ParamValues v;
  v.set_vec3("stiffness", k);
  v.set_vec3("damping", d);
  v.set_scalar("device_force_limit", limit);
  return virtual_spring_damper::make_feedback(v, BlockContext{});
}

TEST(VirtualSpringDamper, RendersMinusSpringDamperOnTheUnsaturatedError) {
  const Vec3 k(100.0, 150.0, 200.0), d(1.0, 2.0, 3.0);
  auto fb = vsd(k, d, 100.0);
  FeedbackInputs in;
  in.p_h = Vec3(0.30, 0.02, -0.010);
  in.p_c = Vec3(0.31, 0.01, 0.004);
  in.error_rate_ee = Vec3(0.05, -0.02, 0.1);
  in.q_e = tool_down() * rot(0.3, Vec3::UnitZ());
  in.R_rb_to_hb = rot(std::numbers::pi / 2, Vec3::UnitX()).toRotationMatrix();
  const Vec3 err = in.R_rb_to_hb * (in.p_h - in.p_c);
  const Vec3 rate = in.R_rb_to_hb * in.q_e.toRotationMatrix() * in.error_rate_ee;
  const Vec3 expected = -(k.cwiseProduct(err) + d.cwiseProduct(rate));
  bool clamped = true;
  EXPECT_LT((render(*fb, in, &clamped) - expected).norm(), 1e-12);
  EXPECT_FALSE(clamped);
}

TEST(VirtualSpringDamper, PushesTheStylusOutOfTheSurface) {
  auto fb = vsd(Vec3::Constant(120.0), Vec3::Zero(), 100.0);
  FeedbackInputs in;
  in.p_h = Vec3(0.0, 0.0, -0.02);  // operator pressed 2 cm below the compliant position
  const Vec3 out = render(*fb, in);
  EXPECT_NEAR(out.z(), 2.4, 1e-12);
}

TEST(VirtualSpringDamper, ClampsKeepingDirection) {
  auto fb = vsd(Vec3::Constant(500.0), Vec3::Zero(), 3.3);
  FeedbackInputs in;
  in.p_h = Vec3(0.03, 0.0, -0.04);
  bool clamped = false;
  const Vec3 out = render(*fb, in, &clamped);
  EXPECT_TRUE(clamped);
  EXPECT_NEAR(out.norm(), 3.3, 1e-12);
  EXPECT_LT((out.normalized() - Vec3(-0.6, 0.0, 0.8)).norm(), 1e-12);
  in.device_force_limit = 1.0;
  EXPECT_NEAR(render(*fb, in).norm(), 1.0, 1e-12);
}

TEST(NoFeedback, RendersNothing) {
  auto fb = no_feedback::make_feedback(ParamValues{}, BlockContext{});
  FeedbackInputs in;
  in.force_ee = Vec3(10.0, 0.0, 0.0);
  in.p_h = Vec3(1.0, 1.0, 1.0);
  bool clamped = true;
  EXPECT_EQ(render(*fb, in, &clamped), Vec3::Zero());
  EXPECT_FALSE(clamped);
}

}  // namespace
}  // namespace teleop::test
