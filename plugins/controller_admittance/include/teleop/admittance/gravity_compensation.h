#pragma once
/// \file ToolGravityCompensation: removes the static tool payload from a wrist F/T reading.
///
/// Convention (shared with the remote simulator): the sensor frame is the end-effector frame
/// R_e, and with the tool hanging free the sensor reads the tool weight, m R^T g, where
/// R = R_Re^Rb and g is gravity in R_b. Hence
///   f_comp   = f_sensor - m R^T g
///   tau_comp = tau_sensor - c x (m R^T g),   c = tool centre of mass in R_e.
/// What remains is the measured contact force, i.e. the reaction of the environment on the tool.
#include "teleop/core/param.h"
#include "teleop/core/types.h"

namespace teleop::admittance {

/// Static tool-payload compensation of a wrench measured in the sensor (= end-effector) frame.
class ToolGravityCompensation {
 public:
  /// Immutable parameters.
  struct Params {
    double tool_mass = 0.0;                ///< m (kg), >= 0
    Vec3 tool_com = Vec3::Zero();          ///< c, centre of mass in the sensor frame (m)
    Vec3 gravity = Vec3(0.0, 0.0, -9.81);  ///< g in the robot base frame (m/s^2)
  };

  /// Parameters owned by this block: tool.mass, tool.com, gravity.
  static ParamTable param_table();
  /// Reads this block's keys from already range-checked `values`.
  static Params params_from(const ParamValues& values);

  /// Validates `p` (throws ConfigError naming the key).
  explicit ToolGravityCompensation(const Params& p);

  /// Returns the compensated wrench (sensor frame) for the sensor orientation R = R_Re^Rb.
  Wrench compensate(const Wrench& sensor, const Mat3& R_e_to_b) const noexcept;

  /// The parameters in use.
  const Params& params() const noexcept { return params_; }

 private:
  Params params_;
};

}  // namespace teleop::admittance
