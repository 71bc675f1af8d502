#include "teleop/virtual_spring_damper/virtual_spring_damper.h"

namespace teleop::virtual_spring_damper {

BlockInfo block_info() {
  BlockInfo info;
  info.id = "virtual_spring_damper";
  info.kind = BlockKind::kFeedback;
  info.version = "1.0.0";
  info.description = "Virtualized feedback: spring-damper on the admittance motion error.";
  info.params = {
      vec3_param("stiffness", "N/m", Vec3::Constant(120.0), 0.0, 1e5,
                 "Haptic stiffness K_h per device axis, acting on p_h - p_c."),
      vec3_param("damping", "N s/m", Vec3::Constant(1.0), 0.0, 1e3,
                 "Haptic damping D_h per device axis, acting on the admittance error rate."),
      scalar_param("device_force_limit", "N", 3.3, 0.0, 100.0,
                   "Peak rendered force; the output magnitude is scaled down to it."),
  };
  return info;
}

std::unique_ptr<Feedback> make_feedback(const ParamValues& values, const BlockContext&) {
  const ParamValues v = resolve_params("virtual_spring_damper", block_info().params, values);
  VirtualSpringDamperFeedback::Params p;
  p.stiffness = v.vec3("stiffness");
  p.damping = v.vec3("damping");
  p.device_force_limit = v.scalar("device_force_limit");
  return std::make_unique<VirtualSpringDamperFeedback>(p);
}

VirtualSpringDamperFeedback::VirtualSpringDamperFeedback(const Params& p) : params_(p) {
  if (!(p.stiffness.minCoeff() >= 0.0) || !all_finite(p.stiffness)) {
    throw ConfigError("virtual_spring_damper: parameter 'stiffness' must be >= 0");
  }
  if (!(p.damping.minCoeff() >= 0.0) || !all_finite(p.damping)) {
    throw ConfigError("virtual_spring_damper: parameter 'damping' must be >= 0");
  }
  if (!(p.device_force_limit >= 0.0)) {
    throw ConfigError("virtual_spring_damper: parameter 'device_force_limit' must be >= 0");
  }
}

void VirtualSpringDamperFeedback::step(const FeedbackInputs& in, FeedbackOutputs& out) noexcept {
  const Vec3 err = in.R_rb_to_hb * (in.p_h - in.p_c);
  const Vec3 err_rate = in.R_rb_to_hb * (in.q_e.normalized().toRotationMatrix() * in.error_rate_ee);
  const Vec3 f = -(params_.stiffness.cwiseProduct(err) + params_.damping.cwiseProduct(err_rate));
  clamp_feedback(f, params_.device_force_limit, in.device_force_limit, out);
}

}  // namespace teleop::virtual_spring_damper
