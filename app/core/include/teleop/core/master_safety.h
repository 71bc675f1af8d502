#pragma once
/// \file The master half of the safety supervisor: the device watchdog and finite check, the
/// reference rate limit, the F/T bias-drift check (on the compensated force the remote sends,
/// with the master's contact classification) and the rendered-force caps. It owns its state.
/// The remote half's events arrive in each packet's SafetyReport: receive() appends them to this
/// tick's events, in order, and mirrors the remote's protective stop (zero rendered force), so
/// one drain per tick logs both halves. A protective stop latched here (bias drift) and resets
/// travel to the remote in the master's packets (stop_request(), reset_epoch).
#include <cstdint>

#include "teleop/core/remote_safety.h"
#include "teleop/core/safety_supervisor.h"

namespace teleop {

/// The master half (immutable SafetySupervisor::Params, this State, static noexcept steps).
class MasterSafety {
 public:
  using Params = SafetySupervisor::Params;
  /// Per-run state of the master checks (fixed size).
  struct State {
    SafetySupervisor::State checks;  ///< latches, limiters and this tick's events (both halves)
    std::uint32_t remote_seen = 0;   ///< remote events received so far
    std::int64_t remote_missed = 0;  ///< remote events that never arrived (> kSlots per gap)
    std::uint32_t reset_epoch = 0;   ///< +1 per reset(); the remote applies it
  };
  /// Initial state at the robot's start pose.
  static State make_state(const Pose& robot_start) noexcept;
  /// Starts a tick: clears the tick's events.
  static void begin_tick(State& s) noexcept { SafetySupervisor::begin_tick(s.checks); }
  /// Device watchdog and finite check (SafetySupervisor::check_device).
  static DeviceSample check_device(const Params& p, State& s, const DeviceSample& in,
                                   bool& fresh) noexcept {
    return SafetySupervisor::check_device(p, s.checks, in, fresh);
  }
  /// Re-seats the reference limiter at `current` (the engage edge).
  static void reset_reference(State& s, const Pose& current) noexcept {
    SafetySupervisor::reset_reference(s.checks, current);
  }
  /// Rate-limits the reference pose in place (SafetySupervisor::limit_reference).
  static void limit_reference(const Params& p, State& s, Vec3& p_ref, Quat& q_ref) noexcept {
    SafetySupervisor::limit_reference(p, s.checks, p_ref, q_ref);
  }
  /// A fresh remote packet: appends the remote events not seen yet to this tick's events and,
  /// when `remote_stop` is set by a remote that applied the current reset, latches the stop.
  static void receive(State& s, const SafetyReport& report, bool remote_stop) noexcept;
  /// Bias-drift check (SafetySupervisor::check_bias); may latch the protective stop.
  static void check_bias(const Params& p, State& s, const Vec3& force, bool in_contact) noexcept {
    SafetySupervisor::check_bias(p, s.checks, force, in_contact);
  }
  /// The force to render (SafetySupervisor::limit_force): zero under any latched fault.
  static Vec3 limit_force(const Params& p, State& s, const Vec3& f) noexcept {
    return SafetySupervisor::limit_force(p, s.checks, f);
  }
  /// Clears the latched faults (operator action), raises kReset when there were any and starts
  /// a new reset epoch for the remote.
  static void reset(State& s) noexcept;
  /// The protective stop the remote must hold: the latched cause (SafetyCheck), 0 for none.
  static std::uint8_t stop_request(const State& s) noexcept {
    return s.checks.stopped ? static_cast<std::uint8_t>(s.checks.stop_cause) : 0;
  }
  /// True while the protective stop is latched (here or mirrored from the remote).
  static bool stopped(const State& s) noexcept { return s.checks.stopped; }
};

}  // namespace teleop
