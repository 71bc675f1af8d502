#pragma once
/// \file The blackboard: a plane with a linear spring-damper normal law and regularised Coulomb
/// friction, touched by the chalk's spherical tip. A pure function shared by the Simbody force
/// element and by the measurement code, so both see the same contact.
#include "teleop/core/types.h"

namespace teleop::sim {

/// Board geometry and contact law.
struct BoardParams {
  Vec3 point = Vec3(0.59, -0.1333, 0.45);  ///< a point on the writing surface, base frame (m)
  Vec3 normal = Vec3(-1, 0, 0);            ///< unit surface normal pointing out of the board
  double stiffness = 2.0e4;                ///< normal stiffness K_e (N/m)
  double damping = 30.0;                   ///< normal damping (N s/m)
  double friction = 0.35;                  ///< Coulomb coefficient chalk on slate (-)
  double slip_velocity = 0.005;            ///< friction regularisation velocity (m/s)
  double contact_threshold = 0.1;          ///< normal force above which the tip "writes" (N)
};

/// Contact of the tip sphere with the board.
struct ContactResult {
  Vec3 force = Vec3::Zero();  ///< force of the board on the tool, base frame (N)
  Vec3 point = Vec3::Zero();  ///< contact point (sphere point closest to the board), base frame
  double normal_force = 0.0;  ///< >= 0 (N)
  double depth = 0.0;         ///< penetration (m), > 0 in contact
  bool touching = false;      ///< depth > 0
};

/// Contact of a sphere (centre `c`, radius `r`, centre velocity `v`, angular velocity `w`)
/// with the board. The normal force is max(0, k d + c d') (no adhesion); friction is
/// -mu Fn v_t / sqrt(|v_t|^2 + v_s^2), v_t the slip velocity of the contact point.
ContactResult board_contact(const BoardParams& b, const Vec3& c, double r, const Vec3& v,
                            const Vec3& w) noexcept;

/// Board coordinates (u right, v up as seen from the robot; metres) of a base-frame point.
/// u = v_axis x n with v_axis the base z axis projected on the board (base x if the board is
/// horizontal).
void board_axes(const BoardParams& b, Vec3& u_axis, Vec3& v_axis) noexcept;

}  // namespace teleop::sim
