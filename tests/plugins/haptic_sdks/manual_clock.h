#pragma once
/// \file A settable clock for ServoLink in tests (both loops read the same atomic).
#include <atomic>

namespace teleop::test {

/// The manual clock's time (s).
inline std::atomic<double>& manual_time() {
  static std::atomic<double> t{100.0};
  return t;
}
/// A ServoLink::Clock reading manual_time().
inline double manual_now() noexcept { return manual_time().load(); }
/// Moves the manual clock on by `dt` seconds.
inline void advance(double dt) { manual_time().store(manual_time().load() + dt); }

}  // namespace teleop::test
