#include "teleop/sim/kinematics.h"

namespace teleop::sim {

Iso3 to_iso(const Pose& p) noexcept {
  Iso3 x = Iso3::Identity();
  x.linear() = p.q.normalized().toRotationMatrix();
  x.translation() = p.p;
  return x;
}

Pose to_pose(const Iso3& x) noexcept {
  Pose p;
  p.p = x.translation();
  p.q = Quat(x.linear()).normalized();
  return p;
}

Chain::Chain(const ArmModel& model, const Iso3& tip_in_flange, const MassProps& payload)
    : model_(model), tip_in_flange_(tip_in_flange) {
  for (int i = 0; i < kJoints; ++i) mass_[static_cast<size_t>(i)] = model_.joints[i].link;
  mass_[kJoints - 1] = combine(mass_[kJoints - 1], payload, model_.tip_offset);
}

void Chain::forward(const Vec6& q, Frames& out) const noexcept {
  Iso3 x = Iso3::Identity();
  for (int i = 0; i < kJoints; ++i) {
    const JointSpec& j = model_.joints[static_cast<size_t>(i)];
    x = x * j.origin;
    x.rotate(Eigen::AngleAxisd(q[i], j.axis));
    out.link[static_cast<size_t>(i)] = x;
  }
  out.flange = x * model_.tip_offset;
  out.tip = out.flange * tip_in_flange_;
}

Pose Chain::tip_pose(const Vec6& q) const noexcept {
  Frames f;
  forward(q, f);
  return to_pose(f.tip);
}

void Chain::jacobian(const Frames& f, Jacobian& J) const noexcept {
  const Vec3 p = f.tip.translation();
  for (int i = 0; i < kJoints; ++i) {
    const Iso3& x = f.link[static_cast<size_t>(i)];
    const Vec3 z = x.linear() * model_.joints[static_cast<size_t>(i)].axis;
    J.block<3, 1>(0, i) = z;
    J.block<3, 1>(3, i) = z.cross(p - x.translation());
  }
}

void Chain::gravity_torques(const Frames& f, const Vec3& g, Vec6& tau) const noexcept {
  // Walk from the tip: accumulate total mass and first moment of the links outboard of joint i.
  double m = 0.0;
  Vec3 mc = Vec3::Zero();
  for (int i = kJoints - 1; i >= 0; --i) {
    const Iso3& x = f.link[static_cast<size_t>(i)];
    const MassProps& mp = mass_[static_cast<size_t>(i)];
    m += mp.mass;
    mc += mp.mass * (x * mp.com);
    const Vec3 z = x.linear() * model_.joints[static_cast<size_t>(i)].axis;
    // Gravity torque about axis i: z . ((c - o) x m g); the motor applies the opposite.
    tau[i] = -z.dot((mc - m * x.translation()).cross(g));
  }
}

}  // namespace teleop::sim
