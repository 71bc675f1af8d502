#include "teleop/admittance/held_inputs.h"

namespace teleop::admittance {

void HeldInputs::update(const ControllerInputs& in,
                        const ToolGravityCompensation& gravity) noexcept {
  if (in.q_e.coeffs().allFinite() && in.q_e.squaredNorm() > 1e-12) {
    R = in.q_e.normalized().toRotationMatrix();
  }
  if (all_finite(in.p_h)) p_h = in.p_h;
  if (in.q_h.coeffs().allFinite() && in.q_h.squaredNorm() > 1e-12) q_h = in.q_h.normalized();
  const Wrench comp = gravity.compensate(in.sensor, R);
  if (all_finite(comp.force)) force_ee = comp.force;
}

}  // namespace teleop::admittance
