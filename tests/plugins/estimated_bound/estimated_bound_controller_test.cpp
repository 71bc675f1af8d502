// The estimated_bound controller in closed loop with a point robot (it tracks p_c with one tick
// of delay) on an elastic plane: the force stays below bound.force for a soft, the nominal and a
// stiff surface and on a tilted one, where the paper's saturation (the admittance plugin) does
// not; parameters are validated; step() does not allocate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "press_loop.h"
#include "teleop/admittance/controller.h"
#include "teleop/estimated_bound/controller.h"

namespace teleop::estimated_bound {
namespace {

Quat tool_down() { return Quat(Eigen::AngleAxisd(std::numbers::pi, Vec3::UnitX())); }

// An elastic plane through `point` with outward unit normal `normal` (mostly +z).
struct Plane {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();
  double ke = 2e4;
  Vec3 reaction(const Vec3& p) const { return ke * std::max(0.0, -normal.dot(p - point)) * normal; }
  Wrench sensor(const Vec3& p, const Quat& q) const {
    Wrench w;
    w.force = q.toRotationMatrix().transpose() * reaction(p);
    return w;
  }
};

// Paper-like admittance (scenario C's normal axis), shared by scenario D's and C's controllers.
ParamValues admittance_values() {
  ParamValues v;
  v.set_vec3("mass", Vec3::Constant(2.0));
  v.set_vec3("damping", Vec3(400.0, 400.0, 99.0));
  v.set_vec3("stiffness", Vec3(20000.0, 20000.0, 2500.0));
  return v;
}

// Scenario D's controller; the point robot needs no servo model.
ParamValues d_values() {
  ParamValues v = admittance_values();
  v.set_scalar("tracking.bandwidth", 0.0);
  v.set_scalar("tracking.compliance", 0.0);
  return v;
}

// Scenario C's controller (the admittance plugin with the reference saturation).
ParamValues c_values() {
  ParamValues v = admittance_values();
  v.set_flag("saturation.enabled", true);
  v.set_vec3("saturation.threshold", Vec3::Constant(12.0));
  v.set_vec3("saturation.env_stiffness", Vec3::Constant(2e4));
  return v;
}

// The operator descends from 5 mm above the plane at 60 mm/s to 40 mm into it, then slides
// `slide` metres along base x at 50 mm/s. Returns the peak reaction along the plane normal.
double run(Controller& ctrl, const Plane& plane, double slide, double* final_force = nullptr) {
  const Quat q = tool_down();
  Vec3 p(0.0, 0.0, 0.005);
  ctrl.reset({p, q});
  ControllerInputs in;
  in.q_h = in.q_e = q;
  ControllerOutputs out;
  double peak = 0.0;
  const int press_ticks = 1500, slide_ticks = static_cast<int>(slide / 0.05 * 1000);
  for (int i = 0; i < press_ticks + slide_ticks + 500; ++i) {
    const double z = std::max(0.005 - 0.06 * i * 1e-3, -0.040);
    const double x = i < press_ticks ? 0.0 : std::min(slide, 0.05 * (i - press_ticks) * 1e-3);
    in.p_h = Vec3(x, 0.0, z);
    in.sensor = plane.sensor(p, q);
    ctrl.step(in, out);
    p = out.p_c;  // the robot reaches p_c one tick later
    peak = std::max(peak, plane.reaction(p).norm());
  }
  if (final_force) *final_force = plane.reaction(p).norm();
  return peak;
}

TEST(EstimatedBoundController, HoldsTheBoundOnSoftNominalAndStiffSurfaces) {
  for (double ke : {2e4 / 3.0, 2e4, 6e4}) {
    Plane plane;
    plane.ke = ke;
    auto d = make_controller(d_values(), BlockContext{});
    double end = 0.0;
    const double peak = run(*d, plane, 0.0, &end);
    EXPECT_LE(peak, 12.0) << "ke " << ke;
    EXPECT_GT(end, 9.0) << "ke " << ke << ": the bound is used";
    // The paper's saturation settles at f_th (1 + K_eq / K_e) above f_th, after a transient.
    auto c = admittance::make_controller(c_values(), BlockContext{});
    EXPECT_GT(run(*c, plane, 0.0), 12.5) << "ke " << ke;
  }
}

TEST(EstimatedBoundController, HoldsTheBoundWhileSlidingOnATiltedSurface) {
  Plane plane;
  const double tilt = 10.0 * std::numbers::pi / 180.0;
  plane.normal = Vec3(-std::sin(tilt), 0.0, std::cos(tilt));  // rises along +x
  auto d = make_controller(d_values(), BlockContext{});
  const double d_peak = run(*d, plane, 0.08);
  auto c = admittance::make_controller(c_values(), BlockContext{});
  const double c_peak = run(*c, plane, 0.08);
  EXPECT_LE(d_peak, 12.0);
  EXPECT_GT(c_peak, 15.0);  // C's limit was latched where the board was at activation
}

TEST(EstimatedBoundController, FlagsTheHeldAxisAndCountsOnsets) {
  Plane plane;
  auto ctrl = make_controller(d_values(), BlockContext{});
  auto& d = static_cast<EstimatedBoundController&>(*ctrl);
  run(d, plane, 0.0);
  const auto& diag = d.diagnostics();
  EXPECT_TRUE(diag.bound.force_limited || diag.s_h > diag.bound.s_d);
  EXPECT_NEAR(diag.estimate.stiffness, 2e4, 0.1 * 2e4);
  EXPECT_NEAR(diag.estimate.rest, 0.0, 0.2e-3);  // along the tool axis (down): rest at z = 0
}

TEST(EstimatedBoundController, UnknownAndBadKeysAreRejected) {
  ParamValues v = d_values();
  v.set_scalar("bound.forse", 3.0);
  EXPECT_THROW(make_controller(v, BlockContext{}), ConfigError);
  v = d_values();
  v.set_scalar("estimator.stiffness_min", 1e6);  // above stiffness_max
  try {
    make_controller(v, BlockContext{});
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("estimator.stiffness_min"), std::string::npos);
  }
  v = d_values();
  v.set_vec3("stiffness", Vec3(2e4, 2e4, 0.0));
  EXPECT_THROW(make_controller(v, BlockContext{}), ConfigError);
}

TEST(EstimatedBoundController, StepDoesNotAllocate) {
  Plane plane;
  ParamValues v = d_values();
  v.set_scalar("tracking.bandwidth", 30.0);
  v.set_scalar("tracking.compliance", 9.5e-6);
  auto ctrl = make_controller(v, BlockContext{});
  EXPECT_EQ(test::press_loop_allocations(*ctrl, plane, Vec3(0.0, 0.0, 0.005), tool_down(), 3000),
            0u);
}

}  // namespace
}  // namespace teleop::estimated_bound
