// PredictiveBound: the held-reference prediction against analytic second-order solutions, and
// the governor on an analytic approach (the plant is the governor's own linear model): the force
// never overshoots the bound, while the ungoverned reference does.
#include "teleop/estimated_bound/predictive_bound.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

namespace teleop::estimated_bound {
namespace {

PredictiveBound::Params ideal_servo() {
  PredictiveBound::Params p;
  p.tracking.bandwidth_hz = 0.0;
  return p;
}

PredictiveBound::Surface known(double k, double s0) { return {true, k, s0, 0.0, 1.0}; }

// The plant of the prediction: admittance + tracking + surface, one tick (semi-implicit Euler).
struct Plant {
  const PredictiveBound& gov;
  double k, s0;
  PredictiveBound::State st{};
  double force() const { return k * std::max(0.0, st.tip.x - s0); }
  void step(double s_d) {
    const auto& p = gov.params();
    const double f = force();
    st.e_rate += p.dt * (f - p.damping * st.e_rate - p.stiffness * st.e) / p.mass;
    st.e += p.dt * st.e_rate;
    gov.tracking().advance(s_d - st.e, f, st.tip);
    st.force = st.anchor_force = force();  // what the sensor reads for the next tick
  }
};

// The operator's reference moves from 5 mm in front of the surface into it at `speed` (m/s), up
// to 40 mm, for 3 s at 1 kHz through `gov`, which is told `surface` every tick; the plant
// follows. Returns the peak contact force; `check` sees every decision.
double press(PredictiveBound& gov, Plant& plant, double speed,
             const PredictiveBound::Surface& surface,
             const std::function<void(const PredictiveBound::Outputs&)>& check = nullptr) {
  plant.st.tip = TrackingModel::at_rest(-5e-3);
  gov.reset(-5e-3);
  double peak = 0.0;
  for (int i = 0; i < 3000; ++i) {
    PredictiveBound::Outputs out;
    const double s_h = std::min(-5e-3 + speed * i * 1e-3, 0.04);
    gov.step(s_h, surface, plant.st, out);
    if (check) check(out);
    plant.step(out.s_d);
    peak = std::max(peak, plant.force());
  }
  return peak;
}

PredictiveBound::State at(double e, double x, double f) {
  PredictiveBound::State st;
  st.e = e;
  st.tip = TrackingModel::at_rest(x);
  st.force = st.anchor_force = f;
  return st;
}

TEST(PredictiveBound, AtEquilibriumThePredictionIsTheForce) {
  for (double bw : {0.0, 30.0}) {
    for (double c : {0.0, 1e-5}) {
      if (bw == 0.0 && c > 0.0) continue;  // an ideal servo has no compliance
      PredictiveBound::Params p;
      p.tracking.bandwidth_hz = bw;
      p.tracking.compliance = c;
      const PredictiveBound gov(p);
      const double k = 2e4, kp = p.stiffness, f = 10.0;
      const double e = f / kp;
      const double x = f / k;        // s0 = 0
      const double s_c = x + c * f;  // the tip is c f behind the command
      PredictiveBound::State st = at(e, x, f);
      st.tip.s_c = s_c;
      EXPECT_NEAR(gov.predict_peak(s_c + e, st, k, 0.0, 1e9), f, 1e-6 * f)
          << "servo " << bw << " compliance " << c;
    }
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
  const PredictiveBound::State st = at(e_star + d, s_d - e_star - d, 0.0);
  EXPECT_NEAR(gov.predict_peak(s_d, st, k, 0.0, 1e9), expected, 0.03 * expected);
}

// The operator drives the reference into the surface at `speed` from 5 mm in front of it to
// 40 mm beyond; returns the plant's peak force, governed or not.
double approach_peak(bool governed, double servo_hz, double k, double speed, double* end_force) {
  PredictiveBound::Params p;
  p.tracking.bandwidth_hz = servo_hz;
  p.tracking.compliance = servo_hz > 0.0 ? 9.5e-6 : 0.0;
  PredictiveBound gov(p);
  const double s0 = 0.0;
  Plant plant{gov, k, s0};
  plant.st.tip = TrackingModel::at_rest(-5e-3);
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
  for (double servo : {0.0, 30.0}) {  // ideal tracking; the Simbody arm's servo and compliance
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
  const PredictiveBound::State st = at(0.0, -0.010, 0.0);  // 10 mm in front of the surface
  gov.reset(st.tip.x);
  PredictiveBound::Outputs out;
  gov.step(0.0, known(2e4, 0.0), st, out);
  EXPECT_NEAR(out.s_d - st.tip.x, (p.approach_speed + 0.010 / p.approach_time) * p.dt, 1e-9);
}

TEST(PredictiveBound, AnUnconfidentWrongEstimateDoesNotBreakTheBound) {
  // The estimate puts the surface 2 mm deeper than it is, with a low confidence. Out of contact
  // the reference then arrives faster than it should; in contact the fallback anchors the
  // prediction on the measured force with the stiffest plausible surface.
  for (double servo : {0.0, 30.0}) {
    PredictiveBound::Params p;
    p.tracking.bandwidth_hz = servo;  // ideal, and the Simbody arm's servo and compliance
    p.tracking.compliance = servo > 0.0 ? 9.5e-6 : 0.0;
    const double confidence = 0.1;
    PredictiveBound gov(p);
    Plant plant{gov, 2e4, 0.0};
    const double peak = press(gov, plant, 0.1, {true, 2e4, 2e-3, 0.0, confidence},
                              [&](const PredictiveBound::Outputs& out) {
                                EXPECT_EQ(out.fallback, confidence < p.confidence);
                              });
    EXPECT_LE(peak, 12.0) << "servo " << servo;
    EXPECT_GT(plant.force(), 6.0) << "conservative, but still pressing; servo " << servo;
  }
}

TEST(PredictiveBound, AConfidentEstimateTooFarIsCorrectedByTheMeasuredForce) {
  // A confident estimate puts the surface 1 mm deeper than it is (20 N short at 2e4 N/m): the
  // prediction alone lets the operator drive the force past the bound; anchored on the measured
  // force from anchor_force on, the bound holds.
  auto peak_with = [](double anchor_force) {
    PredictiveBound::Params p;
    p.anchor_force = anchor_force;
    PredictiveBound gov(p);
    Plant plant{gov, 2e4, 0.0};
    return press(gov, plant, 0.05, known(2e4, 1e-3));
  };
  EXPECT_LE(peak_with(5.0), 12.0);
  EXPECT_GT(peak_with(1e4), 15.0) << "without the anchor the wrong estimate breaks the bound";
}

TEST(PredictiveBound, BacksOffWhenTheSurfaceTurnsOutCloser) {
  PredictiveBound::Params p;
  p.tracking.bandwidth_hz = 0.0;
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
  p.tracking.bandwidth_hz = 500.0;
  EXPECT_THROW(PredictiveBound gov(p), ConfigError);
  p = {};
  p.anchor_time = 0.0;
  EXPECT_THROW(PredictiveBound gov(p), ConfigError);
}

}  // namespace
}  // namespace teleop::estimated_bound
