// EnergyTank and the bounded_wall feedback: the tank never goes negative and bounds the energy
// delivered by what was absorbed plus its initial budget; the feedback equals the paper's
// virtualized spring-damper free of the bound, renders a wall at it, stays in the device's
// range; step() does not allocate.
#include "teleop/bounded_wall/bounded_wall.h"

#include <gtest/gtest.h>

#include <random>

#include "alloc_guard.h"
#include "teleop/virtual_spring_damper/virtual_spring_damper.h"

namespace teleop::bounded_wall {
namespace {

TEST(EnergyTank, NeverNegativeWhateverTheForceAndVelocity) {
  EnergyTank tank({0.05, 0.5});
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> f(-5.0, 5.0), v(-0.3, 0.3);
  double delivered = 0.0, absorbed = 0.0;
  for (int i = 0; i < 200000; ++i) {
    Vec3 force(f(rng), f(rng), f(rng));
    const Vec3 vel(v(rng), v(rng), v(rng));
    tank.pass(force, vel, 1e-3);
    const double e = force.dot(vel) * 1e-3;
    (e > 0 ? delivered : absorbed) += std::abs(e);
    ASSERT_GE(tank.level(), 0.0) << "tick " << i;
    ASSERT_LE(tank.level(), 0.5);
  }
  EXPECT_LE(delivered, 0.05 + absorbed + 1e-9);  // passive at the port
}

TEST(EnergyTank, AMovingWallCannotPumpEnergyIntoTheOperator) {
  // A wall spring whose anchor walks towards the operator pushes them out for ever: without the
  // tank it delivers K d v per tick; with it, no more than the initial budget.
  EnergyTank tank({0.01, 0.5});
  double delivered = 0.0;
  double anchor = 0.0, x = -0.001;  // the stylus is 1 mm into the wall
  for (int i = 0; i < 5000; ++i) {
    anchor += 1e-5;                        // 10 mm/s towards the operator (+)
    const double x_next = anchor - 0.001;  // the hand yields: stays 1 mm in
    Vec3 force(1000.0 * (anchor - x), 0, 0);
    const Vec3 vel((x_next - x) / 1e-3, 0, 0);
    tank.pass(force, vel, 1e-3);
    delivered += force.dot(vel) * 1e-3;
    x = x_next;
    ASSERT_GE(tank.level(), 0.0);
  }
  EXPECT_LE(delivered, 0.01 + 1e-12);
  EXPECT_NEAR(tank.level(), 0.0, 1e-12);
}

TEST(EnergyTank, AFixedSpringIsLeftAlone) {
  // Compress and release a fixed spring: it returns what it stored (plus the explicit
  // discretisation's 1e-4 J: the force is taken at the start of each tick), the tank never
  // limits it.
  EnergyTank tank({0.001, 1.0});
  double x = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const double v = (i < 1000 ? -0.01 : 0.01);
    Vec3 force(-1000.0 * x, 0, 0);
    const Vec3 force_before = force;
    // Book with the velocity of the tick that follows the force (the tank's convention).
    tank.pass(force, Vec3(v, 0, 0), 1e-3);
    EXPECT_EQ(force, force_before) << i;
    x += v * 1e-3;
  }
  EXPECT_NEAR(tank.level(), 0.001 - 1e-4, 1e-6);
}

TEST(EnergyTank, BrokenParametersNameTheKey) {
  EXPECT_THROW(EnergyTank({-1.0, 0.5}), ConfigError);
  try {
    EnergyTank tank({1.0, 0.5});
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("tank.capacity"), std::string::npos);
  }
}

FeedbackInputs contact_inputs() {
  FeedbackInputs in;
  in.p_c = Vec3(0.57, 0.0, 0.45);
  in.p_h = Vec3(0.60, 0.0, 0.45);  // 30 mm beyond p_c along base x
  in.p_d = in.p_h;
  in.R_rb_to_hb << 0, -1, 0, 0, 0, 1, -1, 0, 0;  // scenario C's mapping, transposed
  in.device_force_limit = 3.3;
  return in;
}

TEST(BoundedWall, FreeOfTheBoundItIsThePapersVirtualFeedback) {
  ParamValues v;
  v.set_flag("tank.enabled", false);
  auto d = make_feedback(v, BlockContext{});
  ParamValues c;
  c.set_vec3("stiffness", Vec3::Constant(25.0));
  c.set_vec3("damping", Vec3::Constant(2.0));
  auto paper = virtual_spring_damper::make_feedback(c, BlockContext{});
  FeedbackInputs in = contact_inputs();
  in.error_rate_ee = Vec3(0.0, 0.0, 0.01);
  FeedbackOutputs a, b;
  d->step(in, a);
  paper->step(in, b);
  EXPECT_TRUE(a.force_device.isApprox(b.force_device, 1e-12));
  EXPECT_TRUE(std::isnan(a.energy_tank_J));  // no tank: nothing to log
}

TEST(BoundedWall, AtTheBoundTheOperatorFeelsAWall) {
  ParamValues v;
  v.set_flag("tank.enabled", false);
  auto d = make_feedback(v, BlockContext{});
  FeedbackInputs in = contact_inputs();
  in.p_d = Vec3(0.598, 0.0, 0.45);  // the bound holds the reference 2 mm behind p_h
  in.saturated = {true, false, false};
  FeedbackOutputs out;
  d->step(in, out);
  // Device z (towards the operator) = -base x: wall 1000 N/m x 2 mm + 25 N/m x 28 mm = 2.7 N.
  EXPECT_NEAR(out.force_device.z(), 1000.0 * 0.002 + 25.0 * 0.028, 1e-9);
  in.p_d = Vec3(0.59, 0.0, 0.45);  // 10 mm beyond the wall: the device's 3.3 N
  d->step(in, out);
  EXPECT_NEAR(out.force_device.norm(), 3.3, 1e-9);
  EXPECT_TRUE(out.clamped);
}

TEST(BoundedWall, ReportsItsTankAndStartsFull) {
  auto d = make_feedback(ParamValues{}, BlockContext{});
  FeedbackInputs in = contact_inputs();
  FeedbackOutputs out;
  d->reset();
  d->step(in, out);
  EXPECT_DOUBLE_EQ(out.energy_tank_J, 0.05);
}

TEST(BoundedWall, BadKeysAreRejected) {
  ParamValues v;
  v.set_scalar("wall.stifness", 10.0);
  EXPECT_THROW(make_feedback(v, BlockContext{}), ConfigError);
  ParamValues w;
  w.set_scalar("wall.stiffness", -1.0);
  EXPECT_THROW(make_feedback(w, BlockContext{}), ConfigError);
}

TEST(BoundedWall, StepDoesNotAllocate) {
  auto d = make_feedback(ParamValues{}, BlockContext{});
  FeedbackInputs in = contact_inputs();
  in.saturated = {true, false, false};
  FeedbackOutputs out;
  std::size_t count = 0;
  {
    test::AllocGuard guard;
    d->reset();
    for (int i = 0; i < 1000; ++i) {
      in.p_h.x() = 0.60 + 0.001 * std::sin(i * 0.01);
      in.p_d.x() = 0.598;
      d->step(in, out);
    }
    count = guard.count();
  }
  EXPECT_EQ(count, 0u);
}

}  // namespace
}  // namespace teleop::bounded_wall
