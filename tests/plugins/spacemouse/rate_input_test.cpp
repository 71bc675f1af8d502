// Rate control of the SpaceMouse device, without libspnav.
#include "teleop/spacemouse/rate_input.h"

#include <gtest/gtest.h>

#include <cmath>

#include "alloc_guard.h"

namespace teleop::spacemouse {
namespace {

RateParams params() {
  RateParams p;
  p.full_scale = 350;
  p.deadband = 0.1;
  p.translation_speed = 0.05;
  p.rotation_speed = 0.5;
  return p;
}

TEST(SpaceMouseRate, DeadbandThenLinearToFullScale) {
  EXPECT_EQ(RateInput::shape(30, 350, 0.1), 0.0);  // 8.6 % < 10 %
  EXPECT_EQ(RateInput::shape(-35, 350, 0.1), 0.0);
  EXPECT_NEAR(RateInput::shape(350, 350, 0.1), 1.0, 1e-12);
  EXPECT_NEAR(RateInput::shape(-1000, 350, 0.1), -1.0, 1e-12);  // clamped
  EXPECT_NEAR(RateInput::shape(0.55 * 350, 350, 0.1), 0.5, 1e-12);
}

TEST(SpaceMouseRate, IntegratesOnlyWhileEngagedInTheDeviceFrame) {
  RateInput r(params());
  r.on_motion({350, 0, 350, 0, 0, 0});  // right, and away from the user (libspnav +z)
  r.advance(1.0);
  EXPECT_EQ(r.pose().p, Vec3::Zero());  // not engaged: nothing moves
  r.on_button(0, true);
  ASSERT_TRUE(r.engaged());
  {
    test::AllocGuard guard;
    for (int i = 0; i < 1000; ++i) r.advance(1e-3);
    EXPECT_EQ(guard.count(), 0u);
  }
  EXPECT_NEAR(r.pose().p.x(), 0.05, 1e-9);
  EXPECT_NEAR(r.pose().p.z(), -0.05, 1e-9);  // H_b z points towards the user
  r.on_motion({0, 0, 0, 0, 0, 0});
  r.advance(1.0);
  EXPECT_NEAR(r.pose().p.x(), 0.05, 1e-9);  // released: rate zero, position held
}

TEST(SpaceMouseRate, ToggleAndHoldEngagement) {
  RateInput toggle(params());
  toggle.on_button(0, true);
  toggle.on_button(0, false);
  EXPECT_TRUE(toggle.engaged());
  toggle.on_button(1, true);  // another button: ignored
  EXPECT_TRUE(toggle.engaged());
  toggle.on_button(0, true);
  EXPECT_FALSE(toggle.engaged());
  RateParams hp = params();
  hp.toggle = false;
  RateInput hold(hp);
  hold.on_button(0, true);
  EXPECT_TRUE(hold.engaged());
  hold.on_button(0, false);
  EXPECT_FALSE(hold.engaged());
}

TEST(SpaceMouseRate, StaysInsideTheWorkspaceBox) {
  RateParams p = params();
  p.workspace = Vec3(0.1, 0.1, 0.1);
  RateInput r(p);
  r.on_button(0, true);
  r.on_motion({-350, 350, 0, 0, 0, 0});
  r.advance(10.0);
  EXPECT_NEAR(r.pose().p.x(), -0.05, 1e-12);
  EXPECT_NEAR(r.pose().p.y(), 0.05, 1e-12);
}

TEST(SpaceMouseRate, RotationRateAboutTheDeviceAxes) {
  RateInput r(params());
  r.on_button(0, true);
  r.on_motion({0, 0, 0, 0, 0, -350});  // libspnav -rz = +z in H_b
  for (int i = 0; i < 1000; ++i) r.advance(1e-3);
  const Eigen::AngleAxisd aa(r.pose().q);
  EXPECT_NEAR(aa.angle(), 0.5, 1e-9);
  EXPECT_NEAR(aa.axis().z(), 1.0, 1e-9);
}

}  // namespace
}  // namespace teleop::spacemouse
