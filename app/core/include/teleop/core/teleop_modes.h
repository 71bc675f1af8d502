#pragma once
/// \file Operator teleop modes, in front of the 1:1 mapping (StylusMapping): motion scale,
/// translation and rotation locks, the feedback scale and an alignment gate (the da Vinci
/// Research Kit's "aligning" state). Every setting is neutral by default (scale 1, no lock,
/// feedback scale 1, gate off): the block then passes its inputs through unchanged.
///
/// The block rewrites the stylus pose the mapping sees, so the mapping keeps capturing its start
/// offsets on the rising edge of its engage input and never makes the robot jump:
///   p' = o_p + motion_scale (p - a_p),   q' = q a_q^-1 o_q,
/// with (a, o) re-anchored whenever a setting changes; a lock holds p' (or q').
/// With the gate on, the tool is aligned when the angle between the robot's orientation and the
/// absolute orientation R_Hb^Rb q' R_Re^He (tool_rotation) is below align_tolerance. After every
/// engage (a clutch release, a new session) the mapping's engage input stays low — the robot
/// holds its pose — until the tool is aligned; with align_rate > 0 the held orientation slews
/// towards the operator's at that rate (rate-limited catch-up), otherwise the operator has to
/// rotate the stylus into alignment.
#include "teleop/core/param.h"
#include "teleop/core/types.h"

namespace teleop {

/// Teleoperation phase, as shown to the operator.
enum class TeleopPhase : std::uint8_t {
  kClutched = 0,   ///< not engaged (clutch open or operator absent): the robot holds
  kAligning = 1,   ///< engaged, waiting for the tool to be aligned: the robot holds (or slews)
  kFollowing = 2,  ///< the robot follows the stylus
};
/// "clutched", "aligning", "following".
const char* to_string(TeleopPhase p) noexcept;

/// The teleop-modes block (immutable params; state owned by the caller).
class TeleopModes {
 public:
  /// Validated parameters (the `teleop:` scenario section; changeable at run time).
  struct Params {
    double motion_scale = 1.0;              ///< robot displacement / stylus displacement
    bool lock_translation = false;          ///< hold the robot's position
    bool lock_rotation = false;             ///< hold the robot's orientation
    double feedback_scale = 1.0;            ///< 0: no force feedback .. 1: transparent
    double max_feedback_force = 0.0;        ///< N; cap on the rendered force norm (0: none)
    double align_tolerance = 0.0;           ///< rad; 0 turns the alignment gate off
    double align_rate = 0.0;                ///< rad/s; > 0: rate-limited catch-up while aligning
    Quat tool_rotation = Quat::Identity();  ///< R_Re^He, tool orientation in the stylus frame
    double dt = 0.001;                      ///< s, the loop period
    /// True when the block changes nothing (all settings neutral).
    bool neutral() const noexcept;
  };
  /// Per-run state.
  struct State {
    TeleopPhase phase = TeleopPhase::kClutched;
    bool anchored = false;  ///< a_*, o_* valid
    Vec3 a_p = Vec3::Zero(), o_p = Vec3::Zero();
    Quat a_q = Quat::Identity(), o_q = Quat::Identity();
    Vec3 raw_p = Vec3::Zero();  ///< last input stylus pose
    Quat raw_q = Quat::Identity();
    Vec3 last_p = Vec3::Zero();  ///< last output stylus pose
    Quat last_q = Quat::Identity();
    bool started = false;            ///< a first input was seen
    Quat hold_q = Quat::Identity();  ///< orientation held (slewed) while aligning
    double align_error = 0.0;        ///< rad, last alignment angle
  };
  /// Inputs of one tick.
  struct Inputs {
    Pose stylus;  ///< T_He^Hb from the device
    bool engaged = false;
    Pose robot_now;  ///< measured end-effector pose
    Mat3 R_hb_to_rb = Mat3::Identity();
  };
  /// Outputs of one tick.
  struct Outputs {
    Pose stylus;                    ///< the stylus pose the mapping sees
    bool engaged = false;           ///< the mapping's engage input (low while aligning)
    bool hold_orientation = false;  ///< true while aligning with catch-up: target.q = hold_q
    Quat hold_q = Quat::Identity();
    bool just_aligned = false;  ///< the gate opened this tick
  };

  /// The parameter table of the `teleop:` scenario section.
  static ParamTable param_table();
  /// Validates values; throws ConfigError naming the key.
  static Params configure(const ParamValues& values, int rate_hz);
  /// Initial state (clutched).
  static State make_state() noexcept;
  /// Re-anchors the scale and locks at the current pose (call when the settings change), so the
  /// new settings apply from here without a jump.
  static void rebase(State& s) noexcept;
  static void step(const Params& p, State& s, const Inputs& in, Outputs& out) noexcept;
  /// The force rendered after the feedback scale and cap.
  static Vec3 scale_force(const Params& p, const Vec3& f) noexcept;
  /// Registration of the stylus to the tool: the tool_rotation R_Re^He = (R_Hb^Rb q_stylus)^-1
  /// q_robot under which the stylus orientation `stylus_q` and the robot orientation `robot_q`
  /// are aligned (the gate's angle is 0 there). Hold the stylus in its home pose with the robot
  /// in its initial pose, register, and the gate then measures how far the operator's hand is
  /// from that relation after every clutch.
  static Mat3 registered_tool_rotation(const Mat3& R_hb_to_rb, const Quat& stylus_q,
                                       const Quat& robot_q) noexcept;
  /// The gate's alignment angle (rad) between `robot_q` and R_Hb^Rb `stylus_q` R_Re^He.
  static double alignment_angle(const Params& p, const Mat3& R_hb_to_rb, const Quat& stylus_q,
                                const Quat& robot_q) noexcept;
};

}  // namespace teleop
