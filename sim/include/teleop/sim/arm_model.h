#pragma once
/// \file A 6R serial arm as read from a URDF file: fixed joint transforms, axes, limits and the
/// mass properties of every moving link. Simbody-free; the scene and the kinematics use it.
#include <Eigen/Geometry>
#include <array>
#include <string>

#include "teleop/core/types.h"

namespace teleop::sim {

/// Number of revolute joints of the supported arms.
inline constexpr int kJoints = 6;
/// A joint-space vector.
using Vec6 = Eigen::Matrix<double, 6, 1>;
/// A rigid transform.
using Iso3 = Eigen::Isometry3d;

/// Mass properties of a rigid body in its own frame.
struct MassProps {
  double mass = 0.0;            ///< kg
  Vec3 com = Vec3::Zero();      ///< centre of mass in the body frame (m)
  Mat3 inertia = Mat3::Zero();  ///< inertia about the centre of mass, body axes (kg m^2)
};

/// One revolute joint and the moving link it carries.
struct JointSpec {
  std::string name;                ///< URDF joint name
  Iso3 origin = Iso3::Identity();  ///< parent link frame -> joint (= child link) frame at q = 0
  Vec3 axis = Vec3::UnitZ();       ///< unit rotation axis in the child link frame
  double lower = -1e9;             ///< rad
  double upper = 1e9;              ///< rad
  double velocity = 1e9;           ///< rad/s
  double effort = 1e9;             ///< N m
  MassProps link;                  ///< child link (plus links welded to it by fixed joints)
};

/// The arm from base link to tip link.
struct ArmModel {
  std::string base_link;
  std::string tip_link;
  std::array<JointSpec, kJoints> joints;
  Iso3 tip_offset = Iso3::Identity();  ///< last moving link frame -> tip link (flange) frame
};

/// Combined mass properties of `a` and of `b` given in a frame X_ab (b's frame in a's frame).
MassProps combine(const MassProps& a, const MassProps& b, const Iso3& X_ab);

/// Loads `path` with urdfdom and extracts the chain base_link -> tip_link. Fixed joints are
/// folded into the neighbouring transforms and masses. Throws teleop::ConfigError (message
/// prefixed with `key`) when the file cannot be parsed or the chain is not 6 revolute joints.
ArmModel load_arm_urdf(const std::string& path, const std::string& base_link,
                       const std::string& tip_link, const std::string& key = "urdf");

}  // namespace teleop::sim
