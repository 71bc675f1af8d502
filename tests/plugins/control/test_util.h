#pragma once
// Shared helpers of the unit_control tests: rotations, parameter shortcuts and a point robot
// pressing on a linear-spring wall.
#include <cmath>
#include <numbers>

#include "teleop/admittance/controller.h"
#include "teleop/core/blocks.h"

namespace teleop::test {

inline Quat rot(double angle, const Vec3& axis) {
  return Quat(Eigen::AngleAxisd(angle, axis.normalized()));
}
/// End-effector z pointing down (rotation of pi about base x).
inline Quat tool_down() { return rot(std::numbers::pi, Vec3::UnitX()); }

/// A horizontal wall z <= z_wall with normal +z and stiffness ke, pressed by a point robot that
/// tracks the commanded p_c with one tick delay. Produces the raw sensor reading (R_e frame).
struct Wall {
  double z_wall = 0.0;
  double ke = 1e4;
  double tool_mass = 0.0;
  Vec3 tool_com = Vec3::Zero();
  Vec3 gravity = Vec3(0.0, 0.0, -9.81);

  /// Ground-truth reaction of the wall on the tool, base frame.
  Vec3 contact_force(const Vec3& p) const {
    return Vec3(0.0, 0.0, ke * std::max(0.0, z_wall - p.z()));
  }
  /// Raw F/T reading for the robot at `p` with orientation `q`.
  Wrench sensor(const Vec3& p, const Quat& q) const {
    const Mat3 rt = q.toRotationMatrix().transpose();
    const Vec3 weight = rt * (tool_mass * gravity);
    Wrench w;
    w.force = weight + rt * contact_force(p);
    w.torque = tool_com.cross(weight);
    return w;
  }
};

/// Default admittance values with saturation switched on or off.
inline ParamValues admittance_values(bool saturation) {
  ParamValues v;
  v.set_flag("saturation.enabled", saturation);
  return v;
}

}  // namespace teleop::test
