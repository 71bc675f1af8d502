#include "teleop/core/orientation_filter.h"

#include <gtest/gtest.h>

#include <random>

#include "alloc_guard.h"

namespace teleop {
namespace {

TremorFilter::Params params(int n) {
  TremorFilter::Params p;
  p.window = n;
  return p;
}

// Brute force: the Markley average maximises sum_i (q . q_i)^2 over unit quaternions.
double cost(const Quat& q, const std::vector<Quat>& qs) {
  double c = 0;
  for (const auto& x : qs) c += std::pow(q.coeffs().dot(x.coeffs()), 2);
  return c;
}

Quat random_near(std::mt19937& rng, const Quat& centre, double spread) {
  std::normal_distribution<double> g(0.0, spread);
  const Vec3 w(g(rng), g(rng), g(rng));
  return (centre *
          Quat(Eigen::AngleAxisd(w.norm(), w.norm() > 0 ? Vec3(w.normalized()) : Vec3::UnitX())))
      .normalized();
}

TEST(OrientationFilter, MarkleyAverageIsTheBruteForceOptimum) {
  std::mt19937 rng(5);
  const Quat centre(Eigen::AngleAxisd(1.0, Vec3(1, 2, 3).normalized()));
  std::vector<Quat> qs;
  for (int i = 0; i < 30; ++i) {
    Quat q = random_near(rng, centre, 0.3);
    if (i % 3 == 0) q.coeffs() *= -1;  // q and -q are the same rotation
    qs.push_back(q);
  }
  const Quat avg = markley_average(qs);
  const double best = cost(avg, qs);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 20000; ++trial) {  // random search never beats it
    Quat q(u(rng), u(rng), u(rng), u(rng));
    q.normalize();
    EXPECT_LE(cost(q, qs), best + 1e-12);
  }
  for (double eps : {1e-3, -1e-3}) {  // and it is a local maximum along each axis
    for (int k = 0; k < 3; ++k) {
      Vec3 axis = Vec3::Zero();
      axis[k] = 1;
      const Quat q = (avg * Quat(Eigen::AngleAxisd(eps, axis))).normalized();
      EXPECT_LT(cost(q, qs), best);
    }
  }
}

TEST(OrientationFilter, RunningFilterEqualsTheWindowAverage) {
  const auto p = params(10);
  auto s = OrientationFilter::make_state(p);
  std::mt19937 rng(11);
  std::vector<Quat> all;
  Quat centre = Quat::Identity();
  for (int i = 0; i < 300; ++i) {
    centre = (centre * Quat(Eigen::AngleAxisd(0.01, Vec3::UnitZ()))).normalized();
    Quat q = random_near(rng, centre, 0.02);
    if (i % 7 == 0) q.coeffs() *= -1;
    all.push_back(q);
    const Quat got = OrientationFilter::step(p, s, q);
    std::vector<Quat> win(all.end() - std::min<long>(static_cast<long>(all.size()), 10), all.end());
    const Quat ref = markley_average(win);
    EXPECT_LT(got.angularDistance(ref), 1e-7) << "tick " << i;
  }
}

TEST(OrientationFilter, OutputIsSignConsistent) {
  const auto p = params(5);
  auto s = OrientationFilter::make_state(p);
  Quat prev = OrientationFilter::step(p, s, Quat::Identity());
  for (int i = 1; i < 500; ++i) {
    Quat q(Eigen::AngleAxisd(0.02 * i, Vec3::UnitY()));
    if (i % 2) q.coeffs() *= -1;  // input sign flips every tick
    const Quat got = OrientationFilter::step(p, s, q);
    EXPECT_GT(got.coeffs().dot(prev.coeffs()), 0.0) << "flipped at tick " << i;
    prev = got;
  }
}

TEST(OrientationFilter, HandlesAHalfTurnWithinTheWindow) {
  const auto p = params(4);
  auto s = OrientationFilter::make_state(p);
  for (int i = 0; i < 4; ++i) OrientationFilter::step(p, s, Quat::Identity());
  const Quat flipped(Eigen::AngleAxisd(M_PI, Vec3::UnitX()));
  Quat got;
  for (int i = 0; i < 4; ++i) got = OrientationFilter::step(p, s, flipped);
  EXPECT_LT(got.angularDistance(flipped), 1e-9);
}

TEST(OrientationFilter, StepDoesNotAllocate) {
  const auto p = params(50);
  auto s = OrientationFilter::make_state(p);
  test::AllocGuard guard;
  for (int i = 0; i < 1000; ++i)
    OrientationFilter::step(p, s, Quat(Eigen::AngleAxisd(0.001 * i, Vec3::UnitZ())));
  EXPECT_EQ(guard.count(), 0u);
}

}  // namespace
}  // namespace teleop
