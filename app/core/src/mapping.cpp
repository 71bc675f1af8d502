#include "teleop/core/mapping.h"

#include <cmath>

namespace teleop {

ParamTable StylusMapping::param_table() {
  return {mat3_param("rotation", "", Mat3::Identity(), -1.0, 1.0,
                     "R_Hb->Rb: rotation from the haptic-device base frame to the robot base frame "
                     "(rows of a proper rotation matrix)")};
}

StylusMapping::Params StylusMapping::configure(const ParamValues& values) {
  Params p;
  p.R_hb_to_rb = values.mat3("rotation");
  const double ortho = (p.R_hb_to_rb * p.R_hb_to_rb.transpose() - Mat3::Identity()).norm();
  if (ortho > 1e-6 || std::abs(p.R_hb_to_rb.determinant() - 1.0) > 1e-6) {
    throw ConfigError(
        "mapping.rotation: expected a proper rotation matrix (orthonormal rows, "
        "determinant +1)");
  }
  return p;
}

StylusMapping::State StylusMapping::make_state(const Pose& robot_start) noexcept {
  State s;
  s.last = robot_start;
  return s;
}

void StylusMapping::step(const Params& p, State& s, const Inputs& in, Outputs& out) noexcept {
  out.just_engaged = in.engaged && !s.engaged;
  if (out.just_engaged) {
    s.p_stylus0 = in.stylus.p;
    s.p_robot0 = in.robot_now.p;
    // R_Re^He = (R_Hb^Rb R_He^Hb(0))^T R_Re^Rb(0): the robot keeps its orientation at engagement.
    const Quat q_hb_rb(p.R_hb_to_rb);
    s.q_re_in_he = ((q_hb_rb * in.stylus.q).conjugate() * in.robot_now.q).normalized();
  }
  s.engaged = in.engaged;
  out.engaged = in.engaged;
  if (in.engaged) {
    s.last.p = s.p_robot0 + p.R_hb_to_rb * (in.stylus.p - s.p_stylus0);
    s.last.q = (Quat(p.R_hb_to_rb) * in.stylus.q * s.q_re_in_he).normalized();
  }
  out.target = s.last;
}

}  // namespace teleop
