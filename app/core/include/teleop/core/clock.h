#pragma once
/// \file The integer-tick fixed-step clock and the pacing strategies injected into the loop.
/// Simulation time is always tick / rate_hz, computed from integers, never accumulated, so two
/// runs of the same scenario see bit-identical times whatever the pacing.
#include <cstdint>

namespace teleop {

/// Fixed-rate tick clock.
struct TickClock {
  int rate_hz = 1000;
  /// Time of `tick` in seconds.
  double time(std::int64_t tick) const noexcept {
    return static_cast<double>(tick) / static_cast<double>(rate_hz);
  }
  /// Step length in seconds.
  double dt() const noexcept { return 1.0 / static_cast<double>(rate_hz); }
  /// Number of ticks in `seconds` (rounded to the nearest tick).
  std::int64_t ticks(double seconds) const noexcept {
    return static_cast<std::int64_t>(seconds * rate_hz + 0.5);
  }
};

/// Decides when tick `tick` may start. Called by the loop thread between ticks.
class Pacer {
 public:
  virtual ~Pacer() = default;
  /// Blocks until tick `tick` is due. Returns false to stop the loop.
  virtual bool wait_for_tick(std::int64_t tick) noexcept = 0;
  /// Ticks that started later than one period after their due time.
  virtual std::int64_t overruns() const noexcept { return 0; }
};

/// Runs as fast as possible (headless batch, tests).
class FreeRunPacer final : public Pacer {
 public:
  bool wait_for_tick(std::int64_t) noexcept override { return true; }
};

/// Real-time pacing with absolute deadlines (clock_nanosleep TIMER_ABSTIME on CLOCK_MONOTONIC),
/// so lateness never accumulates. Counts overruns and the worst lateness.
class RealTimePacer final : public Pacer {
 public:
  explicit RealTimePacer(int rate_hz) noexcept;
  bool wait_for_tick(std::int64_t tick) noexcept override;
  std::int64_t overruns() const noexcept override { return overruns_; }
  /// Worst lateness of a tick start, in nanoseconds.
  std::int64_t max_lateness_ns() const noexcept { return max_late_ns_; }
  /// Asks the kernel for 1 ns timer slack on this thread; false when refused.
  static bool reduce_timer_slack() noexcept;

 private:
  std::int64_t period_ns_;
  std::int64_t start_ns_ = -1;
  std::int64_t overruns_ = 0;
  std::int64_t max_late_ns_ = 0;
};

}  // namespace teleop
