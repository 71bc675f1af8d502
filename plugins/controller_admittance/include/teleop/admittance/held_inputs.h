#pragma once
/// \file HeldInputs: the inputs of the admittance-family controllers (admittance, passthrough)
/// after replacing each non-finite one by the last finite one, so a glitch of the device, the
/// tracker or the F/T sensor never reaches the command.
#include "teleop/admittance/gravity_compensation.h"
#include "teleop/core/blocks.h"

namespace teleop::admittance {

/// The held values; the controller sets them on reset().
struct HeldInputs {
  Vec3 p_h = Vec3::Zero();       ///< operator position (R_b)
  Quat q_h = Quat::Identity();   ///< operator orientation, normalised
  Mat3 R = Mat3::Identity();     ///< end-effector orientation R_Re^Rb
  Vec3 force_ee = Vec3::Zero();  ///< gravity-compensated measured force (R_e)

  /// Takes this tick's finite inputs (an orientation also needs a non-zero norm) and the
  /// compensated measured force. Allocation-free.
  void update(const ControllerInputs& in, const ToolGravityCompensation& gravity) noexcept;
};

}  // namespace teleop::admittance
