#pragma once
/// \file Fault injection for tests and demonstrations: the `faults:` scenario section and the
/// decorators the session wraps around the device and the remote when any fault is configured.
/// Each fault has a start time and a duration (0: off); docs/safety.md lists what each one does
/// and the safe state it must end in.
#include <array>
#include <cstdint>
#include <memory>

#include "teleop/core/blocks.h"
#include "teleop/core/param.h"

namespace teleop {

/// The injectable faults.
enum class FaultKind : std::uint8_t {
  kDeviceDropout = 0,  ///< the device reports no fresh sample (valid = false)
  kDeviceNan,          ///< the device reports a NaN stylus position (valid = true)
  kFtSpike,            ///< `ft_spike.force` added to the F/T force reading
  kFtFreeze,           ///< the F/T reading repeats the last one before the fault
  kFtNan,              ///< the F/T force reading is NaN
  kRemoteStall,        ///< the remote stops: no step, its state is not updated
  kClockOverrun,       ///< the loop misses its deadlines: no device read, no new command to
                       ///< the remote (it keeps the last one), the device force is not updated
  kCount
};
/// Scenario key of a fault ("device_dropout", ...).
const char* to_string(FaultKind k) noexcept;

/// The parameter table of the `faults:` scenario section.
ParamTable faults_param_table();

/// The configured fault windows, in ticks.
class FaultPlan {
 public:
  FaultPlan() = default;
  /// Reads the `faults:` section; throws ConfigError.
  static FaultPlan configure(const ParamValues& values, int rate_hz);
  /// True when any fault has a non-zero duration.
  bool any() const noexcept;
  /// True while fault `k` is active at tick `tick`.
  bool active(FaultKind k, std::int64_t tick) const noexcept {
    const Window& w = windows_[static_cast<size_t>(k)];
    return tick >= w.begin && tick < w.end;
  }
  /// First tick of fault `k` (its end is begin + duration).
  std::int64_t begin(FaultKind k) const noexcept { return windows_[static_cast<size_t>(k)].begin; }
  std::int64_t end(FaultKind k) const noexcept { return windows_[static_cast<size_t>(k)].end; }
  /// The force the F/T spike adds (sensor frame, N).
  const Vec3& spike_force() const noexcept { return spike_; }

 private:
  struct Window {
    std::int64_t begin = 0, end = 0;
  };
  std::array<Window, static_cast<size_t>(FaultKind::kCount)> windows_{};
  Vec3 spike_ = Vec3::Zero();
};

/// Wraps `inner` with the plan's device faults.
std::unique_ptr<Device> make_faulty_device(std::unique_ptr<Device> inner, const FaultPlan& plan);
/// Wraps `inner` with the plan's remote and F/T faults.
std::unique_ptr<Remote> make_faulty_remote(std::unique_ptr<Remote> inner, const FaultPlan& plan);

}  // namespace teleop
