#pragma once
/// \file The per-tick record: one log row and one GUI snapshot. Plain data (trivially copyable)
/// so it can travel through an SpscRing.
#include <array>
#include <cstdint>

namespace teleop {

/// A 3-vector as plain data.
using V3 = std::array<double, 3>;

/// Everything the loop publishes about one tick.
struct TickRecord {
  std::int64_t tick = 0;
  double t = 0.0;                  ///< s
  V3 stylus{};                     ///< stylus position, device frame H_b
  V3 p_h{};                        ///< filtered desired position, R_b
  V3 p_d{};                        ///< reference after saturation, R_b
  V3 p_c{};                        ///< commanded compliant position, R_b
  V3 p_ee{};                       ///< measured end-effector position, R_b
  V3 f_e{};                        ///< measured contact force (gravity-compensated), R_b
  V3 f_ee{};                       ///< the same force in the end-effector frame R_e
  V3 f_h{};                        ///< force rendered on the device, H_b
  V3 tip_surface{};                ///< tool tip in the contact surface frame
  double normal_force = 0.0;       ///< ground-truth normal force at the tip (N)
  std::array<double, 7> joints{};  ///< measured joint positions (rad), `joint_count` used
  std::uint8_t joint_count = 0;
  std::array<std::uint8_t, 3> sat{};  ///< per-axis saturation flags
  std::uint8_t contact_state = 0;     ///< ContactState
  std::uint8_t engaged = 0;
  std::uint32_t events = 0;  ///< RemoteEvent bits and session events
  // Orientations and torque, for HDF5 episodes (docs/recording.md); quaternions x, y, z, w.
  std::array<double, 4> stylus_q{0, 0, 0, 1};  ///< stylus orientation, device frame H_b
  std::array<double, 4> q_ee{0, 0, 0, 1};      ///< measured end-effector orientation, R_b
  std::array<double, 4> q_c{0, 0, 0, 1};       ///< commanded orientation, R_b
  V3 m_ee{};  ///< raw wrist F/T torque, sensor (= end-effector) frame R_e (N m)
  // Time-domain passivity (`passivity:` section, docs/network.md); all 0 when it is off.
  double e_in = 0.0;    ///< master port: cumulative energy into the network (J)
  double e_out = 0.0;   ///< master port: cumulative energy out of the network to the operator (J)
  double e_obs = 0.0;   ///< master observer: budget - e_out (J); >= 0 means passive
  double e_diss = 0.0;  ///< master passivity controller: cumulative dissipated energy (J)
  double alpha = 0.0;   ///< master passivity controller: damping this tick (N s/m)
  double e_obs_remote = 0.0;   ///< tdpa remote observer, newest received (J, remote units)
  double e_diss_remote = 0.0;  ///< tdpa remote controller: cumulative withheld energy (J)
  double tank_J = 0.0;         ///< the feedback's energy tank (J), 0 without one (scenario D)
  // Operator teleop modes (`teleop:` section, teleop_modes.h).
  std::uint8_t teleop_phase = 0;  ///< TeleopPhase: 0 clutched, 1 aligning, 2 following
  double align_error = 0.0;       ///< rad, the alignment angle while the gate is on
};

/// Session-level bits of TickRecord::events (above the RemoteEvent bits; 14 and 15 are taken
/// from the top of the RemoteEvent range, which uses bits 0..3).
enum SessionEvent : std::uint32_t {
  kEventParamsRetuned = 1u << 13,    ///< live parameters changed at a tick boundary (retune)
  kEventAligned = 1u << 14,          ///< the alignment gate opened: following started
  kEventTeleopSettings = 1u << 15,   ///< the teleop modes changed at run time (set_teleop)
  kEventSafetyStop = 1u << 16,       ///< protective stop latched (force limit or F/T fault)
  kEventEngaged = 1u << 17,          ///< teleoperation engaged this tick
  kEventSaturationOn = 1u << 18,     ///< a saturation activation started this tick
  kEventInvalidSample = 1u << 19,    ///< the device had no valid sample (held the last one)
  kEventDeviceFault = 1u << 20,      ///< device sample rejected, watchdog fault or its recovery
  kEventCommandRejected = 1u << 21,  ///< non-finite controller command replaced by the last safe
  kEventPoseLimited = 1u << 22,      ///< workspace clamp or reference/command rate limit began
  kEventForceLimited = 1u << 23,     ///< rendered-force cap or force-rate limit began
  kEventSafetyReset = 1u << 24,      ///< latched safety faults cleared by reset_safety()
  kEventFaultStart = 1u << 25,       ///< an injected fault (faults: section) began
  kEventFaultEnd = 1u << 31,         ///< an injected fault ended (26..30: main's link events)
};

}  // namespace teleop
