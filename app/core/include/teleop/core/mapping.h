#pragma once
/// \file 1:1 stylus -> end-effector mapping with frame rotation and start offsets (paper §II-B):
///   R_Re^Rb = R_Hb^Rb R_He^Hb R_Re^He,  p_Re^Rb = p_Re^Rb(0) + R_Hb^Rb (p_He^Hb - p_He^Hb(0)).
/// The start offsets p_Re(0), p_He(0) and the constant R_Re^He are captured on the rising edge
/// of the engage (clutch) signal, so engaging never moves the robot.
#include "teleop/core/param.h"
#include "teleop/core/types.h"

namespace teleop {

/// The mapping block (immutable params; state owned by the caller).
class StylusMapping {
 public:
  /// Validated parameters.
  struct Params {
    Mat3 R_hb_to_rb = Mat3::Identity();  ///< R_Hb^Rb: device base frame -> robot base frame
  };
  /// Per-run state.
  struct State {
    bool engaged = false;
    Vec3 p_stylus0 = Vec3::Zero();
    Vec3 p_robot0 = Vec3::Zero();
    Quat q_re_in_he = Quat::Identity();  ///< R_Re^He captured at engagement
    Pose last;                           ///< output held while disengaged
  };
  /// Inputs of one tick.
  struct Inputs {
    Pose stylus;  ///< T_He^Hb
    bool engaged = false;
    Pose robot_now;  ///< measured end-effector pose, used only on the engage edge
  };
  /// Outputs of one tick.
  struct Outputs {
    Pose target;  ///< mapped end-effector pose in R_b (held while disengaged)
    bool engaged = false;
    bool just_engaged = false;  ///< true on the tick teleoperation engaged
  };

  /// The parameter table of the `mapping:` scenario section.
  static ParamTable param_table();
  /// Validates values (the rotation must be orthonormal with det +1); throws ConfigError.
  static Params configure(const ParamValues& values);

  /// Initial state: disengaged, holding `robot_start`.
  static State make_state(const Pose& robot_start) noexcept;
  static void step(const Params& p, State& s, const Inputs& in, Outputs& out) noexcept;
};

}  // namespace teleop
