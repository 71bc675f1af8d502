#pragma once
/// \file Closed-form kinematics of the 6R chain in Eigen (forward kinematics, the tip's frame
/// Jacobian and gravity torques). The IK and the joint servo run on this instead of a Simbody
/// scratch state: it is the same URDF model (tests compare it with Simbody) at ~1/10 the cost.
#include <array>

#include "teleop/sim/arm_model.h"

namespace teleop::sim {

/// 6x6 frame Jacobian: rows 0-2 angular velocity, rows 3-5 linear velocity of the tip, base frame.
using Jacobian = Eigen::Matrix<double, 6, 6>;

/// Kinematic/static model of the arm with a rigid tool.
class Chain {
 public:
  /// Link frames of one configuration, base frame.
  struct Frames {
    std::array<Iso3, kJoints> link;  ///< frame of moving link i (origin on joint i's axis)
    Iso3 flange = Iso3::Identity();  ///< tip link (flange) frame
    Iso3 tip = Iso3::Identity();     ///< tool tip (= end-effector = sensor) frame
  };

  /// `tip_in_flange`: the tool tip frame in the flange frame. `payload`: tool mass properties
  /// in the flange frame (added to the last link for gravity torques).
  Chain(const ArmModel& model, const Iso3& tip_in_flange, const MassProps& payload);

  /// Forward kinematics.
  void forward(const Vec6& q, Frames& out) const noexcept;
  /// Tool tip pose for q.
  Pose tip_pose(const Vec6& q) const noexcept;
  /// Frame Jacobian of the tool tip at the configuration of `f`.
  void jacobian(const Frames& f, Jacobian& J) const noexcept;
  /// Joint torques that hold the arm and payload still against gravity `g` (base frame, m/s^2).
  void gravity_torques(const Frames& f, const Vec3& g, Vec6& tau) const noexcept;

  const ArmModel& model() const noexcept { return model_; }
  /// Mass properties of moving link i including, for the last one, the payload.
  const MassProps& link_mass(int i) const noexcept { return mass_[static_cast<size_t>(i)]; }
  const Iso3& tip_in_flange() const noexcept { return tip_in_flange_; }

 private:
  ArmModel model_;
  Iso3 tip_in_flange_;
  std::array<MassProps, kJoints> mass_;
};

/// Pose <-> Iso3 conversions.
Iso3 to_iso(const Pose& p) noexcept;
Pose to_pose(const Iso3& x) noexcept;

}  // namespace teleop::sim
