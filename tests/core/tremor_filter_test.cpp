#include "teleop/core/tremor_filter.h"

#include <gtest/gtest.h>

#include <deque>
#include <random>

#include "alloc_guard.h"

namespace teleop {
namespace {

TremorFilter::Params params(int n) {
  ParamValues v = ParamValues::defaults(TremorFilter::param_table());
  v.set_scalar("window", n);
  v.set("window", ParamValue{ParamType::kInt, {static_cast<double>(n)}, ""});
  return TremorFilter::configure(v);
}

TEST(TremorFilter, MatchesANaiveWindowIncludingRampUp) {
  const auto p = params(7);
  auto s = TremorFilter::make_state(p);
  std::deque<Vec3> window;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  for (int i = 0; i < 200; ++i) {
    const Vec3 x(u(rng), u(rng), u(rng));
    window.push_back(x);
    if (window.size() > 7) window.pop_front();
    Vec3 naive = Vec3::Zero();
    for (const auto& w : window) naive += w;
    naive /= static_cast<double>(window.size());
    const Vec3 got = TremorFilter::step(p, s, x);
    EXPECT_LT((got - naive).norm(), 1e-12) << "tick " << i;
    EXPECT_EQ(s.count, std::min(i + 1, 7));
  }
}

TEST(TremorFilter, ResetEmptiesTheWindow) {
  const auto p = params(4);
  auto s = TremorFilter::make_state(p);
  for (int i = 0; i < 10; ++i) TremorFilter::step(p, s, Vec3::Ones());
  TremorFilter::reset(s);
  EXPECT_TRUE(TremorFilter::step(p, s, Vec3(2, 2, 2)).isApprox(Vec3(2, 2, 2)));
}

// 10^7 ticks (2.8 h at 1 kHz) of metre-scale motion: the running sum must not drift.
TEST(TremorFilter, RunningSumDoesNotDriftOverHours) {
  const int n = 50;
  const auto p = params(n);
  auto s = TremorFilter::make_state(p);
  std::vector<Vec3> hist(n, Vec3::Zero());
  double worst = 0.0;
  for (long i = 0; i < 10'000'000; ++i) {
    const double t = i * 1e-3;
    const Vec3 x(0.5 * std::sin(0.7 * t) + 0.3, 0.2 * std::cos(1.3 * t) - 1.1,
                 0.05 * std::sin(9 * t));
    hist[static_cast<size_t>(i % n)] = x;
    const Vec3 got = TremorFilter::step(p, s, x);
    if (i % 99991 == 0 || i > 10'000'000 - 5) {  // compare with an exact window sum now and then
      const long m = std::min<long>(i + 1, n);
      long double sx = 0, sy = 0, sz = 0;
      for (long k = 0; k < m; ++k) {
        const Vec3& h = hist[static_cast<size_t>((i - k) % n)];
        sx += h.x();
        sy += h.y();
        sz += h.z();
      }
      const Vec3 exact(static_cast<double>(sx / m), static_cast<double>(sy / m),
                       static_cast<double>(sz / m));
      worst = std::max(worst, (got - exact).cwiseAbs().maxCoeff());
    }
  }
  EXPECT_LT(worst, 1e-12) << "worst error " << worst << " m";
}

TEST(TremorFilter, StepDoesNotAllocate) {
  const auto p = params(50);
  auto s = TremorFilter::make_state(p);
  test::AllocGuard guard;
  for (int i = 0; i < 1000; ++i) TremorFilter::step(p, s, Vec3(i, 0, 0) * 1e-3);
  EXPECT_EQ(guard.count(), 0u);
}

TEST(TremorFilter, RejectsAZeroWindow) {
  ParamValues v = ParamValues::defaults(TremorFilter::param_table());
  v.set("window", ParamValue{ParamType::kInt, {0.0}, ""});
  EXPECT_THROW(TremorFilter::configure(v), ConfigError);
}

}  // namespace
}  // namespace teleop
