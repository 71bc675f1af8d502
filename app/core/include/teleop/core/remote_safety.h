#pragma once
/// \file The remote half of the safety supervisor: the checks next to the robot (F/T sanity and
/// force limit, the protective hold, the command checks: non-finite, workspace box, rate limit,
/// stalled remote). It owns its state; the master half (master_safety.h) runs the device and
/// rendering checks. Both are configured from the one `safety:` section
/// (SafetySupervisor::configure). The remote's events travel to the master in every packet as a
/// SafetyReport, and the master's protective stop and resets travel back in every command.
#include <array>
#include <cstdint>

#include "teleop/core/safety_supervisor.h"

namespace teleop {

/// The remote half's safety events and stop as they travel to the master in every remote
/// packet. Cumulative, so a lost packet delays events, it never loses them (unless more than
/// kSlots happen between two packets that arrive).
struct SafetyReport {
  static constexpr int kSlots = 8;  ///< newest events carried
  std::uint32_t count = 0;          ///< remote safety events raised so far
  /// Event i (0-based, in raising order) is in slot i % kSlots while i >= count - kSlots.
  std::array<SafetySupervisor::Event, kSlots> recent{};
  std::uint8_t stop_cause = 0;    ///< SafetyCheck of the latched protective stop (0: none)
  std::uint32_t reset_epoch = 0;  ///< the newest master reset applied (MasterPacket echo)
};

/// The remote half (immutable SafetySupervisor::Params, this State, static noexcept steps).
class RemoteSafety {
 public:
  using Params = SafetySupervisor::Params;
  /// Per-run state of the remote checks (fixed size).
  struct State {
    SafetySupervisor::State checks;  ///< latches, rate limiter and this tick's events
    SafetyReport report;             ///< what the next packet tells the master
  };
  /// Initial state at the robot's start pose.
  static State make_state(const Pose& robot_start) noexcept;
  /// Resets a master may make between two packets that arrive.
  static constexpr std::uint32_t kResetWindow = 16;
  /// Applies a master reset before the tick when `reset_epoch` is 1..kResetWindow ahead of the
  /// last one seen: clears the protective stop and re-seats the command limiter at `current`,
  /// silently (the master logs the reset). Any other change (another master's sequence) is
  /// adopted without clearing anything. Returns true when it reset.
  static bool apply_reset(State& s, std::uint32_t reset_epoch, const Pose& current) noexcept;
  /// Starts a tick: clears the tick's events.
  static void begin_tick(State& s) noexcept { SafetySupervisor::begin_tick(s.checks); }
  /// Latches the protective stop the master requests (its cause, 0: none), silently: the
  /// master logged it.
  static void apply_master_stop(State& s, std::uint8_t cause) noexcept;
  /// Re-seats the command limiter at `current` (a new engagement: the controller re-aligns).
  static void reset_reference(State& s, const Pose& current) noexcept {
    SafetySupervisor::reset_reference(s.checks, current);
  }
  /// F/T sanity and force limit (SafetySupervisor::check_sensor).
  static Wrench check_sensor(const Params& p, State& s, const Wrench& raw) noexcept {
    return SafetySupervisor::check_sensor(p, s.checks, raw);
  }
  /// The pose to command (SafetySupervisor::check_command).
  static Pose check_command(const Params& p, State& s, const Vec3& p_c, const Quat& q_c,
                            const Pose& measured) noexcept {
    return SafetySupervisor::check_command(p, s.checks, p_c, q_c, measured);
  }
  /// True while the robot must hold (protective stop latched here or by the master).
  static bool hold(const State& s) noexcept { return s.checks.stopped; }
  /// Ends a tick: appends this tick's events to the report and records the stop's cause.
  static void end_tick(State& s) noexcept;
};

}  // namespace teleop
