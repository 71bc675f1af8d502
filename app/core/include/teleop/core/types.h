#pragma once
/// \file Signal types shared by every block: fixed-size Eigen vectors, poses and wrenches.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>

namespace teleop {

/// A 3-vector in SI units (metres, newtons, ...). The frame is part of the variable's name.
using Vec3 = Eigen::Vector3d;
/// A 3x3 matrix; rotation matrices are written R_a_to_b (maps coordinates in a into b).
using Mat3 = Eigen::Matrix3d;
/// A unit quaternion (Eigen stores x, y, z, w).
using Quat = Eigen::Quaterniond;

/// A rigid pose: position and orientation of a frame expressed in a parent frame.
struct Pose {
  Vec3 p = Vec3::Zero();
  Quat q = Quat::Identity();
};

/// Force and torque, both expressed in the same frame.
struct Wrench {
  Vec3 force = Vec3::Zero();
  Vec3 torque = Vec3::Zero();
};

/// Per-axis boolean flags (x, y, z).
using AxisFlags = std::array<bool, 3>;

/// The paper's four robot/environment contact states (Fig. "interaction control states").
enum class ContactState : std::uint8_t {
  kNoContact = 0,    ///< no force above the contact threshold
  kCollision = 1,    ///< contact transient right after touching the surface
  kPenetration = 2,  ///< settled contact, reference not saturated
  kSaturation = 3,   ///< at least one reference axis is saturated
};

/// Short lower-case name of a contact state, for logs and the GUI.
const char* to_string(ContactState s) noexcept;

/// True if every component of v is finite.
inline bool all_finite(const Vec3& v) noexcept { return v.allFinite(); }

}  // namespace teleop
