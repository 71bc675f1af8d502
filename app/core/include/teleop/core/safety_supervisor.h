#pragma once
/// \file The safety supervisor: the checks every loop (GUI and headless) runs around the
/// pluggable blocks, independent of them. Per tick the session calls, in this order:
///   begin_tick -> check_device -> limit_reference -> check_sensor -> (controller) ->
///   check_command -> limit_force
/// Each check either passes its signal through, replaces it by the last safe value, limits it,
/// or latches a fault. Two latches:
///  - the device fault (no fresh, finite sample for `device_timeout` periods once the device
///    delivered its first sample): zero rendered
///    force, the reference is held (the mapping sees a released clutch); cleared when a fresh
///    sample shows the clutch released, so the operator has to re-engage;
///  - the protective stop (sensed force above `force_limit`, F/T non-finite, saturated, frozen
///    or drifting): the remote holds its pose, zero rendered force; cleared only by reset().
/// Continuous limits (workspace box, reference and command rate, rendered-force cap and rate)
/// act every tick and report their onset. The behaviour and defaults are in docs/safety.md.
#include <array>
#include <cstdint>

#include "teleop/core/blocks.h"
#include "teleop/core/param.h"
#include "teleop/core/types.h"

namespace teleop {

/// The individual safety checks; the event kind written to events.jsonl.
enum class SafetyCheck : std::uint8_t {
  kNone = 0,
  kForceLimit,        ///< sensed force above force_limit: protective stop
  kDeviceNonFinite,   ///< a non-finite device sample was rejected (last sample held)
  kDeviceStale,       ///< no fresh sample for device_timeout periods: device fault latched
  kDeviceRecovered,   ///< device fault cleared by a fresh sample with the clutch released
  kSensorNonFinite,   ///< non-finite F/T reading: protective stop
  kSensorSaturated,   ///< F/T reading at the sensor's range: protective stop
  kSensorFrozen,      ///< F/T reading bit-identical for ft_frozen_ticks: protective stop
  kSensorBiasDrift,   ///< out-of-contact F/T mean above ft_bias_limit: protective stop
  kRemoteStale,       ///< the remote's pose stopped updating although commanded to move
  kCommandNonFinite,  ///< non-finite controller command: the whole command replaced by the last
  kWorkspace,         ///< commanded position clamped into the workspace box
  kReferenceRate,     ///< reference step limited to max_speed / max_angular_speed
  kCommandRate,       ///< command step limited to max_speed / max_angular_speed
  kForceCap,          ///< rendered force scaled down to render_force_limit
  kForceRate,         ///< rendered force change limited to render_force_rate
  kReset,             ///< protective stop cleared by an explicit reset
  kDeviceError,       ///< the device reported an error (its text in the event): sample invalid
  kCount
};
/// Short snake_case name of a check ("device_stale", ...), for events.jsonl and the GUI.
const char* to_string(SafetyCheck c) noexcept;
/// What the supervisor did about it ("protective hold, run ended", "last sample held", ...).
const char* safety_action(SafetyCheck c) noexcept;
/// True for the checks that latch the protective stop.
bool is_protective_stop(SafetyCheck c) noexcept;

/// The safety supervisor block (immutable Params, caller-owned State, static noexcept steps).
class SafetySupervisor {
 public:
  /// Validated parameters (the `safety:` scenario section).
  struct Params {
    double force_limit = 150.0;            ///< N, protective stop on |raw sensed force|
    int device_timeout = 3;                ///< periods without a fresh sample => device fault
    int remote_timeout = 3;                ///< periods the remote pose did not follow => stale
    Vec3 workspace_min{-1.5, -1.5, -1.5};  ///< m, commanded-position box in R_b
    Vec3 workspace_max{1.5, 1.5, 1.5};     ///< m
    double max_speed = 1.0;                ///< m/s, reference and command position rate
    double max_angular_speed = 6.0;        ///< rad/s, reference and command orientation rate
    double render_force_limit = 40.0;    ///< N, cap on the rendered device force (and the device's)
    double render_force_rate = 20000.0;  ///< N/s, cap on the rendered force change
    double ft_force_range = 500.0;       ///< N, per-axis F/T range (saturation)
    double ft_torque_range = 20.0;       ///< N m, per-axis F/T torque range
    int ft_frozen_ticks = 0;             ///< identical readings => frozen (0: off)
    double ft_bias_limit = 0.25;         ///< N, out-of-contact mean force (0: off)
    double ft_bias_time_constant = 1.0;  ///< s, time constant of that mean (gives ft_bias_alpha)
    double ft_bias_alpha = 0.001;        ///< per-tick weight of the out-of-contact mean
    double dt = 0.001;                   ///< s, one tick
  };

  /// One event raised this tick.
  struct Event {
    SafetyCheck check = SafetyCheck::kNone;
    double value = 0.0;  ///< the offending magnitude (N, m, ticks ...)
  };

  /// Per-run state (fixed size).
  struct State {
    // device watchdog
    DeviceSample last_good;  ///< last fresh, finite sample
    bool armed = false;      ///< the watchdog runs from the first fresh sample on
    int stale = 0;           ///< consecutive periods without a fresh sample
    bool device_fault = false;
    // protective stop
    bool stopped = false;
    SafetyCheck stop_cause = SafetyCheck::kNone;
    // F/T sanity
    Wrench last_sensor;  ///< last finite reading
    int frozen = 0;      ///< consecutive bit-identical non-zero readings
    Vec3 bias_mean = Vec3::Zero();
    // rate limits
    Pose last_ref;
    Pose last_cmd;
    Pose last_measured;    ///< remote pose seen by the previous check_command
    int remote_stale = 0;  ///< consecutive periods the remote pose did not update
    Vec3 last_force = Vec3::Zero();
    // onset detection and this tick's events
    std::uint32_t active = 0, was_active = 0;
    static constexpr int kMaxEvents = 8;
    std::array<Event, kMaxEvents> events{};
    int event_count = 0;
  };

  /// The parameter table of the `safety:` scenario section.
  static ParamTable param_table();
  /// Validates values (workspace_min < workspace_max); throws ConfigError.
  static Params configure(const ParamValues& values, int rate_hz);
  /// Initial state: reference and command at the robot's start pose, no faults.
  static State make_state(const Pose& robot_start) noexcept;

  /// Starts a tick: clears the tick's events.
  static void begin_tick(State& s) noexcept;
  /// Device watchdog and finite check. Returns the sample to use: the last good one, with the
  /// clutch forced open while the device fault is latched. `fresh` is set when `in` was used.
  static DeviceSample check_device(const Params& p, State& s, const DeviceSample& in,
                                   bool& fresh) noexcept;
  /// Re-seats the rate limiters at `current` (on the engage edge, with the controller reset).
  static void reset_reference(State& s, const Pose& current) noexcept;
  /// Rate-limits the reference pose in place.
  static void limit_reference(const Params& p, State& s, Vec3& p_ref, Quat& q_ref) noexcept;
  /// F/T sanity and the force limit on the raw reading. Returns the reading the controller may
  /// use (the last finite one when `raw` is not finite). May latch the protective stop.
  static Wrench check_sensor(const Params& p, State& s, const Wrench& raw) noexcept;
  /// Bias-drift check on the gravity-compensated force while out of contact.
  static void check_bias(const Params& p, State& s, const Vec3& force, bool in_contact) noexcept;
  /// The pose to command: the controller's, or the last safe one when any part is non-finite,
  /// clamped into the workspace box and rate-limited. `measured` is the remote's pose: when it
  /// stops updating for remote_timeout periods although the command moved (a stalled remote),
  /// the rate limiter restarts from it, so the robot cannot jump when it resumes.
  static Pose check_command(const Params& p, State& s, const Vec3& p_c, const Quat& q_c,
                            const Pose& measured) noexcept;
  /// The force to render: zero under a fault or when non-finite, capped in norm and rate.
  static Vec3 limit_force(const Params& p, State& s, const Vec3& f) noexcept;
  /// True while the remote must hold (protective stop latched).
  static bool hold(const State& s) noexcept { return s.stopped; }
  /// Clears the protective stop and the device fault (an explicit operator action).
  static void reset(State& s) noexcept;
};

}  // namespace teleop
