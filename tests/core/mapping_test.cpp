#include "teleop/core/mapping.h"

#include <gtest/gtest.h>

namespace teleop {
namespace {

Mat3 rot_z(double a) { return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix(); }

TEST(StylusMapping, EngagingCapturesOffsetsSoTheRobotDoesNotJump) {
  ParamValues v = ParamValues::defaults(StylusMapping::param_table());
  const auto p = StylusMapping::configure(v);
  Pose robot{Vec3(0.4, -0.1, 0.3), Quat(Eigen::AngleAxisd(M_PI, Vec3::UnitX()))};
  auto s = StylusMapping::make_state(robot);
  StylusMapping::Outputs out;
  Pose stylus{Vec3(0.01, 0.02, 0.03), Quat(Eigen::AngleAxisd(0.3, Vec3::UnitY()))};
  StylusMapping::step(p, s, {stylus, false, robot}, out);
  EXPECT_FALSE(out.engaged);
  EXPECT_TRUE(out.target.p.isApprox(robot.p));
  StylusMapping::step(p, s, {stylus, true, robot}, out);
  EXPECT_TRUE(out.just_engaged);
  EXPECT_NEAR((out.target.p - robot.p).norm(), 0.0, 1e-15);
  EXPECT_NEAR(out.target.q.angularDistance(robot.q), 0.0, 1e-12);
}

TEST(StylusMapping, MapsDisplacementThroughTheFrameRotation) {
  ParamValues v = ParamValues::defaults(StylusMapping::param_table());
  const Mat3 R = rot_z(M_PI / 2);
  ParamValue rv;
  rv.type = ParamType::kMat3;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) rv.numbers.push_back(R(r, c));
  v.set("rotation", rv);
  const auto p = StylusMapping::configure(v);
  const Pose robot{Vec3(0.5, 0, 0.2), Quat::Identity()};
  auto s = StylusMapping::make_state(robot);
  StylusMapping::Outputs out;
  Pose stylus{Vec3(0.1, 0.1, 0.1), Quat::Identity()};
  StylusMapping::step(p, s, {stylus, true, robot}, out);
  // Move the stylus +1 cm along device x: the robot moves +1 cm along base y (R = Rz(90)).
  stylus.p.x() += 0.01;
  const Quat dq(Eigen::AngleAxisd(0.2, Vec3::UnitX()));
  stylus.q = dq;
  StylusMapping::step(p, s, {stylus, true, robot}, out);
  EXPECT_NEAR(out.target.p.x(), 0.5, 1e-12);
  EXPECT_NEAR(out.target.p.y(), 0.01, 1e-12);
  EXPECT_NEAR(out.target.p.z(), 0.2, 1e-12);
  // R_Re^Rb = R_Hb^Rb R_He^Hb R_Re^He with R_Re^He = R_Hb^Rb^T (identity stylus at engage).
  const Mat3 expected = R * dq.toRotationMatrix() * R.transpose();
  EXPECT_TRUE(out.target.q.toRotationMatrix().isApprox(expected, 1e-12));
}

TEST(StylusMapping, RejectsAnImproperRotation) {
  ParamValues v = ParamValues::defaults(StylusMapping::param_table());
  ParamValue rv;
  rv.type = ParamType::kMat3;
  rv.numbers = {1, 0, 0, 0, 1, 0, 0, 0, -1};  // a reflection
  v.set("rotation", rv);
  try {
    StylusMapping::configure(v);
    FAIL() << "accepted a reflection";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("mapping.rotation"), std::string::npos);
  }
}

}  // namespace
}  // namespace teleop
