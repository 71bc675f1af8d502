// AdmittanceFilter: exact ZOH step response against the closed-form second-order solution.
#include "teleop/admittance/admittance_filter.h"

#include <gtest/gtest.h>

#include <cmath>

namespace teleop::admittance {
namespace {

// Closed-form response of M e'' + D e' + K e = u, e(0) = e'(0) = 0, to a constant u.
struct Analytic {
  double m, d, k, u;
  void at(double t, double& e, double& de) const {
    const double ess = u / k;
    const double wn = std::sqrt(k / m);
    const double zeta = d / (2.0 * std::sqrt(k * m));
    if (zeta < 1.0) {
      const double wd = wn * std::sqrt(1.0 - zeta * zeta);
      const double s = zeta * wn;
      const double env = std::exp(-s * t);
      e = ess * (1.0 - env * (std::cos(wd * t) + s / wd * std::sin(wd * t)));
      de = ess * env * (wn * wn / wd) * std::sin(wd * t);
    } else {
      const double r = wn * std::sqrt(zeta * zeta - 1.0);
      const double r1 = -zeta * wn + r, r2 = -zeta * wn - r;
      e = ess * (1.0 + (r2 * std::exp(r1 * t) - r1 * std::exp(r2 * t)) / (r1 - r2));
      de = ess * r1 * r2 * (std::exp(r1 * t) - std::exp(r2 * t)) / (r1 - r2);
    }
  }
};

void expect_matches(double m, double d, double k, double dt, int steps) {
  AdmittanceFilter::Params p;
  p.mass = Vec3::Constant(m);
  p.damping = Vec3::Constant(d);
  p.stiffness = Vec3::Constant(k);
  p.dt = dt;
  AdmittanceFilter filter(p);
  const Vec3 force(3.0, -7.5, 12.0);
  double peak_rate = 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    Analytic a{m, d, k, force[axis]};
    for (int i = 1; i <= steps; ++i) {
      double e, de;
      a.at(i * dt, e, de);
      peak_rate = std::max(peak_rate, std::abs(de));
    }
  }
  AdmittanceFilter::Outputs out;
  for (int i = 1; i <= steps; ++i) {
    filter.step({force}, out);  // output after step i is the state at t = i dt
    for (int axis = 0; axis < 3; ++axis) {
      Analytic a{m, d, k, force[axis]};
      double e, de;
      a.at(i * dt, e, de);
      const double ess = std::abs(force[axis] / k);
      // Relative to the value itself once it is away from zero; near t = 0 relative to e_ss.
      const double scale_e = std::max(std::abs(e), 1e-3 * ess);
      ASSERT_LT(std::abs(out.error[axis] - e), 1e-9 * scale_e) << "axis " << axis << " tick " << i;
      ASSERT_LT(std::abs(out.error_rate[axis] - de),
                1e-9 * std::max(std::abs(de), 1e-3 * peak_rate))
          << "axis " << axis << " tick " << i;
    }
  }
}

TEST(AdmittanceFilter, UnderdampedStepMatchesClosedForm) {
  expect_matches(2.0, 10.0, 500.0, 1e-3, 5000);
}
TEST(AdmittanceFilter, OverdampedStepMatchesClosedForm) {
  expect_matches(2.0, 200.0, 500.0, 1e-3, 5000);
}
TEST(AdmittanceFilter, CoarseRateIsStillExact) {
  expect_matches(1.5, 15.0, 800.0, 1.0 / 60.0, 400);
}
TEST(AdmittanceFilter, DefaultsAreSlightlyOverdamped) {
  expect_matches(2.0, 70.0, 500.0, 1e-3, 4000);
}

TEST(AdmittanceFilter, SteadyStateIsForceOverStiffnessAndResetClears) {
  AdmittanceFilter::Params p;
  p.desired_force = Vec3(1.0, 0.0, 0.0);
  AdmittanceFilter filter(p);
  AdmittanceFilter::Outputs out;
  for (int i = 0; i < 20000; ++i) filter.step({Vec3(5.0, 2.0, -4.0)}, out);
  EXPECT_NEAR(out.error.x(), 4.0 / 500.0, 1e-12);  // (f_e - f_d) / K_P
  EXPECT_NEAR(out.error.y(), 2.0 / 500.0, 1e-12);
  EXPECT_NEAR(out.error.z(), -4.0 / 500.0, 1e-12);
  EXPECT_NEAR(out.error_rate.norm(), 0.0, 1e-12);
  filter.reset();
  filter.step({p.desired_force}, out);  // u = f_e - f_d = 0 from a zero state stays zero
  EXPECT_EQ(out.error, Vec3::Zero());
  EXPECT_EQ(out.error_rate, Vec3::Zero());
}

}  // namespace
}  // namespace teleop::admittance
