#include "teleop/admittance/gravity_compensation.h"

#include <cmath>

namespace teleop::admittance {

ParamTable ToolGravityCompensation::param_table() {
  return {
      scalar_param("tool.mass", "kg", 0.0, 0.0, 100.0,
                   "Mass of the tool carried by the F/T sensor (removed from the reading)."),
      vec3_param("tool.com", "m", Vec3::Zero(), -2.0, 2.0,
                 "Tool centre of mass in the sensor (= end-effector) frame."),
      vec3_param("gravity", "m/s^2", Vec3(0.0, 0.0, -9.81), -100.0, 100.0,
                 "Gravity acceleration in the robot base frame."),
  };
}

ToolGravityCompensation::Params ToolGravityCompensation::params_from(const ParamValues& values) {
  Params p;
  p.tool_mass = values.scalar("tool.mass");
  p.tool_com = values.vec3("tool.com");
  p.gravity = values.vec3("gravity");
  return p;
}

ToolGravityCompensation::ToolGravityCompensation(const Params& p) : params_(p) {
  if (!(p.tool_mass >= 0.0) || !std::isfinite(p.tool_mass)) {
    throw ConfigError("admittance: parameter 'tool.mass' must be a finite value >= 0");
  }
  if (!all_finite(p.tool_com)) throw ConfigError("admittance: parameter 'tool.com' must be finite");
  if (!all_finite(p.gravity)) throw ConfigError("admittance: parameter 'gravity' must be finite");
}

Wrench ToolGravityCompensation::compensate(const Wrench& sensor,
                                           const Mat3& R_e_to_b) const noexcept {
  const Vec3 weight_sensor = params_.tool_mass * (R_e_to_b.transpose() * params_.gravity);
  Wrench out;
  out.force = sensor.force - weight_sensor;
  out.torque = sensor.torque - params_.tool_com.cross(weight_sensor);
  return out;
}

}  // namespace teleop::admittance
