// The chalk's failure criteria against their closed forms (sim/chalk.h).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "teleop/sim/chalk.h"

namespace teleop::sim {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Chalk, BreakLoadsFollowBeamTheory) {
  const ChalkParams c;  // d 10 mm, L 10 mm, sigma_f 4 MPa, sigma_c 10 MPa
  EXPECT_NEAR(c.lateral_break_force(), 4e6 * kPi * 1e-6 / (32 * 0.010), 1e-9);  // 39.3 N
  EXPECT_NEAR(c.axial_break_force(), 10e6 * kPi * 1e-4 / 4, 1e-9);              // 785 N
  EXPECT_NEAR(c.impact_break_speed(), 10e6 / std::sqrt(3e9 * 1400.0), 1e-12);   // 4.9 m/s
  // The paper's successful B run peaked at 149 N: along the axis that is far from crushing.
  EXPECT_GT(c.axial_break_force(), 150.0 * 4);
}

TEST(Chalk, LoadSplitsIntoAxialAndLateral) {
  const ChalkParams c;
  const Vec3 axis(1, 0, 0);  // the stick points along +x, into a board whose normal is -x
  // Board pushes back along -x with 100 N, friction 20 N along y.
  const ChalkLoad l = chalk_load(c, Vec3(-100, 20, 0), axis, 0.0);
  EXPECT_NEAR(l.axial_force, 100.0, 1e-12);
  EXPECT_NEAR(l.lateral_force, 20.0, 1e-12);
  EXPECT_NEAR(l.bending, 20.0 / c.lateral_break_force(), 1e-12);
  EXPECT_NEAR(l.crushing, 100.0 / c.axial_break_force(), 1e-12);
  EXPECT_EQ(l.failure(), ChalkFailure::kNone);
  // A pull (adhesion never happens, but a tilted holder could pull) does not crush.
  EXPECT_EQ(chalk_load(c, Vec3(50, 0, 0), axis, 0.0).crushing, 0.0);
}

TEST(Chalk, EachModeBreaksAtItsLimit) {
  const ChalkParams c;
  const Vec3 axis(1, 0, 0);
  const double lat = c.lateral_break_force();
  EXPECT_EQ(chalk_load(c, Vec3(-10, 0.999 * lat, 0), axis, 0).failure(), ChalkFailure::kNone);
  EXPECT_EQ(chalk_load(c, Vec3(-10, 1.001 * lat, 0), axis, 0).failure(), ChalkFailure::kBending);
  const double ax = c.axial_break_force();
  EXPECT_EQ(chalk_load(c, Vec3(-1.001 * ax, 0, 0), axis, 0).failure(), ChalkFailure::kCrushing);
  const double v = c.impact_break_speed();
  EXPECT_EQ(chalk_load(c, Vec3(-1, 0, 0), axis, 0.999 * v).failure(), ChalkFailure::kNone);
  EXPECT_EQ(chalk_load(c, Vec3(-1, 0, 0), axis, 1.001 * v).failure(), ChalkFailure::kImpact);
  EXPECT_STREQ(to_string(ChalkFailure::kBending), "bending");
}

TEST(Chalk, ATiltedBoardLoadsTheStickInBendingWithoutFriction) {
  const ChalkParams c;
  const double tilt = 10.0 * kPi / 180.0;
  const Vec3 axis(1, 0, 0);
  const Vec3 normal_force = 100.0 * Vec3(-std::cos(tilt), std::sin(tilt), 0);
  const ChalkLoad l = chalk_load(c, normal_force, axis, 0.0);
  EXPECT_NEAR(l.lateral_force, 100.0 * std::sin(tilt), 1e-9);  // 17.4 N
}

}  // namespace
}  // namespace teleop::sim
