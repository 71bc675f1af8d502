// TeleopModes: exact pass-through when neutral, motion scale and locks without jumps, the
// alignment gate (hold until aligned, rate-limited catch-up), feedback scale and cap.
#include "teleop/core/teleop_modes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace teleop {
namespace {

constexpr double kPi = 3.14159265358979323846;

TeleopModes::Params params(const std::vector<std::pair<std::string, ParamValue>>& set = {}) {
  ParamValues v = ParamValues::defaults(TeleopModes::param_table());
  for (const auto& [k, x] : set) v.set(k, x);
  return TeleopModes::configure(v, 1000);
}

ParamValue num(double x) { return {ParamType::kScalar, {x}, {}}; }
ParamValue flag(bool b) { return {ParamType::kBool, {b ? 1.0 : 0.0}, {}}; }

TeleopModes::Inputs at(const Vec3& p, const Quat& q, bool engaged) {
  TeleopModes::Inputs in;
  in.stylus.p = p;
  in.stylus.q = q;
  in.engaged = engaged;
  return in;
}

TEST(TeleopModes, NeutralByDefaultIsExactPassThrough) {
  const auto p = params();
  EXPECT_TRUE(p.neutral());
  EXPECT_EQ(p.align_tolerance, 0.0);
  auto s = TeleopModes::make_state();
  TeleopModes::Outputs out;
  const Vec3 x(0.1234567, -0.3, 1.0 / 3.0);
  const Quat q = Quat(Eigen::AngleAxisd(0.3, Vec3::UnitY()));
  TeleopModes::step(p, s, at(x, q, true), out);
  EXPECT_EQ(out.stylus.p, x);  // bitwise
  EXPECT_EQ(out.stylus.q.coeffs(), q.coeffs());
  EXPECT_TRUE(out.engaged);
  EXPECT_EQ(s.phase, TeleopPhase::kFollowing);
  const Vec3 f(1.5, -2.0, 3.25);
  EXPECT_EQ(TeleopModes::scale_force(p, f), f);
}

TEST(TeleopModes, MotionScaleChangeAtRunTimeDoesNotJump) {
  auto p = params();
  auto s = TeleopModes::make_state();
  TeleopModes::Outputs out;
  TeleopModes::step(p, s, at({0.1, 0, 0}, Quat::Identity(), true), out);
  p.motion_scale = 0.5;
  TeleopModes::rebase(s);
  TeleopModes::step(p, s, at({0.1, 0, 0}, Quat::Identity(), true), out);
  EXPECT_NEAR(out.stylus.p.x(), 0.1, 1e-15);  // no jump at the change
  TeleopModes::step(p, s, at({0.3, 0, 0}, Quat::Identity(), true), out);
  EXPECT_NEAR(out.stylus.p.x(), 0.2, 1e-12);  // 0.2 m of stylus -> 0.1 m of robot
}

TEST(TeleopModes, TranslationLockHoldsAndUnlockContinues) {
  auto p = params({{"lock_translation", flag(true)}});
  auto s = TeleopModes::make_state();
  TeleopModes::Outputs out;
  TeleopModes::step(p, s, at({0.1, 0, 0}, Quat::Identity(), true), out);
  const Quat turned(Eigen::AngleAxisd(0.2, Vec3::UnitZ()));
  TeleopModes::step(p, s, at({0.5, 0.2, 0}, turned, true), out);
  EXPECT_NEAR((out.stylus.p - Vec3(0.1, 0, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(out.stylus.q.angularDistance(turned), 0.0, 1e-12);  // rotation still follows
  p.lock_translation = false;
  TeleopModes::rebase(s);
  TeleopModes::step(p, s, at({0.6, 0.2, 0}, turned, true), out);
  EXPECT_NEAR((out.stylus.p - Vec3(0.2, 0, 0)).norm(), 0.0, 1e-12);
}

TEST(TeleopModes, RotationLockHoldsOrientation) {
  auto p = params({{"lock_rotation", flag(true)}});
  auto s = TeleopModes::make_state();
  TeleopModes::Outputs out;
  TeleopModes::step(p, s, at({0, 0, 0}, Quat::Identity(), true), out);
  TeleopModes::step(p, s, at({0.1, 0, 0}, Quat(Eigen::AngleAxisd(0.7, Vec3::UnitX())), true), out);
  EXPECT_NEAR(out.stylus.q.angularDistance(Quat::Identity()), 0.0, 1e-12);
  EXPECT_NEAR(out.stylus.p.x(), 0.1, 1e-12);
}

TEST(TeleopModes, GateHoldsUntilTheOperatorAligns) {
  const auto p = params({{"align_tolerance", num(5.0)}});
  auto s = TeleopModes::make_state();
  TeleopModes::Outputs out;
  auto in = at({0, 0, 0}, Quat(Eigen::AngleAxisd(30.0 * kPi / 180, Vec3::UnitZ())), true);
  in.robot_now.q = Quat::Identity();
  for (int i = 0; i < 100; ++i) {
    TeleopModes::step(p, s, in, out);
    ASSERT_FALSE(out.engaged) << i;
    ASSERT_EQ(s.phase, TeleopPhase::kAligning);
    ASSERT_FALSE(out.hold_orientation);  // no catch-up: the robot just holds
  }
  EXPECT_NEAR(s.align_error, 30.0 * kPi / 180, 1e-9);
  in.stylus.q = Quat(Eigen::AngleAxisd(4.0 * kPi / 180, Vec3::UnitZ()));  // within 5 deg
  TeleopModes::step(p, s, in, out);
  EXPECT_TRUE(out.engaged);
  EXPECT_TRUE(out.just_aligned);
  EXPECT_EQ(s.phase, TeleopPhase::kFollowing);
  // A clutch re-arms the gate.
  in.engaged = false;
  TeleopModes::step(p, s, in, out);
  EXPECT_EQ(s.phase, TeleopPhase::kClutched);
  in.engaged = true;
  in.stylus.q = Quat(Eigen::AngleAxisd(-20.0 * kPi / 180, Vec3::UnitZ()));
  TeleopModes::step(p, s, in, out);
  EXPECT_EQ(s.phase, TeleopPhase::kAligning);
}

TEST(TeleopModes, CatchUpSlewsAtTheRateThenFollows) {
  // 30 deg at 60 deg/s with a 1 deg tolerance: following after (30 - 1) / 60 s = 483 ticks.
  const auto p = params({{"align_tolerance", num(1.0)}, {"align_rate", num(60.0)}});
  auto s = TeleopModes::make_state();
  TeleopModes::Outputs out;
  auto in = at({0, 0, 0}, Quat(Eigen::AngleAxisd(30.0 * kPi / 180, Vec3::UnitZ())), true);
  int ticks = 0;
  double last_angle = 0.0;
  while (!out.engaged && ticks < 2000) {
    TeleopModes::step(p, s, in, out);
    if (!out.engaged) {
      ASSERT_TRUE(out.hold_orientation);
      const double a = out.hold_q.angularDistance(Quat::Identity());
      ASSERT_LE(a - last_angle, 60.0 * kPi / 180 * 0.001 + 1e-12);  // rate-limited
      last_angle = a;
    }
    ++ticks;
  }
  EXPECT_NEAR(ticks, 484, 2);
}

// Registration: the tool_rotation from a stylus and a robot orientation makes that pair aligned,
// whatever the mapping's frame rotation; after a clutch the gate measures from that relation.
TEST(TeleopModes, RegisteredToolRotationAlignsThePosesItWasTakenAt) {
  const Mat3 R_hb_to_rb =
      Quat(Eigen::AngleAxisd(0.9, Vec3(1, -2, 0.5).normalized())).toRotationMatrix();
  const Quat stylus(Eigen::AngleAxisd(-0.4, Vec3(0.3, 1, 0).normalized()));
  const Quat robot(Eigen::AngleAxisd(2.6, Vec3(0, 0.2, 1).normalized()));
  auto p = params({{"align_tolerance", num(10.0)}});
  EXPECT_GT(TeleopModes::alignment_angle(p, R_hb_to_rb, stylus, robot), 1.0);  // identity: off
  const Mat3 r = TeleopModes::registered_tool_rotation(R_hb_to_rb, stylus, robot);
  EXPECT_NEAR((r * r.transpose() - Mat3::Identity()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
  p.tool_rotation = Quat(r);
  EXPECT_NEAR(TeleopModes::alignment_angle(p, R_hb_to_rb, stylus, robot), 0.0, 1e-7);

  // The first engage at the registered poses follows at once, as the shipped scenarios do.
  auto s = TeleopModes::make_state();
  TeleopModes::Outputs out;
  TeleopModes::Inputs in = at({0, 0, 0}, stylus, true);
  in.robot_now.q = robot;
  in.R_hb_to_rb = R_hb_to_rb;
  TeleopModes::step(p, s, in, out);
  EXPECT_TRUE(out.engaged);
  EXPECT_TRUE(out.just_aligned);
  // Clutch, turn the stylus 15 deg, re-engage: the robot holds until it is back within 10 deg.
  in.engaged = false;
  TeleopModes::step(p, s, in, out);
  in.engaged = true;
  in.stylus.q = stylus * Quat(Eigen::AngleAxisd(15.0 * kPi / 180, Vec3::UnitX()));
  TeleopModes::step(p, s, in, out);
  EXPECT_FALSE(out.engaged);
  EXPECT_NEAR(s.align_error, 15.0 * kPi / 180, 1e-7);
  in.stylus.q = stylus * Quat(Eigen::AngleAxisd(9.0 * kPi / 180, Vec3::UnitX()));
  TeleopModes::step(p, s, in, out);
  EXPECT_TRUE(out.engaged);
}

TEST(TeleopModes, FeedbackScaleAndCap) {
  const auto p = params({{"feedback_scale", num(0.5)}, {"max_feedback_force", num(2.0)}});
  EXPECT_NEAR((TeleopModes::scale_force(p, {0, 0, 2}) - Vec3(0, 0, 1)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(TeleopModes::scale_force(p, {0, 0, -10}).norm(), 2.0, 1e-12);
  const auto none = params({{"feedback_scale", num(0.0)}});
  EXPECT_EQ(TeleopModes::scale_force(none, {1, 2, 3}), Vec3::Zero());
}

TEST(TeleopModes, RejectsAnImproperToolRotation) {
  ParamValues v = ParamValues::defaults(TeleopModes::param_table());
  v.set("tool_rotation", {ParamType::kMat3, {1, 0, 0, 0, 1, 0, 0, 0, -1}, {}});
  try {
    TeleopModes::configure(v, 1000);
    FAIL() << "accepted a reflection";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("teleop.tool_rotation"), std::string::npos);
  }
}

}  // namespace
}  // namespace teleop
