// TrackingModel: the arm's servo along the tool axis against analytic solutions (ideal
// tracking, the steady state under a force, the critically damped step response with velocity
// feed-forward, a ramp without lag), and broken parameters.
#include "teleop/estimated_bound/tracking_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace teleop::estimated_bound {
namespace {

TrackingModel::Params servo(double hz, double compliance, double dt = 1e-3) {
  TrackingModel::Params p;
  p.bandwidth_hz = hz;
  p.damping_ratio = 1.0;
  p.compliance = compliance;
  p.dt = dt;
  return p;
}

TEST(TrackingModel, BandwidthZeroIsIdealTracking) {
  const TrackingModel m(servo(0.0, 0.0));
  TrackingModel::State st = TrackingModel::at_rest(0.0);
  for (int i = 1; i <= 100; ++i) {
    const double s_c = 1e-3 * std::sin(0.1 * i);
    m.advance(s_c, 10.0, st);
    EXPECT_EQ(st.x, s_c);
  }
}

TEST(TrackingModel, AForceHoldsTheTipBehindTheCommandByItsCompliance) {
  // At rest under a constant force, x'' = 0 = w^2 (s_c - x - c f): x = s_c - c f.
  const double c = 9.5e-6;
  const TrackingModel m(servo(30.0, c));
  TrackingModel::State st = TrackingModel::at_rest(0.01);
  for (int i = 0; i < 1000; ++i) m.advance(0.01, 12.0, st);
  EXPECT_NEAR(st.x, 0.01 - c * 12.0, 1e-9);
  EXPECT_NEAR(st.x, m.steady_state(0.01, 12.0), 1e-9);
  EXPECT_NEAR(st.x_rate, 0.0, 1e-9);
  EXPECT_EQ(m.steady_state(0.01, -5.0), 0.01) << "a pulling reading is no contact force";
}

TEST(TrackingModel, StepResponseIsTheCriticallyDampedServosWithFeedForward) {
  // X / S_c = (2 w s + w^2) / (s + w)^2: a unit step gives x(t) = 1 - (1 - w t) e^(-w t), which
  // overshoots to 1 + e^(-2) at t = 2 / w.
  const double hz = 30.0, dt = 1e-5, w = 2.0 * M_PI * hz;
  const TrackingModel m(servo(hz, 0.0, dt));
  TrackingModel::State st = TrackingModel::at_rest(0.0);
  double peak = 0.0;
  for (int i = 1; i <= 10000; ++i) {
    m.advance(1.0, 0.0, st);
    const double t = i * dt;
    EXPECT_NEAR(st.x, 1.0 - (1.0 - w * t) * std::exp(-w * t), 5e-3) << "t " << t;
    peak = std::max(peak, st.x);
  }
  EXPECT_NEAR(peak, 1.0 + std::exp(-2.0), 2e-3);
}

TEST(TrackingModel, ARampIsTrackedWithoutLagAndAForceAddsItsDeflection) {
  // E / S_c = s^2 / (s + w)^2: on a ramp the error v t e^(-w t) vanishes. Semi-implicit Euler
  // settles at x_(n-1) = s_c,n - c f, so the discrete tip leads by one tick's travel v dt.
  const double v = 0.05, dt = 1e-3, c = 1e-5;
  for (double f : {0.0, 8.0}) {
    const TrackingModel m(servo(30.0, c, dt));
    TrackingModel::State st = TrackingModel::at_rest(0.0);
    double s_c = 0.0;
    for (int i = 1; i <= 500; ++i) {
      s_c = v * i * dt;
      m.advance(s_c, f, st);
    }
    EXPECT_NEAR(s_c - st.x, c * f - v * dt, 1e-8) << "force " << f;
    EXPECT_NEAR(st.x_rate, v, 1e-8);
  }
}

TEST(TrackingModel, BrokenParametersNameTheKey) {
  auto message = [](const TrackingModel::Params& p) {
    try {
      TrackingModel m(p);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message(servo(0.0, 1e-5)).find("tracking.compliance"), std::string::npos);
  EXPECT_NE(message(servo(30.0, -1e-5)).find("tracking.compliance"), std::string::npos);
  EXPECT_NE(message(servo(400.0, 0.0)).find("tracking.bandwidth"), std::string::npos);
  TrackingModel::Params p = servo(30.0, 0.0);
  p.damping_ratio = 0.0;
  EXPECT_NE(message(p).find("tracking.damping_ratio"), std::string::npos);
}

TEST(TrackingModel, TheTableDeclaresItsKeysWithUnits) {
  const ParamTable t = TrackingModel::param_table();
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0].name, "tracking.bandwidth");
  EXPECT_EQ(t[0].unit, "Hz");
  EXPECT_EQ(t[2].name, "tracking.compliance");
  EXPECT_EQ(t[2].unit, "m/N");
}

}  // namespace
}  // namespace teleop::estimated_bound
