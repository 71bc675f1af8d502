#pragma once
// The fixture the haptic adapter tests (dhd_test.cpp, openhaptics_test.cpp) share: a fake SDK
// reset around each test, the adapter opened on the manual clock, one servo cycle then a read,
// and the tick-side checks both adapters pass (no allocation, a ramp against the servo thread).
#include <gtest/gtest.h>

#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <thread>

#include "alloc_guard.h"
#include "error_text.h"
#include "teleop/core/blocks.h"

namespace teleop::test {

/// Test fixture over `Sdk`, which provides
///   static void reset();                                  the fake's default script
///   static std::unique_ptr<Device> open(ParamValues v);   the adapter on the manual clock
///   static void cycle(Device& d);                         one servo cycle
///   static auto observed();                               the fake's observations (.force)
template <class Sdk>
class AdapterTest : public ::testing::Test {
 protected:
  void SetUp() override { Sdk::reset(); }
  void TearDown() override { Sdk::reset(); }

  /// A device whose servo cycles the test runs (manual clock).
  std::unique_ptr<Device> open(ParamValues v = {}) { return Sdk::open(std::move(v)); }
  /// One servo cycle, then one tick's read.
  DeviceSample cycle_and_read(Device& d, std::int64_t k = 0) {
    Sdk::cycle(d);
    DeviceSample s;
    d.read(k, s);
    return s;
  }
  /// The force the adapter last set in the fake SDK (N, the SDK's frame).
  static Vec3 fake_force() {
    const auto f = Sdk::observed().force;
    return Vec3(f[0], f[1], f[2]);
  }
  /// Heap allocations of 1000 ticks' read() and write() on `d`.
  static std::size_t tick_allocations(Device& d) {
    DeviceSample s;
    AllocGuard guard;
    for (int k = 0; k < 1000; ++k) {
      d.read(k, s);
      d.write(Vec3(0.001 * k, 0, 0));
    }
    return guard.count();
  }
  /// 200 ticks, ~1 ms apart, against the adapter's servo thread running on its own: tick k reads
  /// a sample and commands 0.01 k N along `hb_axis` of H_b. Checks after each tick that the fake
  /// renders, along `sdk_axis` of the SDK's frame, the newest command or one at most 50 ticks
  /// old. Returns how many samples were invalid (stale).
  static int ramp_against_the_servo_thread(Device& d, int hb_axis, int sdk_axis) {
    int invalid = 0;
    for (int k = 0; k < 200; ++k) {
      DeviceSample s;
      d.read(k, s);
      invalid += !s.valid;
      Vec3 command = Vec3::Zero();
      command[hb_axis] = 0.01 * k;
      d.write(command);
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      const double rendered = fake_force()[sdk_axis];
      EXPECT_TRUE(rendered <= 0.01 * k + 1e-12 && rendered >= 0.01 * (k - 50))
          << k << " " << rendered;
    }
    return invalid;
  }
};

/// The message of the ConfigError `f` throws; "" when it throws none.
inline std::string config_error(const std::function<void()>& f) {
  return error_text<ConfigError>(f);
}

}  // namespace teleop::test
