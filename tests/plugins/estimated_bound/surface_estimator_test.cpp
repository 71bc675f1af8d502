// SurfaceEstimator: forgetting least squares converges to a known stiffness, rest position and
// tilt; tracks a moving surface; reports its confidence; rejects broken parameters.
#include "teleop/estimated_bound/surface_estimator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace teleop::estimated_bound {
namespace {

SurfaceEstimator::Params defaults() { return {}; }

// Presses in and out around the surface at (u, w), with sensor noise.
void press(SurfaceEstimator& est, double k, double s0, double u, double w, int n, std::mt19937& rng,
           double slope_u = 0.0, double u_speed = 0.0, int phase = 0) {
  std::normal_distribution<double> noise(0.0, 0.05);
  for (int i = 0; i < n; ++i) {
    const double ui = u + u_speed * i * 1e-3;
    const double rest = s0 + slope_u * ui;
    const double depth =
        0.4e-3 + 0.3e-3 * std::sin(2.0 * M_PI * 2.0 * (i + phase) * 1e-3);  // 0.1-0.7 mm
    est.update({rest + depth, ui, w, k * depth + noise(rng)});
  }
}

TEST(SurfaceEstimator, NoSurfaceBeforeTheFirstContact) {
  SurfaceEstimator est(defaults());
  est.update({0.01, 0.0, 0.0, 0.5});  // below estimator.contact_force: not a contact sample
  const auto e = est.at(0.0, 0.0);
  EXPECT_FALSE(e.has_surface);
  EXPECT_EQ(e.confidence, 0.0);
  EXPECT_EQ(est.samples(), 0);
}

TEST(SurfaceEstimator, ConvergesToAKnownStiffnessAndRestPosition) {
  for (double k : {2e4 / 3.0, 2e4, 6e4}) {  // the prior, 3x softer, 3x stiffer
    SurfaceEstimator est(defaults());
    std::mt19937 rng(7);
    const double s0 = 0.5721;
    press(est, k, s0, 0.1, 0.4, 1000, rng);
    const auto e = est.at(0.1, 0.4);
    ASSERT_TRUE(e.has_surface);
    EXPECT_NEAR(e.stiffness, k, 0.03 * k) << "k = " << k;
    EXPECT_NEAR(e.rest, s0, 20e-6) << "k = " << k;
    EXPECT_GT(e.confidence, 0.9);
    EXPECT_LT(e.rest_std, 50e-6);
  }
}

TEST(SurfaceEstimator, ConfidenceGrowsWithTheSamples) {
  SurfaceEstimator est(defaults());
  std::mt19937 rng(3);
  press(est, 2e4, 0.0, 0.0, 0.0, 1, rng);
  const double first = est.at(0.0, 0.0).confidence;
  press(est, 2e4, 0.0, 0.0, 0.0, 300, rng);
  const double later = est.at(0.0, 0.0).confidence;
  EXPECT_LT(first, 0.9);  // one sample: the rest is f / k behind, k known to +-100 %
  EXPECT_GT(later, first);
  EXPECT_GT(later, 0.9);
}

TEST(SurfaceEstimator, EstimatesTheTiltOfASurfaceItSlidesOn) {
  SurfaceEstimator est(defaults());
  std::mt19937 rng(11);
  const double slope = std::tan(10.0 * M_PI / 180.0);
  press(est, 2e4, 0.2, 0.0, 0.0, 1500, rng, slope, 0.05);  // 75 mm along u at 50 mm/s
  const double u_next = 0.08;                              // 5 mm beyond the last sample
  const auto e = est.at(u_next, 0.0);
  EXPECT_NEAR(e.rest, 0.2 + slope * u_next, 0.1e-3);
}

TEST(SurfaceEstimator, ForgettingTracksASurfaceThatMoves) {
  SurfaceEstimator est(defaults());
  std::mt19937 rng(5);
  press(est, 2e4, 0.0, 0.0, 0.0, 1000, rng);
  for (int i = 0; i < 2000; ++i)
    press(est, 2e4, 1e-6 * i, 0.0, 0.0, 1, rng, 0.0, 0.0, i);  // 1 mm/s away
  press(est, 2e4, 2e-3, 0.0, 0.0, 3000, rng);                  // then still: six memory lengths
  EXPECT_NEAR(est.at(0.0, 0.0).rest, 2e-3, 0.1e-3);
}

TEST(SurfaceEstimator, ResetForgetsTheSurface) {
  SurfaceEstimator est(defaults());
  std::mt19937 rng(5);
  press(est, 2e4, 0.0, 0.0, 0.0, 100, rng);
  est.reset();
  EXPECT_FALSE(est.at(0.0, 0.0).has_surface);
}

TEST(SurfaceEstimator, NonFiniteSamplesAreIgnored) {
  SurfaceEstimator est(defaults());
  std::mt19937 rng(5);
  press(est, 2e4, 0.0, 0.0, 0.0, 500, rng);
  const auto before = est.at(0.0, 0.0);
  est.update({NAN, 0.0, 0.0, 5.0});
  est.update({0.0, 0.0, 0.0, INFINITY});
  const auto after = est.at(0.0, 0.0);
  EXPECT_EQ(before.rest, after.rest);
  EXPECT_EQ(before.stiffness, after.stiffness);
}

TEST(SurfaceEstimator, BrokenParametersNameTheKey) {
  auto expect_key = [](SurfaceEstimator::Params p, const char* key) {
    try {
      SurfaceEstimator est(p);
      ADD_FAILURE() << "accepted " << key;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  SurfaceEstimator::Params p = defaults();
  p.forgetting = 0.0;
  expect_key(p, "estimator.forgetting");
  p = defaults();
  p.stiffness_min = 3e5;
  expect_key(p, "estimator.stiffness_min");
  p = defaults();
  p.stiffness_prior = 1e6;
  expect_key(p, "estimator.stiffness_prior");
  p = defaults();
  p.noise_std = 0.0;
  expect_key(p, "estimator.noise_std");
}

}  // namespace
}  // namespace teleop::estimated_bound
