// Channel emulation: exact delays, loss rates, burst statistics, reordering, determinism.
#include "teleop/engine/channel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

#include "alloc_guard.h"

namespace teleop {
namespace {

struct Sample {
  std::int64_t sent_at = 0;
};

/// A channel of Samples driven one tick at a time, as the session does: tick k sends the sample
/// of tick k (sequence number k + 1), then takes what arrives.
class TickedChannel {
 public:
  TickedChannel(const ChannelParams& p, std::uint64_t seed) : channel_(p, seed) {}
  /// Runs tick `k`; the send tick of the sample delivered in it, if any.
  std::optional<std::int64_t> tick(std::int64_t k) {
    channel_.push(k, static_cast<std::uint64_t>(k + 1), {k});
    Sample out;
    if (!channel_.pop(k, out)) return std::nullopt;
    return out.sent_at;
  }
  const ChannelStats& stats() const { return channel_.stats(); }

 private:
  Channel<Sample> channel_;
};

TEST(Channel, IdealChannelDeliversInTheSameTick) {
  TickedChannel c({}, 1);
  for (std::int64_t k = 0; k < 100; ++k) {
    const std::optional<std::int64_t> got = c.tick(k);
    ASSERT_TRUE(got);
    EXPECT_EQ(*got, k);
  }
  EXPECT_EQ(c.stats().delivered, 100);
}

TEST(Channel, ConstantDelayIsExactInTicks) {
  ChannelParams p;
  p.delay_ticks = 7;
  TickedChannel c(p, 1);
  for (std::int64_t k = 0; k < 200; ++k) {
    const std::optional<std::int64_t> got = c.tick(k);
    EXPECT_EQ(got.has_value(), k >= 7) << k;
    if (got) {
      EXPECT_EQ(*got, k - 7);
    }
  }
}

TEST(Channel, JitterStaysInRangeAndStaleSamplesAreDropped) {
  ChannelParams p;
  p.delay_ticks = 5;
  p.jitter_ticks = 10;
  TickedChannel c(p, 42);
  std::int64_t last = -1;
  for (std::int64_t k = 0; k < 20000; ++k) {
    if (const std::optional<std::int64_t> sent_at = c.tick(k)) {
      const std::int64_t age = k - *sent_at;
      EXPECT_GE(age, 5);
      EXPECT_LE(age, 15);
      EXPECT_GT(*sent_at, last);  // never older than what was already delivered
      last = *sent_at;
    }
  }
  EXPECT_GT(c.stats().stale, 0);
  EXPECT_EQ(c.stats().overflow, 0);
  EXPECT_EQ(c.stats().lost, 0);
}

TEST(Channel, IidLossMatchesItsProbability) {
  ChannelParams p;
  p.loss = 0.1;
  TickedChannel c(p, 3);
  const int n = 100000;
  for (int k = 0; k < n; ++k) c.tick(k);
  // Binomial: sd = sqrt(n p (1 - p)) = 95; allow 5 sd.
  EXPECT_NEAR(static_cast<double>(c.stats().lost), 0.1 * n, 5 * 95.0);
  EXPECT_EQ(c.stats().lost + c.stats().delivered, n);
}

TEST(Channel, GilbertElliottBurstsHaveTheExpectedLengthAndRate) {
  ChannelParams p;
  p.burst_enter = 0.01;
  p.burst_exit = 0.2;  // mean burst 1 / 0.2 = 5 packets
  p.burst_loss = 1.0;
  TickedChannel c(p, 9);
  const int n = 200000;
  int bursts = 0, run = 0;
  for (int k = 0; k < n; ++k) {
    if (c.tick(k)) {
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
    TickedChannel c(p, seed);
    std::vector<std::int64_t> got;
    for (int k = 0; k < 2000; ++k) got.push_back(c.tick(k).value_or(-1));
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
  TickedChannel c(p, 1);
  test::AllocGuard guard;
  for (int k = 0; k < 5000; ++k) c.tick(k);
  EXPECT_EQ(guard.count(), 0u);
}

}  // namespace
}  // namespace teleop
