// Channel emulation: exact delays, loss rates, burst statistics, reordering, determinism.
#include "teleop/engine/channel.h"

#include <gtest/gtest.h>

#include <cmath>

#include "alloc_guard.h"

namespace teleop {
namespace {

struct Sample {
  std::int64_t sent_at = 0;
};

TEST(Channel, IdealChannelDeliversInTheSameTick) {
  Channel<Sample> c({}, 1);
  Sample out;
  for (std::int64_t k = 0; k < 100; ++k) {
    c.push(k, static_cast<std::uint64_t>(k + 1), {k});
    ASSERT_TRUE(c.pop(k, out));
    EXPECT_EQ(out.sent_at, k);
  }
  EXPECT_EQ(c.stats().delivered, 100);
}

TEST(Channel, ConstantDelayIsExactInTicks) {
  ChannelParams p;
  p.delay_ticks = 7;
  Channel<Sample> c(p, 1);
  Sample out;
  for (std::int64_t k = 0; k < 200; ++k) {
    c.push(k, static_cast<std::uint64_t>(k + 1), {k});
    const bool got = c.pop(k, out);
    EXPECT_EQ(got, k >= 7) << k;
    if (got) {
      EXPECT_EQ(out.sent_at, k - 7);
    }
  }
}

TEST(Channel, JitterStaysInRangeAndStaleSamplesAreDropped) {
  ChannelParams p;
  p.delay_ticks = 5;
  p.jitter_ticks = 10;
  Channel<Sample> c(p, 42);
  Sample out;
  std::int64_t last = -1;
  for (std::int64_t k = 0; k < 20000; ++k) {
    c.push(k, static_cast<std::uint64_t>(k + 1), {k});
    if (c.pop(k, out)) {
      const std::int64_t age = k - out.sent_at;
      EXPECT_GE(age, 5);
      EXPECT_LE(age, 15);
      EXPECT_GT(out.sent_at, last);  // never older than what was already delivered
      last = out.sent_at;
    }
  }
  EXPECT_GT(c.stats().stale, 0);
  EXPECT_EQ(c.stats().overflow, 0);
  EXPECT_EQ(c.stats().lost, 0);
}

TEST(Channel, IidLossMatchesItsProbability) {
  ChannelParams p;
  p.loss = 0.1;
  Channel<Sample> c(p, 3);
  Sample out;
  const int n = 100000;
  for (int k = 0; k < n; ++k) {
    c.push(k, static_cast<std::uint64_t>(k + 1), {k});
    c.pop(k, out);
  }
  // Binomial: sd = sqrt(n p (1 - p)) = 95; allow 5 sd.
  EXPECT_NEAR(static_cast<double>(c.stats().lost), 0.1 * n, 5 * 95.0);
  EXPECT_EQ(c.stats().lost + c.stats().delivered, n);
}

TEST(Channel, GilbertElliottBurstsHaveTheExpectedLengthAndRate) {
  ChannelParams p;
  p.burst_enter = 0.01;
  p.burst_exit = 0.2;  // mean burst 1 / 0.2 = 5 packets
  p.burst_loss = 1.0;
  Channel<Sample> c(p, 9);
  Sample out;
  const int n = 200000;
  int bursts = 0, run = 0;
  for (int k = 0; k < n; ++k) {
    c.push(k, static_cast<std::uint64_t>(k + 1), {k});
    if (c.pop(k, out)) {
      if (run > 0) ++bursts;
      run = 0;
    } else {
      ++run;
    }
  }
  // Stationary P(bad) = enter / (enter + exit) = 0.0476.
  const double rate = static_cast<double>(c.stats().lost) / n;
  EXPECT_NEAR(rate, 0.01 / 0.21, 0.006);
  EXPECT_NEAR(static_cast<double>(c.stats().lost) / bursts, 5.0, 0.4);
}

TEST(Channel, SameSeedSameLossesOtherSeedOtherLosses) {
  ChannelParams p;
  p.loss = 0.3;
  p.jitter_ticks = 3;
  const auto pattern = [&](std::uint64_t seed) {
    Channel<Sample> c(p, seed);
    Sample out;
    std::vector<std::int64_t> got;
    for (int k = 0; k < 2000; ++k) {
      c.push(k, static_cast<std::uint64_t>(k + 1), {k});
      got.push_back(c.pop(k, out) ? out.sent_at : -1);
    }
    return got;
  };
  EXPECT_EQ(pattern(5), pattern(5));
  EXPECT_NE(pattern(5), pattern(6));
}

TEST(Channel, PushAndPopNeverAllocate) {
  ChannelParams p;
  p.delay_ticks = 50;
  p.jitter_ticks = 20;
  p.loss = 0.1;
  p.burst_enter = 0.01;
  Channel<Sample> c(p, 1);
  Sample out;
  test::AllocGuard guard;
  for (int k = 0; k < 5000; ++k) {
    c.push(k, static_cast<std::uint64_t>(k + 1), {k});
    c.pop(k, out);
  }
  EXPECT_EQ(guard.count(), 0u);
}

}  // namespace
}  // namespace teleop
