#include "teleop/virtual_spring_damper/virtual_spring_damper.h"

#include "block_identity.h"
#include "teleop/core/param_fields.h"

namespace teleop::virtual_spring_damper {

namespace {
using Params = VirtualSpringDamperFeedback::Params;

ParamFields<Params> fields() {
  return {
      live(field("stiffness", "N/m", &Params::stiffness, 0.0, 1e5,
                 "Haptic stiffness K_h per device axis, acting on p_h - p_c.")),
      live(field("damping", "N s/m", &Params::damping, 0.0, 1e3,
                 "Haptic damping D_h per device axis, acting on the admittance error rate.")),
      live(field("device_force_limit", "N", &Params::device_force_limit, 0.0, 100.0,
                 "Peak rendered force; the output magnitude is scaled down to it.")),
  };
}
}  // namespace

BlockInfo block_info() { return declared_block_info(param_table(fields())); }

std::unique_ptr<Feedback> make_feedback(const ParamValues& values, const BlockContext&) {
  return std::make_unique<VirtualSpringDamperFeedback>(read_params(kBlockId, fields(), values));
}

VirtualSpringDamperFeedback::VirtualSpringDamperFeedback(const Params& p) : params_(p) {
  check_params(kBlockId, fields(), p);
}

void VirtualSpringDamperFeedback::step(const FeedbackInputs& in, FeedbackOutputs& out) noexcept {
  const Vec3 err = in.R_rb_to_hb * (in.p_h - in.p_c);
  const Vec3 err_rate = in.R_rb_to_hb * (in.q_e.normalized().toRotationMatrix() * in.error_rate_ee);
  const Vec3 f = -(params_.stiffness.cwiseProduct(err) + params_.damping.cwiseProduct(err_rate));
  clamp_feedback(f, params_.device_force_limit, in.device_force_limit, out);
}

}  // namespace teleop::virtual_spring_damper
