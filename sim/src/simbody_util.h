#pragma once
// Internal: Eigen <-> SimTK conversions and the scene's Simbody force element. Include only
// from teleop_sim sources (compiled with -UNDEBUG).
#include <Simbody.h>

#include <array>

#include "teleop/sim/board_contact.h"
#include "teleop/sim/kinematics.h"

namespace teleop::sim::detail {

inline SimTK::Vec3 to_simtk(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
inline Vec3 to_eigen(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }
inline SimTK::Transform to_simtk(const Iso3& x) {
  SimTK::Mat33 m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = x.linear()(r, c);
  return SimTK::Transform(SimTK::Rotation(m, true), to_simtk(Vec3(x.translation())));
}
inline Iso3 to_eigen(const SimTK::Transform& x) {
  Iso3 out = Iso3::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out.linear()(r, c) = x.R()[r][c];
  out.translation() = to_eigen(x.p());
  return out;
}

/// Set-points written by the scene before each step, read by the force element.
struct ServoSetpoint {
  Vec6 q_ref = Vec6::Zero();
  Vec6 qd_ref = Vec6::Zero();
  Eigen::Matrix<double, 6, 6> M = Eigen::Matrix<double, 6, 6>::Identity();  ///< M(q), refreshed
};

/// What the force element computed at its last evaluation, for the scene to reuse in the same
/// tick instead of recomputing it (the implicit-friction step needs the same q and frames).
struct ForceScratch {
  Vec6 q = Vec6::Zero();
  Chain::Frames frames;
};

/// The six generalized coordinates (or speeds) of the chain: Pin mobilizers added in chain
/// order, so they are entries 0..5 of the state's Q (U) vector (checked by the scene). One
/// Vector access instead of six MobilizedBody::getOneQ() lookups.
inline void read_joints(const SimTK::Vector& v, Vec6& out) {
  const double* p = &v[0];
  for (int i = 0; i < kJoints; ++i) out[i] = p[i];
}

/// MobilizedBody::findStationVelocityInGround() with the body's pose and velocity fetched
/// once by the caller (the same arithmetic as Simbody's inline version).
inline SimTK::Vec3 station_velocity(const SimTK::Transform& X_GB, const SimTK::SpatialVec& V_GB,
                                    const SimTK::Vec3& station_B) {
  const SimTK::Vec3& w = V_GB[0];
  const SimTK::Vec3& v = V_GB[1];
  const SimTK::Vec3 r = X_GB.R() * station_B;
  return v + w % r;
}

/// Gravity, the joint servo torques and the board contact on the chalk tip, in one Force::Custom
/// element (one calcForce per evaluation). Gravity is Force::UniformGravity's computation, term
/// for term and added first, so the sums are the same bits; as part of this element it saves a
/// force element and six mass-property lookups per evaluation. Servo: tau = g(q) + M (wn^2 e + 2
/// zeta wn e'), e = q_ref - q, clamped to the URDF effort. Scaling the PD by the full joint-space
/// inertia M (refreshed by the scene every few ms) gives every mode the same bandwidth; a diagonal
/// PD tuned on M_ii is unstable under explicit integration in some poses, because Simbody has no
/// rotor inertia to decouple the joints the way a real geared arm's reflected rotor inertia does.
class SceneForces : public SimTK::Force::Custom::Implementation {
 public:
  SceneForces(const Chain& chain, const std::array<SimTK::MobilizedBody, kJoints>& mobods,
              const ServoSetpoint& setpoint, ForceScratch& scratch, double kp, double kd,
              const Vec3& gravity, const BoardParams& board, const Iso3& sphere_in_last,
              double sphere_radius)
      : chain_(chain),
        mobods_(mobods),
        sp_(setpoint),
        scratch_(scratch),
        kp_(kp),
        kd_(kd),
        g_(gravity),
        board_(board),
        sphere_B_(to_simtk(Vec3(sphere_in_last.translation()))),
        radius_(sphere_radius) {
    g_G_ = to_simtk(gravity);
    for (int i = 0; i < kJoints; ++i) {
      const SimTK::MassProperties& mp =
          mobods_[static_cast<size_t>(i)].getBody().getDefaultRigidBodyMassProperties();
      mass_[static_cast<size_t>(i)] = mp.getMass();
      com_B_[static_cast<size_t>(i)] = mp.getMassCenter();
    }
  }

  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& /*particle_forces*/,
                 SimTK::Vector& mobility_forces) const override {
    // Force::UniformGravity::calcForce, for the six moving bodies (body i + 1 is link i).
    for (int i = 0; i < kJoints; ++i) {
      const size_t k = static_cast<size_t>(i);
      const SimTK::Transform& X_GB = mobods_[k].getBodyTransform(s);
      const SimTK::Vec3 com_B_G = X_GB.R() * com_B_[k];
      const SimTK::Vec3 frc_G = mass_[k] * g_G_;
      body_forces[i + 1] += SimTK::SpatialVec(com_B_G % frc_G, frc_G);
    }
    Vec6& q = scratch_.q;
    Vec6 u;
    read_joints(s.getQ(), q);
    read_joints(s.getU(), u);
    Chain::Frames& f = scratch_.frames;
    chain_.forward(q, f);
    Vec6 tau;
    chain_.gravity_torques(f, g_, tau);
    tau.noalias() += sp_.M * (kp_ * (sp_.q_ref - q) + kd_ * (sp_.qd_ref - u));
    double* mf = &mobility_forces[0];  // U order = chain order (see read_joints)
    for (int i = 0; i < kJoints; ++i) {
      const double limit = chain_.model().joints[static_cast<size_t>(i)].effort;
      mf[i] += std::clamp(tau[i], -limit, limit);  // = applyOneMobilityForce(s, 0, t, ...)
    }
    const SimTK::MobilizedBody& last = mobods_[kJoints - 1];
    const SimTK::Transform& X_GB = last.getBodyTransform(s);
    const SimTK::SpatialVec& V_GB = last.getBodyVelocity(s);
    const SimTK::Vec3 c = X_GB * sphere_B_;
    const SimTK::Vec3 v = station_velocity(X_GB, V_GB, sphere_B_);
    const ContactResult cr =
        board_contact(board_, to_eigen(c), radius_, to_eigen(v), to_eigen(V_GB[0]));
    if (cr.touching) {
      const SimTK::Vec3 p_B = ~X_GB * to_simtk(cr.point);
      last.applyForceToBodyPoint(s, p_B, to_simtk(cr.force), body_forces);
    }
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State& /*s*/) const override { return 0.0; }

 private:
  const Chain& chain_;
  std::array<SimTK::MobilizedBody, kJoints> mobods_;
  const ServoSetpoint& sp_;
  ForceScratch& scratch_;  ///< written at every evaluation
  double kp_, kd_;         ///< wn^2 and 2 zeta wn
  Vec3 g_;
  SimTK::Vec3 g_G_;                         ///< gravity (SimTK)
  std::array<double, kJoints> mass_{};      ///< body masses (tool merged into the last)
  std::array<SimTK::Vec3, kJoints> com_B_;  ///< body mass centres, body frames
  BoardParams board_;
  SimTK::Vec3 sphere_B_;
  double radius_;
};

}  // namespace teleop::sim::detail
