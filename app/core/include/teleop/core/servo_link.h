#pragma once
/// \file The lock-free exchange between a haptic SDK's servo loop and the console's tick
/// (docs/devices.md, "Threading"). Two single-writer seqlocks: the servo thread publishes a
/// ServoSample every cycle, the loop thread publishes the force command every tick. Neither side
/// ever waits for the other. The servo side also owns the last line of defence on the force: the
/// hardware clamp, non-finite -> zero, zero after an error or shutdown, and the command watchdog
/// (no command for `command_timeout` -> the force ramps to zero over `ramp_time`).
/// ButtonClutch turns button bits into the engage/clutch input of a DeviceSample.
#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "teleop/core/blocks.h"
#include "teleop/core/seqlock.h"
#include "teleop/core/types.h"

namespace teleop {

/// What the servo thread publishes every cycle: the stylus in H_b and SI units (the adapter
/// converts from the SDK's units and frame before publishing), buttons and status.
/// Plain data (trivially copyable, so it can live in a Seqlock): use pose() / set_pose().
struct ServoSample {
  std::array<double, 3> position{};               ///< stylus position in H_b (m)
  std::array<double, 4> orientation{0, 0, 0, 1};  ///< stylus orientation in H_b (x, y, z, w)
  std::uint32_t buttons = 0;                      ///< bit i set: the SDK's button i is pressed
  std::uint64_t cycle = 0;       ///< servo cycles published so far (0: none yet); set by publish()
  double time = 0.0;             ///< s, ServoLink clock when published; set by publish()
  bool calibrated = true;        ///< false while the device needs calibration / homing
  bool error = false;            ///< an SDK error is latched; `text` says which
  bool saturated = false;        ///< the SDK reported saturated motors this cycle
  std::array<char, 160> text{};  ///< NUL-terminated: the SDK's error text, or the calibration hint

  /// The stylus pose T_He^Hb.
  Pose pose() const noexcept {
    Pose p;
    p.p = Vec3(position[0], position[1], position[2]);
    p.q = Quat(orientation[3], orientation[0], orientation[1], orientation[2]);
    return p;
  }
  void set_pose(const Pose& p) noexcept {
    position = {p.p.x(), p.p.y(), p.p.z()};
    orientation = {p.q.x(), p.q.y(), p.q.z(), p.q.w()};
  }
};

/// Configuration of a ServoLink.
struct ServoLinkParams {
  double force_limit = 0.0;       ///< N, the hardware clamp applied on the servo thread
  double command_timeout = 0.02;  ///< s, no new command for longer: the force ramps to zero
  double ramp_time = 0.01;        ///< s, duration of that ramp (0: drop at once)
};

/// What the tick side got from latest().
enum class ServoState : std::uint8_t {
  kOk,            ///< fresh, calibrated, no error
  kNoSample,      ///< the servo loop has not published yet
  kStale,         ///< the newest sample is older than the timeout (stalled or stopped servo)
  kUncalibrated,  ///< the device reports that it needs calibration / homing
  kError,         ///< the SDK reported an error (latched)
};

/// The two slots and the servo-side force logic. One servo thread and one loop thread.
class ServoLink {
 public:
  /// Monotonic seconds; replaceable for tests. Must be callable from both threads.
  using Clock = double (*)() noexcept;
  /// CLOCK_MONOTONIC in seconds (the default clock).
  static double steady_seconds() noexcept;

  explicit ServoLink(const ServoLinkParams& p, Clock clock = &steady_seconds) noexcept;

  const ServoLinkParams& params() const noexcept { return p_; }
  /// Sets the hardware clamp (N), read from the SDK. Only before the servo loop starts.
  void set_force_limit(double limit) noexcept { p_.force_limit = limit; }
  double now() const noexcept { return clock_(); }

  // ---- servo thread ------------------------------------------------------------------------
  /// Publishes `s` with the next cycle number and the current time; once an error has been
  /// latched, the error flag and text stay in every later sample.
  void publish(ServoSample s) noexcept;
  /// Latches an SDK error (the first text wins) and publishes it with the last pose.
  void publish_error(const char* text) noexcept;
  /// The force to render this cycle (device frame of the caller, N): the newest command,
  /// clamped to force_limit in norm, zero when non-finite, after an error or shutdown(), and
  /// ramped to zero when the loop stopped commanding for command_timeout.
  Vec3 force_to_render() noexcept;

  // ---- loop thread -------------------------------------------------------------------------
  /// Copies the newest sample into `out` (keeps the previous copy when the slot was busy for
  /// every retry) and says whether it can be used: older than `stale_timeout` (s) is kStale.
  ServoState latest(ServoSample& out, double stale_timeout) noexcept;
  /// Publishes the force command (N, in the frame the servo renders in).
  void command(const Vec3& force) noexcept;

  /// Waits (sleeping, so never on a real-time path: factories only) until the servo published
  /// its first sample, at most `timeout_s`; copies it into `out`. False on timeout.
  bool wait_first_sample(ServoSample& out, double timeout_s) noexcept;

  // ---- any thread --------------------------------------------------------------------------
  /// From now on the servo renders zero (destructors call it before they stop the SDK).
  void shutdown() noexcept { shutdown_.store(true, std::memory_order_release); }
  /// True once the servo thread has rendered a zero force after shutdown() (or an error).
  bool zero_rendered() const noexcept { return zero_rendered_.load(std::memory_order_acquire); }

 private:
  struct Command {
    std::array<double, 3> force{};
    std::uint64_t seq = 0;
  };

  ServoLinkParams p_;
  Clock clock_;
  Seqlock<ServoSample> sample_slot_;
  Seqlock<Command> command_slot_;
  std::atomic<bool> shutdown_{false};
  std::atomic<bool> zero_rendered_{false};
  // servo thread only
  std::uint64_t cycles_ = 0;
  std::uint64_t seen_seq_ = 0;
  double seen_at_ = 0.0;  ///< when the newest command arrived (servo clock)
  Vec3 held_ = Vec3::Zero();
  bool error_ = false;
  ServoSample last_{};
  // loop thread only
  std::uint64_t next_seq_ = 0;
  ServoSample copy_{};
};

/// Engage / clutch from button bits, on the loop thread. The engage button toggles (each press)
/// or engages while held; the clutch button, while held, disengages so the operator can
/// reposition the stylus. release() drops the toggle (after an invalid sample or an error), so
/// the operator has to press again.
class ButtonClutch {
 public:
  /// `engage_bit`, `clutch_bit`: bit numbers in ServoSample::buttons, -1 for none.
  ButtonClutch(int engage_bit, int clutch_bit, bool toggle) noexcept
      : engage_bit_(engage_bit), clutch_bit_(clutch_bit), toggle_(toggle) {}
  /// The clutch state for this tick's buttons.
  bool step(std::uint32_t buttons) noexcept;
  void release() noexcept { on_ = false; }

 private:
  static bool bit(std::uint32_t b, int i) noexcept { return i >= 0 && i < 32 && ((b >> i) & 1u); }
  int engage_bit_, clutch_bit_;
  bool toggle_;
  bool on_ = false;
  bool was_pressed_ = true;  ///< a button already held at start does not toggle
};

/// Copies the NUL-terminated `src` into `dst` (truncating).
void copy_text(std::array<char, 160>& dst, const char* src) noexcept;

/// The Device side of a haptic SDK adapter: read() copies the newest ServoSample (never calls
/// the SDK), write() publishes the force command. Invalid unless the sample is fresh, calibrated
/// and error-free; then the clutch is released and error_text() says why (the SDK's text, the
/// calibration hint, or that the servo loop stalled).
class ServoLinkedDevice : public Device {
 public:
  struct Config {
    double force_limit = 0.0;      ///< N: write() clamps to it; force_limit() reports it
    double stale_timeout = 0.005;  ///< s: an older sample is invalid
    int engage_bit = 0;            ///< ButtonClutch bits (-1: none)
    int clutch_bit = -1;
    bool toggle = true;
  };
  /// `owner` keeps the SDK connection (and `link`) alive for the device's lifetime.
  ServoLinkedDevice(std::shared_ptr<void> owner, ServoLink& link, const Config& c);

  void read(std::int64_t tick, DeviceSample& out) noexcept override;
  void write(const Vec3& force) noexcept override;
  double force_limit() const noexcept override { return c_.force_limit; }
  const char* error_text() const noexcept override { return error_; }
  bool live() const noexcept override { return true; }
  /// The newest sample copied by read() (tests, status displays).
  const ServoSample& sample() const noexcept { return sample_; }

 private:
  std::shared_ptr<void> owner_;
  ServoLink& link_;
  Config c_;
  ButtonClutch clutch_;
  ServoSample sample_{};
  std::string stale_text_;
  const char* error_ = nullptr;
};

}  // namespace teleop
