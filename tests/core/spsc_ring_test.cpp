#include "teleop/core/spsc_ring.h"

#include <gtest/gtest.h>

#include <thread>

namespace teleop {
namespace {

TEST(SpscRing, FifoAndCapacity) {
  SpscRing<int, 8> ring;
  EXPECT_EQ(ring.capacity(), 7u);
  for (int i = 0; i < 7; ++i) EXPECT_TRUE(ring.push(i));
  EXPECT_FALSE(ring.push(99));
  int v = -1;
  for (int i = 0; i < 7; ++i) {
    ASSERT_TRUE(ring.pop(v));
    EXPECT_EQ(v, i);
  }
  EXPECT_FALSE(ring.pop(v));
}

struct Sample {
  long seq;
  double payload[6];
};

// Producer and consumer on two threads: every value arrives once, in order (run under TSan in CI).
TEST(SpscRing, TwoThreadsLoseNothing) {
  static SpscRing<Sample, 1024> ring;
  constexpr long kCount = 500000;
  std::thread producer([] {
    for (long i = 0; i < kCount; ++i) {
      Sample s{i, {double(i), 0, 0, 0, 0, double(-i)}};
      while (!ring.push(s)) std::this_thread::yield();
    }
  });
  long expected = 0;
  Sample s{};
  while (expected < kCount) {
    if (!ring.pop(s)) {
      std::this_thread::yield();
      continue;
    }
    ASSERT_EQ(s.seq, expected);
    ASSERT_EQ(s.payload[5], -double(expected));
    ++expected;
  }
  producer.join();
}

}  // namespace
}  // namespace teleop
