#include "teleop/admittance/gravity_compensation.h"

#include "teleop/core/param_fields.h"

namespace teleop::admittance {

namespace {
using Params = ToolGravityCompensation::Params;

ParamFields<Params> fields() {
  return {
      field("tool.mass", "kg", &Params::tool_mass, 0.0, 100.0,
            "Mass of the tool carried by the F/T sensor (removed from the reading)."),
      field("tool.com", "m", &Params::tool_com, -2.0, 2.0,
            "Tool centre of mass in the sensor (= end-effector) frame."),
      field("gravity", "m/s^2", &Params::gravity, -100.0, 100.0,
            "Gravity acceleration in the robot base frame."),
  };
}
}  // namespace

ParamTable ToolGravityCompensation::param_table() { return teleop::param_table(fields()); }

ToolGravityCompensation::Params ToolGravityCompensation::params_from(const ParamValues& values) {
  Params p;
  store_params(fields(), values, p);
  return p;
}

ToolGravityCompensation::ToolGravityCompensation(const Params& p) : params_(p) {
  check_params("admittance", fields(), p);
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
