#pragma once
/// \file Differential inverse kinematics: one damped-least-squares step per control tick on the
/// tool tip's frame Jacobian, with joint velocity and position limits. Allocation-free.
#include <cstdint>

#include "teleop/sim/kinematics.h"

namespace teleop::sim {

/// IK tuning.
struct IkParams {
  double damping = 0.05;                ///< maximum DLS damping lambda (applied near singularities)
  double singular_threshold = 0.05;     ///< smallest singular value below which damping ramps in
  double position_tolerance = 1e-3;     ///< unreachable position residual that raises the event (m)
  double orientation_tolerance = 0.02;  ///< unreachable orientation residual for the event (rad)
};

/// Outcome of one IK step.
struct IkResult {
  bool limited = false;          ///< command clamped (joint limit, speed limit or singular damping)
  double sigma_min = 0.0;        ///< smallest singular value of the Jacobian
  double residual_position = 0;  ///< predicted position error left after the step (m)
};

/// Damped least squares dq = J^T (J J^T + lambda^2 I)^-1 e with a damping that ramps in as the
/// smallest singular value falls below a threshold (Maciejewski & Klein / Nakamura), and uniform
/// scaling of the joint step to the URDF velocity limits. The smallest singular value is tracked
/// by warm-started inverse iteration (exact SVD cost 3-5 us per tick here, this ~0.5 us).
class DlsIk {
 public:
  DlsIk(const Chain& chain, const IkParams& params, double dt);
  /// Moves `q_ref` one tick towards `target` (tool tip pose, base frame); `qd_ref` receives the
  /// joint velocity of the step. Never produces non-finite values for finite inputs.
  IkResult step(const Pose& target, Vec6& q_ref, Vec6& qd_ref) noexcept;

 private:
  const Chain& chain_;
  IkParams p_;
  double dt_;
  Vec6 v_min_;  ///< last estimate of the singular direction (inverse-iteration warm start)
};

}  // namespace teleop::sim
