// Time-domain passivity block: analytic energies, the controller on an active environment,
// the remote port's energy limit, configuration errors, no allocation.
#include "teleop/core/passivity.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "alloc_guard.h"

namespace teleop {
namespace {

constexpr int kRate = 1000;
constexpr double kDt = 1.0 / kRate;

Passivity::Params params(const char* mode, Passivity::Side side = Passivity::Side::kMaster,
                         double max_damping = 50.0, double kappa = 1.0) {
  ParamValues v = ParamValues::defaults(Passivity::param_table());
  v.set_text("mode", mode);
  v.set_scalar("max_damping", max_damping);
  v.set_scalar("power_scale", kappa);
  return Passivity::configure(v, kRate, side);
}

// A sampled virtual wall f = -K x pressed at constant speed: the observer books exactly
// -sum f(k-1) (x(k) - x(k-1)) = K v^2 dt^2 (n^2 - n) / 2, the stored energy minus the
// sampled wall's well-known leak K v^2 dt^2 n / 2.
TEST(Passivity, ObserverBooksTheExactEnergyOfASampledWallPress) {
  const auto p = params("po_pc");
  Passivity::State s = Passivity::make_state();
  const double K = 800.0, v = 0.05;
  Vec3 f_prev = Vec3::Zero();
  const int n = 400;
  for (int k = 0; k <= n; ++k) {
    const Vec3 x(0.0, 0.0, v * k * kDt);
    const Vec3 f = Passivity::step_master(p, s, {x, f_prev, -K * x});
    EXPECT_EQ(s.alpha, 0.0) << "pressing into a wall never needs damping, tick " << k;
    f_prev = f;
  }
  const double expected = 0.5 * K * v * v * kDt * kDt * (double(n) * n - n);
  EXPECT_NEAR(s.e_in, expected, 1e-12);
  EXPECT_EQ(s.e_out, 0.0);
  EXPECT_NEAR(Passivity::observed(s), expected, 1e-12);
}

// A constant force against a constant velocity: E = F v t, split into in and out by sign.
TEST(Passivity, ConstantForceConstantVelocityEnergyAndSigns) {
  const auto p = params("tdpa");  // tdpa: no budget received, so only the observer is checked
  Passivity::State s = Passivity::make_state();
  const Vec3 F(0.0, 2.0, 0.0);
  const Vec3 vel(0.0, -0.1, 0.0);  // moving against F: the operator puts energy in
  for (int k = 0; k <= 1000; ++k) Passivity::step_master(p, s, {vel * k * kDt, F, Vec3::Zero()});
  EXPECT_NEAR(s.e_in, 2.0 * 0.1 * 1.0, 1e-12);  // 0.2 J over 1 s
  EXPECT_EQ(s.e_out, 0.0);
}

// An active environment: the rendered force is a wall seen through a 50 ms delay, on a
// prescribed sinusoidal motion, so every cycle gives energy to the operator. Without the
// controller the observer goes negative; with it, it stays non-negative within a hair.
TEST(Passivity, ControllerKeepsTheObservedEnergyNonNegativeOnAnActiveEnvironment) {
  const double K = 300.0, A = 0.01, w = 2.0 * M_PI * 2.0;
  const int delay = 50;
  auto run = [&](const Passivity::Params& p, double& min_obs, double& e_diss) {
    Passivity::State s = Passivity::make_state();
    std::vector<double> hist;
    Vec3 f_prev = Vec3::Zero();
    min_obs = 0.0;
    for (int k = 0; k < 5000; ++k) {
      const double x = A * std::sin(w * k * kDt);
      hist.push_back(x);
      const double xd = k >= delay ? hist[static_cast<size_t>(k - delay)] : 0.0;
      const Vec3 f = Passivity::step_master(p, s, {Vec3(x, 0, 0), f_prev, Vec3(-K * xd, 0, 0)});
      f_prev = f;
      min_obs = std::min(min_obs, s.e_in - s.e_out);  // the true port energy
    }
    e_diss = s.e_diss;
  };
  double min_off = 0, diss_off = 0, min_on = 0, diss_on = 0;
  auto off = params("po_pc", Passivity::Side::kMaster, 0.0);  // no damping allowed: PO only
  run(off, min_off, diss_off);
  EXPECT_LT(min_off, -0.05) << "the delayed wall is active: it must give energy away";
  EXPECT_EQ(diss_off, 0.0);
  run(params("po_pc", Passivity::Side::kMaster, 1e4), min_on, diss_on);
  EXPECT_GT(min_on, -1e-4) << "the controller keeps E_obs >= 0 up to one tick's prediction error";
  EXPECT_GT(diss_on, 0.05);
}

// The damping force is capped by max_force and alpha by max_damping.
TEST(Passivity, DampingIsCappedByMaxDampingAndMaxForce) {
  ParamValues v = ParamValues::defaults(Passivity::param_table());
  v.set_text("mode", "po_pc");
  v.set_scalar("max_force", 0.5);
  v.set_scalar("velocity_filter", 0.0);
  const auto p = Passivity::configure(v, kRate, Passivity::Side::kMaster);
  Passivity::State s = Passivity::make_state();
  Passivity::step_master(p, s, {Vec3::Zero(), Vec3::Zero(), Vec3::Zero()});
  // Moving at 1 m/s with a 3 N force pushing along the motion, and nothing in the books.
  const Vec3 f = Passivity::step_master(p, s, {Vec3(1e-3, 0, 0), Vec3::Zero(), Vec3(3, 0, 0)});
  EXPECT_NEAR(s.alpha, 0.5, 1e-12);  // max_force / |v| = 0.5 < max_damping = 50
  EXPECT_NEAR(f.x(), 2.5, 1e-12);
}

// The remote port never outputs more than its budget, and lets steps that take energy back pass.
TEST(Passivity, RemoteStepIsLimitedToTheReceivedEnergyAndCatchesUp) {
  const auto p = params("tdpa", Passivity::Side::kRemote, 50.0, 4.0);
  Passivity::State s = Passivity::make_state();
  const double K = 2000.0;  // a spring plant below z = 0: the tool pushes down with K depth
  auto force = [&](const Vec3& ref) { return Vec3(0, 0, -K * std::max(0.0, -ref.z())); };
  Vec3 ref = Passivity::step_remote(p, s, Vec3::Zero(), Vec3::Zero());
  Passivity::receive(p, s, 1e-3);  // 1 mJ from the master => 4 mJ here
  EXPECT_DOUBLE_EQ(s.budget, 4e-3);
  Passivity::receive(p, s, 0.5e-3);  // an older packet cannot lower the budget
  EXPECT_DOUBLE_EQ(s.budget, 4e-3);
  for (int k = 1; k <= 300; ++k) {
    ref = Passivity::step_remote(p, s, Vec3(0, 0, -1e-5 * k), force(ref));
    EXPECT_LE(s.e_out, s.budget * (1 + 1e-9) + 1e-9) << "tick " << k;
  }
  // 4 mJ in a 2000 N/m spring: depth sqrt(2 E / K) = 2 mm, short of the 3 mm asked for.
  EXPECT_NEAR(-ref.z(), std::sqrt(2 * 4e-3 / K), 2e-4);
  EXPECT_GT(s.e_diss, 0.0);
  // More energy: the held-back reference catches up at drift_speed (2 cm/s), never in a jump.
  Passivity::receive(p, s, 1.0);
  for (int k = 0; k < 20; ++k) {
    const Vec3 before = ref;
    ref = Passivity::step_remote(p, s, Vec3(0, 0, -3e-3), force(ref));
    EXPECT_NEAR((ref - before).norm(), 2e-5, 1e-12) << k;
  }
  // Going back out takes energy from the plant: never limited, and it refills nothing here.
  const Vec3 held = ref;
  ref = Passivity::step_remote(p, s, Vec3(0, 0, 1e-3), force(ref));  // the master moves 4 mm up
  // Its own step; the lag left (the reference is 0.6 mm shallower) closes at 2e-5 per tick.
  EXPECT_NEAR(ref.z() - held.z(), 4e-3 - 2e-5, 1e-12);
  for (int k = 0; k < 500; ++k) ref = Passivity::step_remote(p, s, Vec3(0, 0, 1e-3), force(ref));
  EXPECT_NEAR(ref.z(), 1e-3, 1e-12);
  EXPECT_GT(s.e_in, 0.0);
}

TEST(Passivity, OffPassesEverythingThrough) {
  const auto p = params("off");
  Passivity::State s = Passivity::make_state();
  const Vec3 f = Passivity::step_master(p, s, {Vec3(1, 2, 3), Vec3(4, 5, 6), Vec3(7, 8, 9)});
  EXPECT_EQ(f, Vec3(7, 8, 9));
  EXPECT_EQ(s.e_in, 0.0);
  const auto pr = params("off", Passivity::Side::kRemote);
  EXPECT_EQ(Passivity::step_remote(pr, s, Vec3(1, 1, 1), Vec3(3, 3, 3)), Vec3(1, 1, 1));
  Passivity::receive(pr, s, 5.0);
  EXPECT_EQ(s.budget, 0.0);
}

TEST(Passivity, ConfigureRejectsAnUnknownModeAndDefaultsToOff) {
  ParamValues v = ParamValues::defaults(Passivity::param_table());
  EXPECT_EQ(Passivity::configure(v, kRate, Passivity::Side::kMaster).mode, Passivity::Mode::kOff);
  EXPECT_EQ(Passivity::configure(ParamValues{}, kRate, Passivity::Side::kMaster).mode,
            Passivity::Mode::kOff);
  v.set_text("mode", "wave_variables");
  try {
    Passivity::configure(v, kRate, Passivity::Side::kMaster);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("passivity.mode"), std::string::npos) << e.what();
  }
  // Received energies are scaled by 1/kappa on the master and kappa on the remote.
  EXPECT_DOUBLE_EQ(params("tdpa", Passivity::Side::kMaster, 50, 100).receive_scale, 0.01);
  EXPECT_DOUBLE_EQ(params("tdpa", Passivity::Side::kRemote, 50, 100).receive_scale, 100.0);
}

TEST(Passivity, NonFiniteInputsDoNotPoisonTheBooks) {
  const auto p = params("tdpa", Passivity::Side::kRemote);
  Passivity::State s = Passivity::make_state();
  Passivity::step_remote(p, s, Vec3::Zero(), Vec3::Zero());
  Passivity::receive(p, s, std::nan(""));
  EXPECT_EQ(s.budget, 0.0);
  const Vec3 r = Passivity::step_remote(p, s, Vec3(NAN, 0, 0), Vec3::Zero());
  EXPECT_TRUE(r.allFinite());
  const auto pm = params("po_pc");
  Passivity::State m = Passivity::make_state();
  Passivity::step_master(pm, m, {Vec3::Zero(), Vec3::Zero(), Vec3::Zero()});
  Passivity::step_master(pm, m, {Vec3(1e-3, 0, 0), Vec3(NAN, 0, 0), Vec3(1, 0, 0)});
  EXPECT_TRUE(std::isfinite(m.e_in) && std::isfinite(m.e_out));
}

TEST(Passivity, StepsNeverAllocate) {
  const auto pm = params("tdpa");
  const auto pr = params("tdpa", Passivity::Side::kRemote);
  Passivity::State m = Passivity::make_state(), r = Passivity::make_state();
  test::AllocGuard guard;
  for (int k = 0; k < 1000; ++k) {
    Passivity::receive(pm, m, 1e-3 * k);
    Passivity::step_master(pm, m, {Vec3(1e-5 * k, 0, 0), Vec3(1, 0, 0), Vec3(1, 0, 0)});
    Passivity::receive(pr, r, 1e-3 * k);
    Passivity::step_remote(pr, r, Vec3(0, 0, -1e-5 * k), Vec3(0, 0, 1));
  }
  Passivity::realign(r, Vec3::Zero());
  EXPECT_EQ(guard.count(), 0u);
}

}  // namespace
}  // namespace teleop
