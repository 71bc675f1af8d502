// PredictiveBound: the held-reference prediction against analytic second-order solutions, and
// the governor on an analytic approach (the plant is the governor's own linear model): the force
// never overshoots the bound, while the ungoverned reference does.
#include "teleop/estimated_bound/predictive_bound.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace teleop::estimated_bound {
namespace {

PredictiveBound::Params ideal_servo() {
  PredictiveBound::Params p;
  p.servo_bandwidth_hz = 0.0;
  return p;
}

PredictiveBound::Surface known(double k, double s0) { return {true, k, s0, 0.0, 1.0}; }

// The plant of the prediction: admittance + servo + surface, one tick (semi-implicit Euler).
struct Plant {
  const PredictiveBound& gov;
  double k, s0;
  PredictiveBound::State st{};
  double force() const { return k * std::max(0.0, st.x - s0); }
  void step(double s_d) {
    const auto& p = gov.params();
    st.e_rate += p.dt * (force() - p.damping * st.e_rate - p.stiffness * st.e) / p.mass;
    st.e += p.dt * st.e_rate;
    gov.advance_servo(s_d - st.e, st);
    st.force = force();  // what the sensor reads for the next tick
  }
};

TEST(PredictiveBound, AtEquilibriumThePredictionIsTheForce) {
  for (double bw : {0.0, 30.0}) {
    PredictiveBound::Params p;
    p.servo_bandwidth_hz = bw;
    const PredictiveBound gov(p);
    const double k = 2e4, kp = p.stiffness, f = 10.0;
    const double e = f / kp;
    const double x = f / k;  // s0 = 0
    const PredictiveBound::State st{e, 0.0, x, 0.0, f};
    EXPECT_NEAR(gov.predict_peak(x + e, st, k, 0.0, 1e9), f, 1e-6 * f) << "servo " << bw;
  }
}

TEST(PredictiveBound, PredictsTheAnalyticOvershootOfTheContactMode) {
  // In contact with an ideal servo: M e'' + K_D e' + (K_P + k) e = k (s_d - s0), f = k (s_d - s0
  // - e). Released from e = e* + d at rest, e undershoots to e* - d exp(-zeta pi / sqrt(1 -
  // zeta^2)), so the force peaks at f* + k d exp(...).
  const PredictiveBound gov(ideal_servo());
  const auto& p = gov.params();
  const double k = 2e4;
  const double keq = p.stiffness * k / (p.stiffness + k);
  const double f_star = 8.0;
  const double s_d = f_star / keq;  // s0 = 0
  const double e_star = f_star / p.stiffness;
  const double d = 4.0 / k;  // starts 4 N below f*
  const double zeta = p.damping / (2.0 * std::sqrt(p.mass * (p.stiffness + k)));
  const double expected = f_star + k * d * std::exp(-zeta * M_PI / std::sqrt(1 - zeta * zeta));
  const PredictiveBound::State st{e_star + d, 0.0, s_d - e_star - d, 0.0};
  EXPECT_NEAR(gov.predict_peak(s_d, st, k, 0.0, 1e9), expected, 0.03 * expected);
}

// The operator drives the reference into the surface at `speed` from 5 mm in front of it to
// 40 mm beyond; returns the plant's peak force, governed or not.
double approach_peak(bool governed, double servo_hz, double k, double speed, double* end_force) {
  PredictiveBound::Params p;
  p.servo_bandwidth_hz = servo_hz;
  PredictiveBound gov(p);
  const double s0 = 0.0;
  Plant plant{gov, k, s0};
  plant.st.x = -5e-3;
  gov.reset(-5e-3);
  double peak = 0.0;
  for (int i = 0; i < 3000; ++i) {
    const double s_h = std::min(-5e-3 + speed * i * 1e-3, 40e-3);
    double s_d = s_h;
    if (governed) {
      PredictiveBound::Outputs out;
      gov.step(s_h, known(k, s0), plant.st, out);
      s_d = out.s_d;
    }
    plant.step(s_d);
    peak = std::max(peak, plant.force());
  }
  if (end_force) *end_force = plant.force();
  return peak;
}

TEST(PredictiveBound, TheFirstImpactNeverOvershootsTheBound) {
  for (double servo : {0.0}) {  // ideal tracking: the 30 Hz servo model ignores the contact
                                // force on the arm and can oscillate on its own (header)
    for (double k : {2e4 / 3.0, 2e4, 6e4}) {
      for (double speed : {0.02, 0.06, 0.2}) {
        double end = 0.0;
        const double peak = approach_peak(true, servo, k, speed, &end);
        EXPECT_LE(peak, 12.0) << "servo " << servo << " k " << k << " speed " << speed;
        EXPECT_GT(end, 12.0 - 1.0 - 0.5) << "the bound is used, not only kept";
        EXPECT_GT(approach_peak(false, servo, k, speed, nullptr), 30.0);  // ungoverned
      }
    }
  }
}

TEST(PredictiveBound, BeforeAnyContactTheApproachSpeedIsCapped) {
  PredictiveBound::Params p;
  PredictiveBound gov(p);
  gov.reset(0.0);
  PredictiveBound::Outputs out;
  gov.step(0.01, {}, {}, out);  // the operator jumped 10 mm: no surface known yet
  EXPECT_NEAR(out.s_d, p.unknown_speed * p.dt, 1e-12);
  EXPECT_TRUE(out.fallback);
  EXPECT_FALSE(out.force_limited);
}

TEST(PredictiveBound, NearTheEstimatedSurfaceTheReferenceSlowsDown) {
  PredictiveBound::Params p;
  PredictiveBound gov(p);
  PredictiveBound::State st{};
  st.x = -0.010;  // 10 mm in front of the surface
  gov.reset(st.x);
  PredictiveBound::Outputs out;
  gov.step(0.0, known(2e4, 0.0), st, out);
  EXPECT_NEAR(out.s_d - st.x, (p.approach_speed + 0.010 / p.approach_time) * p.dt, 1e-9);
}

TEST(PredictiveBound, AnUnconfidentWrongEstimateDoesNotBreakTheBound) {
  // The estimate puts the surface 2 mm deeper than it is, with a low confidence. Out of contact
  // the reference then arrives faster than it should; in contact the fallback anchors the
  // prediction on the measured force with the stiffest plausible surface.
  PredictiveBound::Params p;
  for (double confidence : {0.1}) {
    PredictiveBound gov(p);
    Plant plant{gov, 2e4, 0.0};
    plant.st.x = -5e-3;
    gov.reset(-5e-3);
    double peak = 0.0;
    for (int i = 0; i < 3000; ++i) {
      PredictiveBound::Outputs out;
      const double s_h = std::min(-5e-3 + 0.1 * i * 1e-3, 0.04);
      gov.step(s_h, {true, 2e4, 2e-3, 0.0, confidence}, plant.st, out);
      EXPECT_EQ(out.fallback, confidence < p.confidence);
      plant.step(out.s_d);
      peak = std::max(peak, plant.force());
    }
    EXPECT_LE(peak, 12.0) << "confidence " << confidence;
    EXPECT_GT(plant.force(), 6.0) << "conservative, but still pressing";
  }
}

TEST(PredictiveBound, BacksOffWhenTheSurfaceTurnsOutCloser) {
  PredictiveBound::Params p;
  p.servo_bandwidth_hz = 0.0;
  PredictiveBound gov(p);
  Plant plant{gov, 2e4, 0.0};
  gov.reset(0.0);
  PredictiveBound::Outputs out;
  for (int i = 0; i < 2000; ++i) {
    gov.step(0.04, known(2e4, 0.0), plant.st, out);
    plant.step(out.s_d);
  }
  const double held = out.s_d;
  gov.step(0.04, known(2e4, -2e-3), plant.st, out);  // the estimate moves 2 mm closer
  EXPECT_LT(out.s_d, held);
  EXPECT_GE(out.s_d, held - p.retract_speed * p.dt - 1e-12);
  EXPECT_TRUE(out.force_limited);
}

TEST(PredictiveBound, BrokenParametersNameTheKey) {
  PredictiveBound::Params p;
  p.margin = 20.0;
  EXPECT_THROW(
      {
        try {
          PredictiveBound gov(p);
        } catch (const ConfigError& e) {
          EXPECT_NE(std::string(e.what()).find("bound.margin"), std::string::npos);
          throw;
        }
      },
      ConfigError);
  p = {};
  p.servo_bandwidth_hz = 500.0;
  EXPECT_THROW(PredictiveBound gov(p), ConfigError);
}

}  // namespace
}  // namespace teleop::estimated_bound
