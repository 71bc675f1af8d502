// ToolGravityCompensation: removes the tool weight (force and torque) in any orientation.
#include "teleop/admittance/gravity_compensation.h"

#include <gtest/gtest.h>

#include "test_util.h"

namespace teleop::test {
namespace {

using admittance::ToolGravityCompensation;

TEST(ToolGravityCompensation, RemovesToolWeightForSeveralOrientations) {
  ToolGravityCompensation::Params p;
  p.tool_mass = 0.42;
  p.tool_com = Vec3(0.005, -0.01, 0.09);
  ToolGravityCompensation gc(p);
  Wall wall;
  wall.tool_mass = p.tool_mass;
  wall.tool_com = p.tool_com;
  const Quat orientations[] = {Quat::Identity(),
                               tool_down(),
                               rot(std::numbers::pi / 2, Vec3::UnitY()),
                               rot(0.7, Vec3(1.0, 2.0, -0.5)),
                               tool_down() * rot(1.3, Vec3(0.2, 1.0, 0.0)),
                               rot(-2.1, Vec3(0.3, -0.4, 0.9))};
  for (const Quat& q : orientations) {
    const Mat3 R = q.toRotationMatrix();
    Wrench raw = wall.sensor(Vec3(0.0, 0.0, 1.0), q);  // no contact
    EXPECT_GT(raw.force.norm(), 4.0);
    Wrench c = gc.compensate(raw, R);
    EXPECT_LT(c.force.norm(), 1e-12);
    EXPECT_LT(c.torque.norm(), 1e-12);
    // With contact only the contact reaction remains.
    raw = wall.sensor(Vec3(0.0, 0.0, -0.001), q);
    c = gc.compensate(raw, R);
    EXPECT_LT((R * c.force - Vec3(0.0, 0.0, 10.0)).norm(), 1e-9);
  }
}

TEST(ToolGravityCompensation, UsesTheConfiguredGravityVector) {
  ToolGravityCompensation::Params p;
  p.tool_mass = 1.0;
  p.gravity = Vec3(0.0, -9.81, 0.0);  // base frame mounted on a wall
  ToolGravityCompensation gc(p);
  const Quat q = rot(0.4, Vec3::UnitX());
  Wrench raw;
  raw.force = q.toRotationMatrix().transpose() * p.gravity;
  EXPECT_LT(gc.compensate(raw, q.toRotationMatrix()).force.norm(), 1e-12);
}

}  // namespace
}  // namespace teleop::test
