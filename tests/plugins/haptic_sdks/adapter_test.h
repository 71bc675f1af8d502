#pragma once
// The fixture the haptic adapter tests (dhd_test.cpp, openhaptics_test.cpp) share: a fake SDK
// reset around each test, the adapter opened on the manual clock, one servo cycle then a read.
#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <string>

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
};

/// The message of the ConfigError `f` throws; "" when it throws none.
inline std::string config_error(const std::function<void()>& f) {
  return error_text<ConfigError>(f);
}

}  // namespace teleop::test
